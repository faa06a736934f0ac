// fig3d-util.js — what the 3D figures rodrigues.js, slerp.js and hierarchy.js share: the 3D module and its
// calls (the numbers come from the core through src/web/3d/bindings_fig3d.cpp as JSON), one Plot3D on a
// canvas with an orbit view (drag the background, or the arrow keys on the focused canvas), handles over
// the canvas that are buttons (pointer drag, arrow keys), typed vector fields read by the core's
// evalNumber (core.js's reader, called on the 3D module: bindings_core.cpp is linked into both modules, so
// these figures never fetch the 2D one — app.js CORE3D_ONLY), and small display-geometry helpers (rays
// against spheres and planes for the drags).
import { evalNumber } from './core.js';
import { formatNumber, formatCoordinate } from './display.js';
import { createPlot3d, model4 } from './plot3d.js';

export const FIG3D_LIMITS = Object.freeze({
  VIEW_KEY_STEP: 10,     // degrees the view turns per arrow key on the canvas
  HANDLE_KEY_STEP: 5,    // degrees an axis handle turns per arrow key (Shift: x3)
  VECTOR_KEY_STEP: 0.1,  // a point handle moves this far per arrow key (Shift: x5)
  MAX_ABS: 1000,         // typed coordinates within ±this (the core's kFigureVectorMaxAbs)
  DRAG_READOUT_MS: 100,  // while a handle or slider is dragged the view is drawn every frame, the numbers beside it at
                         // most this often (ms), and once more when the drag ends
});

export function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
// Writes that skip what is already there: a drag updates every frame, and an unchanged write still costs
// a style and layout pass (innerHTML is compared with the last HTML written, not re-read).
export function setHtml(e, html) { if (e.tlHtml !== html) { e.innerHTML = html; e.tlHtml = html; } }
export function setText(e, t) { if (e.textContent !== t) e.textContent = t; }
export function setAttr(e, k, v) { if (e.getAttribute(k) !== v) e.setAttribute(k, v); }
export const vecText = (v, d = 3) => `(${v.map((x) => formatCoordinate(x, d)).join(', ')})`;
export const num = (x, d = 4) => formatNumber(x, { decimals: d });

// linkCss(...names): the shared css/fig3d.css and each named figure's own css/<name>.css, each linked once
// (marked data-<name>-css), e.g. linkCss('camera', 'projection').
export function linkCss(...names) {
  for (const name of ['fig3d', ...names]) {
    if (document.querySelector(`link[data-${name}-css]`)) continue;
    const l = document.createElement('link');
    l.rel = 'stylesheet';
    l.href = new URL(`../css/${name}.css`, import.meta.url).href;
    l.dataset[`${name}Css`] = '1';
    document.head.append(l);
  }
}

// The 3D module (transformlab3d), loaded once, when a 3D figure opens.
export async function load3d() {
  const m = await import('./wasm3d.js');
  return m.loadCore3d();
}
// A core JSON answer: { ok: true, j } or { ok: false, error, field, code }.
export function call3d(m3, name, ...args) {
  const j = JSON.parse(m3[name](...args));
  if (j.error !== undefined) return { ok: false, error: j.error, field: j.field || '', code: j.code };
  return { ok: true, j };
}

// A readout (the numbers, matrices and texts beside a view): now() writes it at once; drag() at once or, when it
// was written less than DRAG_READOUT_MS ago, once that time is up (one rewrite of MathML matrices costs a layout
// and a repaint: every frame of a drag they would take more time than the drawing); flush() when the drag ends.
export function createReadout(write, ms = FIG3D_LIMITS.DRAG_READOUT_MS) {
  let at = -Infinity, timer = 0;
  const now = () => { if (timer) { clearTimeout(timer); timer = 0; } at = performance.now(); write(); };
  return {
    now,
    drag() { if (performance.now() - at >= ms) now(); else if (!timer) timer = setTimeout(now, ms); },
    flush() { if (timer) now(); },
    cancel() { if (timer) clearTimeout(timer); timer = 0; },
  };
}
// Whether a pointer is down on `el` (a range slider being dragged): { down() }; onEnd when it comes up.
export function pointerHeld(el, onEnd) {
  let held = false;
  el.addEventListener('pointerdown', () => { held = true; });
  const up = () => { if (held) { held = false; if (onEnd) onEnd(); } };
  window.addEventListener('pointerup', up);
  window.addEventListener('pointercancel', up);
  return { down: () => held, dispose() { window.removeEventListener('pointerup', up); window.removeEventListener('pointercancel', up); } };
}

