// frame.js — the "Frame" figure (CS184 lecture 4, coordinate systems): the columns of a matrix as the axes
// and origin of a frame. F(u, v, o) = [u v o; 0 0 1] takes frame coordinates (a, b) to the world point
// o + a·u + b·v (column vectors, p′ = F·p). The frame's axes u, v and origin o are drawn over the world
// grid; their tips and the origin are dragged (or moved with the arrow keys, or typed); a point given in
// frame coordinates is shown with both coordinate readouts; F is shown live, and its inverse (world to
// frame) where it exists — a degenerate frame (u ∥ v) is explained on the figure.
//
// Deep link / mount params (URLSearchParams):
//   #fig=frame&m=M(0.7071,0,1,0.7071,-2,1)  the frame matrix F as an expression (its columns are u, v, o;
//                                           default the lecture's frame o = (1,1), u = (√2/2, √2/2), v = (0,−2))
//   mark=a,b                                the point's frame coordinates (default 2,1; also ["2","1"])
//   hide=matrix                             F and F⁻¹ are not shown (a worksheet step asks for F)
// mount(container, { core, params }) -> { unmount(), set(name, [x, y]), get() }
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE } from './plot.js';
import { evalTransform, evalNumber, invert, applyPoint, det, classify } from './core.js';
import { formatCoordinate as fmt, formatPoint, formatNumber } from './display.js';

// The figure's limits: each coordinate of u, v, o and (a, b) within ±MAX_ABS (typed, linked, dragged or
// moved by keys); arrow keys move a handle by KEY_STEP (Shift: KEY_STEP_BIG); a drag snaps to DRAG_SNAP.
export const FRAME_LIMITS = Object.freeze({ MAX_ABS: 100, KEY_STEP: 0.1, KEY_STEP_BIG: 1, DRAG_SNAP: 0.05 });
const DEFAULT_M = 'M(sqrt(2)/2, 0, 1, sqrt(2)/2, -2, 1)';
const DEFAULT_MARK = [2, 1];
const HUE = { u: '#c2410c', v: '#1b7f3b', o: '#2457c5', p: '#7c3aed' };

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// mark=a,b or ["a","b"] (a worksheet's evaluated mark) -> [a, b] or null
function parseMark(text) {
  if (!text) return null;
  let v = null;
  try { v = JSON.parse(text); } catch (e) { v = String(text).split(','); }
  if (!Array.isArray(v) || v.length !== 2) return null;
  const p = v.map((x) => (typeof x === 'string' && x.trim() === '' ? NaN : Number(x)));
  return p.every((x) => Number.isFinite(x) && Math.abs(x) <= FRAME_LIMITS.MAX_ABS) ? p : null;
}

const inRange = (x) => Number.isFinite(x) && Math.abs(x) <= FRAME_LIMITS.MAX_ABS;
const snap = (x, s) => { const r = Math.round(x / s) * s; return Math.abs(r) < 1e-12 ? 0 : Number(r.toFixed(10)); };

