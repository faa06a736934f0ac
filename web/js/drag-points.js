// drag-points.js — draggable points over a plot.js plot, for the figures linearity.js, reflect.js and
// vectors.js. Each point is operable three ways, all with the same result:
//   pointer  drag its handle (snaps to DRAG_LIMITS.SNAP units; hold Shift for free placement)
//   keyboard the handle is a focusable button: arrow keys move it by DRAG_LIMITS.KEY_STEP (Shift: ×4)
//   typing   a field "x, y" beside the figure (numbers or arithmetic, read by the core's evalNumber)
// Coordinates are kept within ±DRAG_LIMITS.MAX_ABS: a typed value outside is refused with a message
// naming the field (the last good position stays); a drag or a key press stops at the edge.
//
// API
//   const pts = createDragPoints(plot, core, fieldsBox, [{ id, name, value: [x, y], color }], onChange)
//   pts.get(id) -> [x, y]      pts.set(id, [x, y])  (no onChange)      pts.place()  (after each draw)
//   pts.destroy()
// The handles are placed again whenever the plot's canvas changes size (after the plot has redrawn).
// onChange(id, [x, y]) is called after every move; the figure redraws and calls pts.place(). While a
// drag lasts, pts.dragging() is true: the figure keeps its view (a view refitted under the pointer would
// run away from it) and refits when the drag ends (onChange is called once more then).
import { evalNumber } from './core.js';
import { formatCoordinate } from './display.js';

export const DRAG_LIMITS = Object.freeze({
  MAX_ABS: 50,      // each coordinate within ±this (typed, dragged or moved by keys)
  KEY_STEP: 0.25,   // an arrow key moves a point this far (Shift+arrow: 4× as far)
  SNAP: 0.25,       // a drag snaps to multiples of this (Shift: no snapping)
  HIT_PX: 22,       // the handle's size in CSS px (its hit area)
});

const clamp = (v) => Math.max(-DRAG_LIMITS.MAX_ABS, Math.min(DRAG_LIMITS.MAX_ABS, v));
const clean = (v) => (Object.is(v, -0) ? 0 : v);
export const pointText = ([x, y]) => `${formatCoordinate(x)}, ${formatCoordinate(y)}`;