// Colours and model matrices as plot3d.js makes them (one spelling for all 3D figures).
export { colour, model4 } from './plot3d.js';

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const add = (a, b, s = 1) => [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
// The pointer's ray against the sphere |x| = r (the near side; the silhouette point when it misses).
export function raySphere(ray, r) {
  const o = ray.origin, d = ray.direction;
  const b = dot(o, d), c = dot(o, o) - r * r, disc = b * b - c;
  if (disc >= 0) return add(o, d, -b - Math.sqrt(disc));
  const p = add(o, d, -b);   // the closest point of the ray to the centre, pushed out to the sphere
  const n = Math.hypot(...p) || 1;
  return p.map((x) => (x * r) / n);
}
// The ray against the plane through p with normal n (null when parallel).
export function rayPlane(ray, p, n) {
  const den = dot(ray.direction, n);
  if (Math.abs(den) < 1e-9) return null;
  const s = dot(add(p, ray.origin, -1), n) / den;
  return add(ray.origin, ray.direction, s);
}

// Pointer capture for a drag; a pointer that is already gone cannot be captured (the drag still works over the element).
function capture(target, e) {
  try { target.setPointerCapture(e.pointerId); } catch { /* no such pointer any more */ }
}

// One Plot3D (plot3d.js createPlot3d) in `slot`, with an orbit view: drag the background, or the arrow keys
// on the focused canvas. draw(p) fills the scene and may return labels [{ at, text, className }];
// now() draws at once, redraw() at the next frame; onView() runs after each drawing (to place handles).
// Returns { plot, canvas, layer (for handles), view: {yaw, pitch, dist}, now, redraw, project, ray, destroy }.
// fitHalfWidth (optional): the distance grows on a narrow canvas so that ±fitHalfWidth about the target fits across.
export function createView3d(slot, m3, { label, yaw = 30, pitch = 20, dist = 4.2, fovy = 40, target = [0, 0, 0], draw, onView, fitHalfWidth = 0 } = {}) {
  const wrap = el('div', 'f3-canvas-wrap');
  slot.append(wrap);
  const p3 = createPlot3d(wrap, m3, { label, className: 'f3-plot' });
  const canvas = p3.canvas;
  canvas.tabIndex = 0;
  canvas.setAttribute('aria-roledescription', 'turnable 3D view: arrow keys turn it');
  const layer = el('div', 'dp-layer');
  p3.element.append(layer);
  const plot = p3.gl;
  const view = { yaw, pitch, dist };
  if (plot) plot.setTarget(...target);
  let frame = 0;
  const now = () => {
    if (!plot) return;
    const aspect = canvas.clientWidth / Math.max(1, canvas.clientHeight);
    const fit = fitHalfWidth && aspect > 0 ? fitHalfWidth / (Math.tan((fovy * Math.PI) / 360) * aspect) : 0;
    plot.setView(view.yaw, view.pitch, Math.max(view.dist, fit), fovy, false);
    plot.setBackground(1, 1, 1);
    p3.draw((p) => draw(p));
    if (onView) onView();
  };
  const redraw = () => {
    if (frame) return;
    frame = requestAnimationFrame(() => { frame = 0; now(); });
  };
  const turn = (dy, dp) => { view.yaw = (view.yaw + dy + 360) % 360; view.pitch = Math.max(-85, Math.min(85, view.pitch + dp)); now(); };
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; capture(canvas, e); });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    turn(-(e.clientX - drag.x) * 0.4, (e.clientY - drag.y) * 0.4);
    drag = { x: e.clientX, y: e.clientY };
  });
  const end = () => { drag = null; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('keydown', (e) => {
    const s = FIG3D_LIMITS.VIEW_KEY_STEP;
    const k = { ArrowLeft: [-s, 0], ArrowRight: [s, 0], ArrowUp: [0, s], ArrowDown: [0, -s] }[e.key];
    if (!k) return;
    e.preventDefault();
    turn(...k);
  });
  // createPlot3d redraws on a size change; the handles are placed again then too
  const ro = new ResizeObserver(() => redraw());
  ro.observe(canvas);
  return {
    plot, canvas, layer, view, redraw, now,
    // a world point -> [px, py, depth] within the canvas, or null behind the eye
    project: (p) => { const r = p3.project(p[0], p[1], p[2]); return r[2] < 0 || r[2] > 1 ? null : r; },
    ray: (clientX, clientY) => { const b = canvas.getBoundingClientRect(); return p3.unproject(clientX - b.left, clientY - b.top); },
    destroy() { ro.disconnect(); if (frame) cancelAnimationFrame(frame); p3.destroy(); wrap.remove(); },
  };
}