export function mount(container, { core, params = new URLSearchParams() } = {}) {
  const hideMatrix = params.get('hide') === 'matrix';
  const problems = [];
  // the frame from m= (its columns), else the lecture's
  let F0 = evalTransform(core, DEFAULT_M).matrix;
  if (params.get('m')) {
    const r = evalTransform(core, params.get('m'));
    const affine = r.ok && r.matrix[6] === 0 && r.matrix[7] === 0 && r.matrix[8] === 1;
    const fits = r.ok && [0, 1, 2, 3, 4, 5].every((i) => inRange(r.matrix[i]));
    if (!r.ok) problems.push(`The link's m= could not be read (${r.error}); the lecture's frame is shown instead.`);
    else if (!affine) problems.push('The link\'s m= is not a frame matrix (its bottom row must be 0 0 1); the lecture\'s frame is shown instead.');
    else if (!fits) problems.push(`The link's m= has an entry beyond ±${FRAME_LIMITS.MAX_ABS}; the lecture's frame is shown instead.`);
    else F0 = r.matrix;
  }
  let mark = DEFAULT_MARK.slice();
  if (params.get('mark')) {
    const m = parseMark(params.get('mark'));
    if (m) mark = m;
    else problems.push(`The link's mark= is not two numbers within ±${FRAME_LIMITS.MAX_ABS}; the point (${DEFAULT_MARK.join(', ')}) is used instead.`);
  }
  const state = {
    u: [F0[0], F0[3]], v: [F0[1], F0[4]], o: [F0[2], F0[5]], p: mark,
  };
  const frameMatrix = () => [state.u[0], state.v[0], state.o[0], state.u[1], state.v[1], state.o[1], 0, 0, 1];

  const root = el('section', 'figure figure-frame');
  root.setAttribute('aria-labelledby', 'frame-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="frame-title">Frame: the columns of a matrix as axes</h1>
      <p class="lead">A frame is an origin <strong>o</strong> and two axes <strong>u</strong>, <strong>v</strong>, given in
        world coordinates. The point with frame coordinates (a, b) is <strong>o + a·u + b·v</strong>, so
        F(u, v, o) = [u v o; 0 0 1] — its columns are the axes and the origin — takes frame coordinates to world
        coordinates. Drag the origin or an axis's tip, move them with the arrow keys, or type them.</p>
    </header>
    <div class="frame-layout">
      <div class="frame-side">
        <fieldset class="frame-fields"><legend>The frame, in world coordinates</legend></fieldset>
        <p class="frame-field-error" role="alert" hidden></p>
        <div class="frame-readout">
          <div class="frame-math-f"></div>
          <p class="frame-det"></p>
          <p class="frame-coords" aria-live="polite"></p>
          <div class="frame-math-inv"></div>
          <p class="frame-back"></p>
        </div>
        <div class="frame-degenerate" role="alert" hidden></div>
        <p class="frame-problems" role="status" hidden></p>
        <p class="hint">Fields take arithmetic: <code>sqrt(2)/2</code>, <code>cos(45)</code> (degrees). Arrow keys move
          a focused handle by ${FRAME_LIMITS.KEY_STEP} (Shift: ${FRAME_LIMITS.KEY_STEP_BIG}); the point's keys change its
          frame coordinates a (← →) and b (↑ ↓).</p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=frame">Link to this figure</a></p>
      </div>
      <figure class="panel frame-panel">
        <div class="plot-slot"></div>
        <p class="caption"><span class="swatch" style="--hue:${HUE.u};border-color:${HUE.u}"></span> u
          <span class="swatch" style="border-color:${HUE.v}"></span> v
          <span class="swatch" style="border-color:${HUE.o}"></span> o and the frame's grid
          <span class="swatch" style="border-color:${HUE.p}"></span> the point o + a·u + b·v</p>
      </figure>
    </div>`;
  container.appendChild(root);
  const $ = (s) => root.querySelector(s);
  const plot = createPlot($('.plot-slot'), core, { label: '', className: 'plot-frame' });
  const problemsEl = $('.frame-problems');
  if (problems.length) { problemsEl.textContent = problems.join(' '); problemsEl.hidden = false; }
  const fieldError = $('.frame-field-error');

  // ---- typed fields: u, v, o (world) and (a, b) (frame coordinates) --------------------------------
  const NAMES = {
    o: ['origin o', 'o'], u: ['axis u', 'u'], v: ['axis v', 'v'], p: ['point, frame coordinates (a, b)', 'p'],
  };
  const inputs = {};
  const fieldset = $('.frame-fields');
  for (const key of ['u', 'v', 'o', 'p']) {
    const row = el('div', `frame-row frame-row-${key}`);
    row.append(el('span', 'frame-row-name', key === 'p' ? '(a, b)' : key));
    inputs[key] = [0, 1].map((i) => {
      const coord = key === 'p' ? ['a', 'b'][i] : ['x', 'y'][i];
      const input = el('input', 'frame-input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.spellcheck = false;
      input.setAttribute('aria-label', key === 'p' ? `Frame coordinate ${coord} of the point` : `${NAMES[key][0]}, ${coord}`);
      input.addEventListener('change', () => typed(key, i, input));
      input.addEventListener('keydown', (e) => { if (e.key === 'Enter') typed(key, i, input); });
      row.append(input);
      return input;
    });
    fieldset.append(row);
  }
  function typed(key, i, input) {
    const label = input.getAttribute('aria-label');
    const r = evalNumber(core, input.value);
    if (!r.ok || !inRange(r.value)) {
      fieldError.textContent = r.ok ? `${label}: ${formatNumber(r.value)} is outside the figure's plane: each coordinate must be between −${FRAME_LIMITS.MAX_ABS} and ${FRAME_LIMITS.MAX_ABS}. The last good value is kept.`
        : `${label}: ${r.error}. The last good value is kept.`;
      fieldError.hidden = false;
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    fieldError.hidden = true;
    input.removeAttribute('aria-invalid');
    if (state[key][i] === r.value) return;
    state[key][i] = r.value;
    update({ refit: true, keepField: input });
  }

  // ---- handles over the plot: o, the tips o + u and o + v, and the point -----------------------------
  const layer = el('div', 'frame-handles');
  plot.element.append(layer);
  const handles = {};
  const worldOf = (key) => {
    if (key === 'o') return state.o;
    if (key === 'u') return [state.o[0] + state.u[0], state.o[1] + state.u[1]];
    if (key === 'v') return [state.o[0] + state.v[0], state.o[1] + state.v[1]];
    const r = applyPoint(core, frameMatrix(), state.p[0], state.p[1]);
    return [r.x, r.y];
  };
  // move a handle to the world point w (drag or keys); the point's handle sets (a, b) through F⁻¹
  function moveTo(key, w) {
    if (!w.every(inRange)) return false;
    if (key === 'o') state.o = w;
    else if (key === 'u' || key === 'v') {
      const d = [w[0] - state.o[0], w[1] - state.o[1]];
      if (!d.every(inRange)) return false;
      state[key] = d;
    } else {
      const inv = invert(core, frameMatrix());
      if (!inv.ok) return false;   // a degenerate frame names no point off its line
      const r = applyPoint(core, inv.matrix, w[0], w[1]);
      if (!r.ok || ![r.x, r.y].every(inRange)) return false;
      state.p = [r.x, r.y];
    }
    return true;
  }
  for (const key of ['o', 'u', 'v', 'p']) {
    const b = el('button', `frame-handle frame-handle-${key}`, key === 'p' ? '' : key);
    b.type = 'button';
    b.style.setProperty('--hue', HUE[key]);
    b.dataset.key = key;
    let dragging = false;
    b.addEventListener('pointerdown', (e) => {
      dragging = true;
      b.setPointerCapture(e.pointerId);
      b.focus();
      e.preventDefault();
    });
    b.addEventListener('pointermove', (e) => {
      if (!dragging || !plot.gl) return;
      const rect = plot.canvas.getBoundingClientRect();
      const w = plot.gl.screenToWorld(e.clientX - rect.left, e.clientY - rect.top);
      if (moveTo(key, [snap(w.x, FRAME_LIMITS.DRAG_SNAP), snap(w.y, FRAME_LIMITS.DRAG_SNAP)])) update({ refit: false });
    });
    const end = () => { if (dragging) { dragging = false; update({ refit: true }); } };
    b.addEventListener('pointerup', end);
    b.addEventListener('pointercancel', end);
    b.addEventListener('keydown', (e) => {
      const dirs = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
      const d = dirs[e.key];
      if (!d) return;
      e.preventDefault();
      const s = e.shiftKey ? FRAME_LIMITS.KEY_STEP_BIG : FRAME_LIMITS.KEY_STEP;
      if (key === 'p') {   // the point moves in frame coordinates: a with ← →, b with ↑ ↓
        const q = [snap(state.p[0] + d[0] * s, 1e-9), snap(state.p[1] + d[1] * s, 1e-9)];
        if (q.every(inRange)) { state.p = q; update({ refit: true }); }
        return;
      }
      const w = worldOf(key);
      if (moveTo(key, [snap(w[0] + d[0] * s, 1e-9), snap(w[1] + d[1] * s, 1e-9)])) update({ refit: true });
    });
    layer.append(b);
    handles[key] = b;
  }

  // ---- drawing and readouts -------------------------------------------------------------------------
  let view = null;
  const link = $('.deeplink');
  function fitView() {
    const pts = ['o', 'u', 'v', 'p'].map(worldOf);
    pts.push([state.o[0] + state.u[0] + state.v[0], state.o[1] + state.u[1] + state.v[1]]);
    return fitBounds(pts, { pad: 0.2, minSize: 4 });
  }

  function update({ refit = true, keepField = null } = {}) {
    const F = frameMatrix();
    const inv = invert(core, F);
    const world = applyPoint(core, F, state.p[0], state.p[1]);
    if (refit || !view) view = fitView();
    // the fields show the state (except the one being typed in)
    for (const key of ['u', 'v', 'o', 'p']) {
      inputs[key].forEach((input, i) => { if (input !== keepField) input.value = formatNumber(state[key][i]); });
    }
    // readouts
    $('.frame-math-f').innerHTML = hideMatrix
      ? '<p class="frame-hidden">F is not shown here: this step asks you to write it down.</p>'
      : matrixToMathML(F, { label: 'F' });
    const d = det(core, F);
    $('.frame-det').textContent = `det F = ux·vy − vx·uy = ${d === null ? 'too large for double precision' : formatNumber(d, { decimals: 4 })}`;
    const [a, b] = state.p;
    $('.frame-coords').textContent = `Frame coordinates (a, b) = (${fmt(a)}, ${fmt(b)}) → world coordinates o + a·u + b·v = ${formatPoint(world)}`;
    root.dataset.world = `${fmt(world.x)},${fmt(world.y)}`;
    const degenerate = $('.frame-degenerate');
    if (inv.ok) {
      degenerate.hidden = true;
      const back = applyPoint(core, inv.matrix, world.x, world.y);
      $('.frame-math-inv').innerHTML = hideMatrix ? '' : matrixToMathML(inv.matrix, { label: 'F⁻¹' });
      $('.frame-back').textContent = `World to frame: F⁻¹·${formatPoint(world)} = ${formatPoint(back)}`;
    } else {
      $('.frame-math-inv').innerHTML = '';
      $('.frame-back').textContent = 'World to frame: F⁻¹ does not exist.';
      const rank = classify(core, F).rank;
      degenerate.replaceChildren(
        el('strong', '', rank <= 1 ? 'A degenerate frame: u = v = 0. ' : 'A degenerate frame: u and v are parallel. '),
        document.createTextNode(rank <= 1
          ? 'Every pair (a, b) names the origin o itself, so no other world point has frame coordinates, and o has all of them: there is no world-to-frame matrix. '
          : 'Every point o + a·u + b·v lies on one line through o (drawn dashed), so a world point off that line has no frame coordinates, and a point on it has infinitely many: there is no world-to-frame matrix. '),
        el('span', 'frame-core-says', `The core: ${inv.error}.`));
      degenerate.hidden = false;
    }
    link.href = `#fig=frame&m=${encodeURIComponent(`M(${[F[0], F[1], F[2], F[3], F[4], F[5]].map((x) => core.formatNumber(x)).join(',')})`)}`
      + `&mark=${encodeURIComponent(`${core.formatNumber(a)},${core.formatNumber(b)}`)}${hideMatrix ? '&hide=matrix' : ''}`;
    draw(F, inv.ok, world);
  }

  function draw(F, invertible, world) {
    const [ox, oy] = state.o, [ux, uy] = state.u, [vx, vy] = state.v;
    const [a, b] = state.p;
    const mid = [ox + a * ux, oy + a * uy];
    plot.canvas.setAttribute('aria-label', `The world grid with a frame: origin o at ${formatPoint({ x: ox, y: oy })}, `
      + `axis u = ${formatPoint({ x: ux, y: uy })}, axis v = ${formatPoint({ x: vx, y: vy })}; the point with frame `
      + `coordinates (${fmt(a)}, ${fmt(b)}) is at ${formatPoint(world)} in the world.`);
    plot.draw((p) => {
      p.setBackground('#ffffff');
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addAxes('#3b4350', 1.25);
      if (invertible) {
        p.addGrid(F, 12, 1, `${HUE.o}2e`, 1);
        p.addPolygon(F, UNIT_SQUARE, `${HUE.o}1c`, `${HUE.o}66`, 1, false);
      } else {
        // the line every frame point lies on (u, else v, else nothing but o)
        const dir = Math.hypot(ux, uy) > 0 ? [ux, uy] : [vx, vy];
        const len = Math.hypot(dir[0], dir[1]);
        if (len > 0) {
          const k = 200 / len;
          p.addPolyline(IDENTITY, [ox - k * dir[0], oy - k * dir[1], ox + k * dir[0], oy + k * dir[1]], '#b3261e', 1.5, true, false);
        }
      }
      // the way to the point: a steps along u, then b along v
      p.addPolyline(IDENTITY, [ox, oy, mid[0], mid[1], world.x, world.y], `${HUE.p}aa`, 1.5, true, false);
      p.addArrow(ox, oy, ox + ux, oy + uy, HUE.u, 2.5);
      p.addArrow(ox, oy, ox + vx, oy + vy, HUE.v, 2.5);
      p.addPoint(ox, oy, HUE.o, 5);
      p.addPoint(world.x, world.y, HUE.p, 5);
      return [
        { x: world.x, y: world.y, text: `(${fmt(a)}, ${fmt(b)}) in the frame = ${formatPoint(world)}`, color: HUE.p, anchor: 'ne' },
        { x: ox, y: oy, text: `o ${formatPoint({ x: ox, y: oy })}`, color: HUE.o, anchor: 'sw' },
      ];
    }, { view, fit: true, listUnplaced: true });
    placeHandles();
  }

  function placeHandles() {
    for (const key of ['o', 'u', 'v', 'p']) {
      const w = worldOf(key);
      const s = plot.worldToScreen(w[0], w[1]);
      const h = handles[key];
      const visible = Number.isFinite(s.x) && Number.isFinite(s.y);
      h.style.left = `${visible ? s.x : -100}px`;
      h.style.top = `${visible ? s.y : -100}px`;
      const where = formatPoint({ x: w[0], y: w[1] });
      const name = key === 'o' ? `Origin o, at ${where}`
        : key === 'p' ? `Point with frame coordinates (${fmt(state.p[0])}, ${fmt(state.p[1])}), at ${where}`
          : `Tip of axis ${key} = ${formatPoint({ x: state[key][0], y: state[key][1] })}, at o + ${key} = ${where}`;
      h.setAttribute('aria-label', `${name}: drag, or use the arrow keys`);
    }
  }
  const observer = new ResizeObserver(() => requestAnimationFrame(placeHandles));
  observer.observe(plot.canvas);

  update();
  return {
    get: () => ({ u: state.u.slice(), v: state.v.slice(), o: state.o.slice(), p: state.p.slice(), F: frameMatrix() }),
    set(key, value) { if (state[key] && value.every(inRange)) { state[key] = value.slice(); update(); } },
    unmount() { observer.disconnect(); plot.destroy(); root.remove(); },
  };
}