export function createDragPoints(plot, core, fieldsBox, specs, onChange) {
  const layer = document.createElement('div');
  layer.className = 'dp-layer';
  plot.element.append(layer);
  const state = new Map();
  let active = 0;   // handles being dragged

  for (const s of specs) {
    const handle = document.createElement('button');
    handle.type = 'button';
    handle.className = `dp-handle dp-${s.id}`;
    handle.style.setProperty('--dp-color', s.color || '#2457c5');
    handle.dataset.point = s.id;
    layer.append(handle);

    const row = document.createElement('div');
    row.className = 'dp-field';
    const fid = `dp-${s.id}-${Math.random().toString(36).slice(2, 8)}`;
    const label = document.createElement('label');
    label.htmlFor = fid;
    label.textContent = `${s.name} (x, y)`;
    const input = document.createElement('input');
    input.id = fid;
    input.type = 'text';
    input.className = 'dp-input';
    input.autocomplete = 'off';
    input.spellcheck = false;
    const msg = document.createElement('p');
    msg.className = 'dp-message';
    msg.id = `${fid}-msg`;
    msg.setAttribute('role', 'alert');
    msg.hidden = true;
    input.setAttribute('aria-describedby', msg.id);
    row.append(label, input, msg);
    fieldsBox.append(row);

    const st = { spec: s, value: s.value.map(clean), handle, input, msg };
    state.set(s.id, st);

    const describe = () => {
      handle.setAttribute('aria-label', `${s.name} at (${pointText(st.value)}): arrow keys move it, or drag it`);
      input.value = pointText(st.value);
    };
    st.describe = describe;
    describe();

    const move = (v, { fromField = false } = {}) => {
      st.value = v.map((c) => clean(clamp(c)));
      if (!fromField) input.value = pointText(st.value);
      handle.setAttribute('aria-label', `${s.name} at (${pointText(st.value)}): arrow keys move it, or drag it`);
      onChange(s.id, st.value.slice());
    };

    handle.addEventListener('keydown', (e) => {
      const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
      if (!d) return;
      e.preventDefault();
      const k = DRAG_LIMITS.KEY_STEP * (e.shiftKey ? 4 : 1);
      move([st.value[0] + d[0] * k, st.value[1] + d[1] * k]);
    });

    let dragging = false;
    handle.addEventListener('pointerdown', (e) => {
      if (!plot.gl) return;
      dragging = true;
      active += 1;
      handle.setPointerCapture(e.pointerId);
      handle.focus();
      e.preventDefault();
    });
    handle.addEventListener('pointermove', (e) => {
      if (!dragging || !plot.gl) return;
      const r = plot.canvas.getBoundingClientRect();
      const w = plot.gl.screenToWorld(e.clientX - r.left, e.clientY - r.top);
      if (!Number.isFinite(w.x) || !Number.isFinite(w.y)) return;
      const snap = (v) => (e.shiftKey ? v : Math.round(v / DRAG_LIMITS.SNAP) * DRAG_LIMITS.SNAP);
      move([snap(w.x), snap(w.y)]);
    });
    const end = () => {
      if (!dragging) return;
      dragging = false;
      active -= 1;
      onChange(s.id, st.value.slice());   // the figure refits its view
    };
    handle.addEventListener('pointerup', end);
    handle.addEventListener('pointercancel', end);

    // the typed field: "x, y"; each part is a number or arithmetic, evaluated by the core
    input.addEventListener('change', () => {
      const parts = input.value.split(',');
      let problem = '';
      const v = [];
      if (parts.length !== 2) problem = `${s.name}: write two numbers separated by a comma, e.g. 1, 2`;
      else {
        for (const [k, part] of parts.entries()) {
          const r = evalNumber(core, part.trim());
          const axis = k === 0 ? 'x' : 'y';
          if (!r.ok) { problem = `${s.name}, ${axis}: ${r.error}`; break; }
          if (Math.abs(r.value) > DRAG_LIMITS.MAX_ABS) {
            problem = `${s.name}, ${axis}: ${formatCoordinate(r.value)} is outside the figure: each coordinate must be between −${DRAG_LIMITS.MAX_ABS} and ${DRAG_LIMITS.MAX_ABS}`;
            break;
          }
          v.push(r.value);
        }
      }
      msg.textContent = problem;
      msg.hidden = !problem;
      input.setAttribute('aria-invalid', problem ? 'true' : 'false');
      if (!problem) move(v, { fromField: true });
    });
  }

  function place() {
    if (!plot.gl) return;
    const w = plot.canvas.clientWidth, h = plot.canvas.clientHeight;
    for (const st of state.values()) {
      const s = plot.worldToScreen(st.value[0], st.value[1]);
      const inside = Number.isFinite(s.x) && Number.isFinite(s.y) && s.x >= 0 && s.y >= 0 && s.x <= w && s.y <= h;
      st.handle.style.left = `${inside ? s.x : Math.max(0, Math.min(w, s.x || 0))}px`;
      st.handle.style.top = `${inside ? s.y : Math.max(0, Math.min(h, s.y || 0))}px`;
      st.handle.classList.toggle('dp-outside', !inside);
    }
  }

  // after the plot has redrawn for the new size (its own observer, made first, redraws in the same frame)
  const resized = new ResizeObserver(() => requestAnimationFrame(place));
  resized.observe(plot.canvas);

  return {
    get: (id) => state.get(id).value.slice(),
    set(id, v) { const st = state.get(id); st.value = v.map((c) => clean(clamp(c))); st.describe(); },
    place,
    dragging: () => active > 0,
    handles: () => [...state.values()].map((st) => st.handle),
    destroy() { resized.disconnect(); layer.remove(); for (const st of state.values()) st.input.parentElement.remove(); },
  };
}