// A handle over the view: a focusable button, dragged with the pointer (onDrag(ray, event)) and moved with
// the arrow keys (onKey(dx, dy, shift) with dx, dy in -1, 0, 1; PageUp/PageDown give dz as a third).
export function createHandle(v3, { name, color, onDrag, onKey, onEnd }) {
  const h = el('button', 'dp-handle f3-handle');
  h.type = 'button';
  h.setAttribute('aria-label', name);
  h.style.setProperty('--dp-color', color);
  v3.layer.append(h);
  let dragging = false;
  h.addEventListener('pointerdown', (e) => { dragging = true; capture(h, e); e.preventDefault(); h.focus(); });
  h.addEventListener('pointermove', (e) => { if (dragging) onDrag(v3.ray(e.clientX, e.clientY), e); });
  const end = () => { if (dragging) { dragging = false; if (onEnd) onEnd(); } };
  h.addEventListener('pointerup', end);
  h.addEventListener('pointercancel', end);
  h.addEventListener('keydown', (e) => {
    const k = { ArrowLeft: [-1, 0, 0], ArrowRight: [1, 0, 0], ArrowUp: [0, 1, 0], ArrowDown: [0, -1, 0], PageUp: [0, 0, 1], PageDown: [0, 0, -1] }[e.key];
    if (!k) return;
    e.preventDefault();
    onKey(k[0], k[1], k[2], e.shiftKey);
  });
  return {
    element: h,
    place(p) {
      const r = v3.project(p);
      h.hidden = !r;
      if (r) { h.style.left = `${r[0]}px`; h.style.top = `${r[1]}px`; }
    },
    dragging: () => dragging,
  };
}

// Three (or n) typed numbers under one label, read by the core's evalNumber when changed (m3: the 3D module):
// onChange([x, y, z]) with a good value; a bad one shows a message naming the field, the last good stays.
export function createVectorField(m3, box, { id, label, names = ['x', 'y', 'z'], value, onChange, max = FIG3D_LIMITS.MAX_ABS }) {
  const fs = el('fieldset', 'f3-vector');
  fs.append(el('legend', '', label));
  const row = el('div', 'f3-vector-row');
  const msg = el('p', 'dp-message');
  msg.id = `${id}-msg`;
  msg.setAttribute('role', 'alert');
  msg.hidden = true;
  const inputs = names.map((n, i) => {
    const l = el('label', 'f3-cell');
    const input = el('input', 'dp-input f3-num');
    input.id = `${id}-${i}`;
    input.type = 'text';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.setAttribute('aria-describedby', msg.id);
    l.htmlFor = input.id;
    l.append(el('span', '', n), input);
    row.append(l);
    return input;
  });
  fs.append(row, msg);
  box.append(fs);
  let good = value.slice();
  const show = (v) => { good = v.slice(); inputs.forEach((inp, i) => { inp.value = formatNumber(v[i], { decimals: 4 }); inp.setAttribute('aria-invalid', 'false'); }); msg.hidden = true; };
  const read = () => {
    const out = [];
    for (let i = 0; i < inputs.length; i++) {
      const r = evalNumber(m3, inputs[i].value);
      let problem = '';
      if (!r.ok) problem = `${names[i]}: ${r.error}`;
      else if (Math.abs(r.value) > max) problem = `${names[i]}: ${formatNumber(r.value)} is outside −${max}…${max}`;
      if (problem) {
        inputs[i].setAttribute('aria-invalid', 'true');
        msg.textContent = `${label}, ${problem}; the figure keeps ${vecText(good)}.`;
        msg.hidden = false;
        return;
      }
      inputs[i].setAttribute('aria-invalid', 'false');
      out.push(r.value);
    }
    msg.hidden = true;
    onChange(out);
  };
  inputs.forEach((inp) => inp.addEventListener('change', read));
  show(value);
  return {
    set: show,
    get: () => good.slice(),
    // a problem found elsewhere (the core refused the value): said here, the last good value shown again
    refuse(text) { msg.textContent = text; msg.hidden = false; inputs.forEach((inp) => inp.setAttribute('aria-invalid', 'true')); },
    inputs,
  };
}

// A range slider with a typed twin. onChange(value).
// onChange(value, { dragging }): dragging while the pointer holds the slider; onEnd() when it lets go.
export function createNumberControl(m3, box, { id, label, min, max, step, value, onChange, onEnd, unit = '' }) {
  const wrap = el('div', 'f3-number');
  wrap.innerHTML = `<label for="${id}-range">${label}</label>
    <input id="${id}-range" type="range" min="${min}" max="${max}" step="${step}">
    <label for="${id}-text" class="f3-typed-label">${label} typed</label>
    <input id="${id}-text" class="dp-input f3-num" type="text" autocomplete="off" spellcheck="false" aria-describedby="${id}-msg">
    <p id="${id}-msg" class="dp-message" role="alert" hidden></p>`;
  box.append(wrap);
  const range = wrap.querySelector('input[type=range]'), text = wrap.querySelector('input[type=text]'), msg = wrap.querySelector('.dp-message');
  let v = value;
  const set = (x) => { v = x; range.value = String(Math.max(min, Math.min(max, x))); text.value = formatNumber(x, { decimals: 4 }); text.setAttribute('aria-invalid', 'false'); msg.hidden = true; };
  set(value);
  const held = pointerHeld(range, onEnd);
  range.addEventListener('input', () => { set(Number(range.value)); onChange(v, { dragging: held.down() }); });
  text.addEventListener('change', () => {
    const r = evalNumber(m3, text.value);
    let problem = '';
    if (!r.ok) problem = r.error;
    else if (r.value < min || r.value > max) problem = `${formatNumber(r.value)} is outside ${formatNumber(min)}…${formatNumber(max)}${unit}`;
    if (problem) {
      msg.textContent = `${label}: ${problem}; the figure keeps ${formatNumber(v)}${unit}.`;
      msg.hidden = false;
      text.setAttribute('aria-invalid', 'true');
      return;
    }
    set(r.value);
    onChange(v, { dragging: false });
  });
  return { set, get: () => v, range, text, dispose: held.dispose };
}

// The world axes and a unit sphere drawn as three great circles.
export function addAxesAndSphere(p, { axes = 1.5, sphere = 1, at = [0, 0, 0] } = {}) {
  const [x, y, z] = at;
  p.addArrow(x, y, z, x + axes, y, z, 1.5, 0.8, 0.25, 0.2, 0.9);
  p.addArrow(x, y, z, x, y + axes, z, 1.5, 0.2, 0.6, 0.25, 0.9);
  p.addArrow(x, y, z, x, y, z + axes, 1.5, 0.2, 0.35, 0.85, 0.9);
  if (sphere) {
    p.addRing(model4([[1, 0, 0], [0, 1, 0], [0, 0, 1]], at), sphere, 1, 0.6, 0.64, 0.7, 0.6);
    p.addRing(model4([[0, 0, 1], [1, 0, 0], [0, 1, 0]], at), sphere, 1, 0.6, 0.64, 0.7, 0.6);
    p.addRing(model4([[0, 1, 0], [0, 0, 1], [1, 0, 0]], at), sphere, 1, 0.6, 0.64, 0.7, 0.6);
  }
}
