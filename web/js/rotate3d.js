// rotate3d.js — the "Rotations in 3D" figure: an asymmetric object (the letter F or a paper plane) with
// its body axes, turned by three Euler angles in any of the 12 orders (intrinsic or extrinsic), with the
// three gimbal rings drawn nested (outer = the first rotation of the intrinsic order); at gimbal lock
// the two aligned rings light up and a message says which. The same rotation is shown, and editable,
// as the matrix, axis–angle, rotation vector, quaternion and Euler angles: every conversion is done by the
// core (core3d.js → transformlab3d). The quaternion is shown and typed in the order chosen beside it: w x y z
// (scalar first, the default and the project's order) or x y z w (scalar last); its legend and labels say which. Drag on the view (arcball) or use the arrow keys on
// it; a button compares "Rx(90) then Ry(90)" with the other order, side by side.
//
// Deep link / mount params (URLSearchParams):
//   #fig=rotate3d&order=XYZ&e=30,20,10     order: one of the 12 orders, upper case intrinsic, lower case
//                                          extrinsic (default XYZ); e: the three angles in degrees
//   #fig=rotate3d&q=0.92,0.38,0,0          q: a quaternion w, x, y, z (normalized; wins over e)
// Numbers are formatted by display.js; typed numbers are read by the core's expression language (evalNumber
// of core.js on the 3D module, which has the same bindings: "90", "45/2"). The router does not fetch the 2D
// module for this figure (app.js CORE3D_ONLY): the `core` it passes is null.
// mount(container, { params }) -> { unmount(), state() }
import { loadCore3d } from './wasm3d.js';
import { createPlot3d, colour, model4 } from './plot3d.js';
import { fromEuler, fromMatrix, fromQuaternion, fromQuaternionInOrder, quaternionOrder, fromAxisAngle, fromRotationVector, turn } from './core3d.js';
import { evalNumber } from './core.js';
import { formatNumber } from './display.js';

export const ROTATE3D_LIMITS = Object.freeze({
  ANGLE_MAX_ABS: 360,      // a typed axis–angle angle or rotation-vector length within ±this (degrees)
  DRAG_DEG_PER_PX: 0.5,    // arcball: degrees turned per CSS pixel dragged
  KEY_STEP_DEG: 5,         // arrow keys on the view (Shift: 1)
  DRAG_FIELDS_MS: 100,     // while the object is dragged the view is drawn every frame, the fields at most this often
                           // (ms; every frame's numbers are unreadable, and rewriting 30 fields costs a layout
                           // and a repaint of the panel per frame); they show the last turn when the drag ends
});
const LETTERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const AXIS_INDEX = { X: 0, Y: 1, Z: 2 };
const AXIS_HUE = ['#c8372d', '#2b8a3e', '#2457c5'];
const C = { object: '#d0612a', plane: '#7a5cc7', ink: '#3b4350', lock: '#e09a00', world: '#aab1bd', a: '#d0612a', b: '#2a8f8f' };
const RING_RADIUS = [1.75, 1.58, 1.41];     // outer, middle, inner
const fmt = (x) => formatNumber(x, { decimals: 4 });
const fmtDeg = (x) => `${formatNumber(x, { decimals: 2 })}°`;
const ORDINAL = ['first', 'second (middle)', 'third'];
// the two orders a quaternion may be typed in (the letters' places come from the core: quaternionOrder)
const QUAT_ORDERS = {
  wxyz: { option: 'w x y z (scalar first)', legend: 'Quaternion in the order (w, x, y, z): scalar first' },
  xyzw: { option: 'x y z w (scalar last)', legend: 'Quaternion in the order (x, y, z, w): scalar last' },
};
const QUAT_ORDER_DEFAULT = 'wxyz';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// Numbers "a,b,c" from a link; null when not exactly n finite numbers.
function numbers(text, n) {
  const parts = String(text).split(',');
  if (parts.length !== n) return null;
  const v = parts.map((s) => (s.trim() === '' ? NaN : Number(s)));
  return v.every(Number.isFinite) ? v : null;
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  const core3d = await loadCore3d();
  const core = core3d;   // evalNumber (bindings_core.cpp is in both modules)
  const problems = [];
  let letters = 'XYZ', intrinsic = true;
  if (params.has('order')) {
    const o = params.get('order');
    if (LETTERS.includes(o.toUpperCase()) && (o === o.toUpperCase() || o === o.toLowerCase())) {
      letters = o.toUpperCase();
      intrinsic = o === o.toUpperCase();
    } else problems.push(`order=${o} is not one of the 12 orders (XYZ … ZYZ intrinsic, xyz … zyz extrinsic); XYZ is used`);
  }
  const orderName = () => (intrinsic ? letters : letters.toLowerCase());
  const proper = () => letters[0] === letters[2];
  const middleRange = () => (proper() ? [0, 180] : [-90, 90]);
  let eul = [30, 20, 10];
  let R = null;
  if (params.has('e')) {
    const v = numbers(params.get('e'), 3);
    const [lo, hi] = middleRange();
    if (v && Math.abs(v[0]) <= 180 && Math.abs(v[2]) <= 180 && v[1] >= lo && v[1] <= hi) eul = v;
    else problems.push(`e=${params.get('e')} is not three angles (first and third within ±180, the middle from ${lo} to ${hi}); 30,20,10 is used`);
  }
  if (params.has('q')) {
    const v = numbers(params.get('q'), 4);
    const r = v ? fromQuaternion(core3d, v) : null;
    if (r && r.ok) R = r;
    else problems.push(`q=${params.get('q')} is not a quaternion w,x,y,z other than 0; the angles are used`);
  }

  const root = el('section', 'figure figure-rotate3d');
  root.setAttribute('aria-labelledby', 'rot3-title');
  const ids = (s) => `rot3-${s}`;
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="rot3-title">Rotations in 3D: Euler angles, gimbal lock and the other ways to write a rotation</h1>
      <p class="lead">Three angles about three axes, one after the other, turn the letter F. The gimbal rings show
        the three turns nested: the outer ring turns about the first axis and carries the others. When the middle
        angle reaches ±90° (0° or 180° for orders like ZXZ) two rings line up and one way to turn is lost: gimbal
        lock. The same rotation is written beside it as a matrix, an axis and angle, a rotation vector, a quaternion
        and Euler angles — edit any of them. Drag the view to turn the object, or focus it and use the arrow keys.</p>
    </header>
    <div class="lin-layout rot3-layout">
      <div class="side">
        <div class="rot3-order">
          <label for="${ids('order')}">Euler order</label>
          <select id="${ids('order')}"></select>
          <fieldset class="rot3-kind"><legend>Rotate about</legend>
            <label><input type="radio" name="rot3-kind" value="intrinsic"> the body's own axes (intrinsic, upper case)</label>
            <label><input type="radio" name="rot3-kind" value="extrinsic"> the fixed world axes (extrinsic, lower case)</label>
          </fieldset>
        </div>
        <fieldset class="rot3-euler"><legend>Euler angles (degrees)</legend></fieldset>
        <p class="rot3-lock" role="status" aria-live="polite"></p>
        <p class="rot3-formula"></p>
        <div class="rot3-view-opts">
          <label for="${ids('object')}">Object</label>
          <select id="${ids('object')}"><option value="letterF">the letter F</option><option value="plane">a paper plane</option></select>
          <label><input type="checkbox" class="rot3-ortho"> orthographic view</label>
        </div>
        <button type="button" class="rot3-compare" aria-pressed="false">Compare Rx(90) then Ry(90) with Ry(90) then Rx(90)</button>
        <p class="rot3-compare-text" aria-live="polite" hidden></p>
        <p class="rot3-problem dp-message" role="status" hidden></p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=rotate3d">Link to this figure</a></p>
      </div>
      <div class="rot3-main">
        <figure class="panel rot3-panel"><figcaption><h2 class="rot3-title"></h2></figcaption><div class="plot-slot"></div>
          <p class="caption" id="${ids('help')}">Drag on the view to turn the object (the arcball), or focus the view and
            press the arrow keys: left and right turn it about the screen's vertical axis, up and down about the
            horizontal one (Shift: 1° steps).</p></figure>
        <div class="rot3-reps"></div>
      </div>
    </div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.rot3-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.rot3-problem').hidden = false; }

  // ---- controls --------------------------------------------------------------------------------------
  const orderSel = $(`#${ids('order')}`);
  for (const o of LETTERS) orderSel.append(new Option(o, o));
  const kinds = [...root.querySelectorAll('input[name=rot3-kind]')];

  const eulerBox = $('.rot3-euler');
  const sliders = [], typed = [], sliderLabels = [], typedLabels = [];
  const eulerMsg = el('p', 'dp-message');
  eulerMsg.setAttribute('role', 'alert');
  eulerMsg.hidden = true;
  for (let i = 0; i < 3; ++i) {
    const row = el('div', 'rot3-angle');
    const ls = el('label');
    ls.htmlFor = ids(`e${i}`);
    const s = el('input');
    s.type = 'range';
    s.id = ids(`e${i}`);
    s.step = '1';
    const lt = el('label', 'rot3-typed-label');
    lt.htmlFor = ids(`e${i}-text`);
    const t = el('input', 'dp-input rot3-num');
    t.type = 'text';
    t.id = ids(`e${i}-text`);
    t.autocomplete = 'off';
    t.spellcheck = false;
    row.append(ls, s, lt, t);
    eulerBox.append(row);
    sliders.push(s); typed.push(t); sliderLabels.push(ls); typedLabels.push(lt);
  }
  eulerBox.append(eulerMsg);

  // the representations: each a group of typed fields, applied on change (Enter or leaving the field)
  const reps = $('.rot3-reps');
  function group(key, legend, labels, help) {
    const fs = el('fieldset', `rot3-rep rot3-rep-${key}`);
    fs.append(el('legend', '', legend));
    const grid = el('div', `rot3-fields rot3-fields-${labels.length}`);
    const inputs = labels.map((lab, i) => {
      const id = ids(`${key}-${i}`);
      const l = el('label', '', lab.short);
      l.htmlFor = id;
      const inp = el('input', 'dp-input rot3-num');
      inp.type = 'text';
      inp.id = id;
      inp.autocomplete = 'off';
      inp.spellcheck = false;
      inp.setAttribute('aria-label', lab.long);
      const cell = el('span', 'rot3-cell');
      cell.append(l, inp);
      grid.append(cell);
      return inp;
    });
    const msg = el('p', 'dp-message');
    msg.setAttribute('role', 'alert');
    msg.hidden = true;
    fs.append(grid);
    if (help) fs.append(el('p', 'rot3-note', help));
    fs.append(msg);
    reps.append(fs);
    return { inputs, msg, note: fs.querySelector('.rot3-note') };
  }
  const matrixLabels = [];
  for (let r = 0; r < 3; ++r) for (let c = 0; c < 3; ++c) matrixLabels.push({ short: `r${r + 1}${c + 1}`, long: `matrix R row ${r + 1}, column ${c + 1}` });
  const G = {
    matrix: group('matrix', 'Matrix R (p′ = R p)', matrixLabels, 'Its columns are where x, y and z go: the body axes.'),
    axis: group('axis', 'Axis and angle', [
      { short: 'axis x', long: 'axis x' }, { short: 'axis y', long: 'axis y' }, { short: 'axis z', long: 'axis z' },
      { short: 'angle °', long: 'angle about the axis (degrees)' }], ''),
    vector: group('vector', 'Rotation vector (axis × angle, degrees)', [
      { short: 'x', long: 'rotation vector x (degrees)' }, { short: 'y', long: 'rotation vector y (degrees)' },
      { short: 'z', long: 'rotation vector z (degrees)' }], ''),
    quat: group('quat', QUAT_ORDERS.wxyz.legend, [0, 1, 2, 3].map(() => ({ short: '', long: '' })),
      'q and −q are the same rotation; shown with w ≥ 0. A typed q is scaled to length 1.'),
  };
  // the quaternion's order: w x y z (the project's, scalar first) or x y z w (scalar last, as GLM, Unity,
  // three.js and SciPy store it); the core says where each component stands (quaternionOrder)
  const quatBox = root.querySelector('.rot3-rep-quat');
  const quatOrderRow = el('div', 'rot3-quat-order');
  const quatOrderLabel = el('label', '', 'Order');
  quatOrderLabel.htmlFor = ids('quat-order');
  const quatOrderSel = el('select');
  quatOrderSel.id = ids('quat-order');
  for (const [k, o] of Object.entries(QUAT_ORDERS)) quatOrderSel.append(new Option(o.option, k));
  quatOrderRow.append(quatOrderLabel, ' ', quatOrderSel);
  quatBox.querySelector('legend').after(quatOrderRow);
  let quatOrder = null;
  function setQuatOrder(order) {
    const o = quaternionOrder(core3d, order);
    if (!o.ok) return;
    quatOrder = o;
    quatOrderSel.value = o.order;
    quatBox.querySelector('legend').textContent = QUAT_ORDERS[o.order].legend;
    root.dataset.quatOrder = o.order;
    G.quat.inputs.forEach((inp, i) => {
      const c = o.components[i];
      inp.previousElementSibling.textContent = c;
      inp.setAttribute('aria-label', `quaternion ${c}${c === 'w' ? ' (scalar part)' : ''}`);
    });
  }
  setQuatOrder(QUAT_ORDER_DEFAULT);

  // ---- the plot ----------------------------------------------------------------------------------------
  const plot = createPlot3d($('.plot-slot'), core3d, { label: '', className: 'plot-rotate3d' });
  const canvas = plot.canvas;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'application');
  canvas.setAttribute('aria-roledescription', '3D view');
  canvas.setAttribute('aria-describedby', ids('help'));
  let objectKind = 'letterF', ortho = false, compare = false;
  $(`#${ids('object')}`).addEventListener('change', (e) => { objectKind = e.target.value; draw(); });
  $('.rot3-ortho').addEventListener('change', (e) => { ortho = e.target.checked; draw(); });

  // ---- state ---------------------------------------------------------------------------------------------
  // R: the core's rotation report; eul: the angles in the current order (the sliders' values: at gimbal
  // lock they stay as set, while the core's own reading of R puts the third angle to 0).
  let lock = { locked: false };
  const gimbalLetters = () => (intrinsic ? letters : [...letters].reverse().join(''));
  const gimbalAngles = () => (intrinsic ? eul : [eul[2], eul[1], eul[0]]);

  function setFromEuler() {
    const r = fromEuler(core3d, orderName(), eul);
    if (!r.ok) { showError(eulerMsg, null, r.error); return; }
    R = r;
    refresh(null);
  }
  function setFromRotation(r, from) {
    R = r;
    eul = r.euler[orderName()].slice();
    refresh(from);
  }

  function showError(msg, input, text) {
    msg.textContent = text;
    msg.hidden = !text;
    if (input) input.setAttribute('aria-invalid', text ? 'true' : 'false');
  }

  function configureSliders() {
    const [lo, hi] = middleRange();
    sliders.forEach((s, i) => {
      s.min = i === 1 ? String(lo) : '-180';
      s.max = i === 1 ? String(hi) : '180';
      const axis = letters[i];
      sliderLabels[i].textContent = `${ORDINAL[i]} angle, about ${intrinsic ? 'the body' : 'the world'} ${axis.toLowerCase()} axis`;
      typedLabels[i].textContent = `${ORDINAL[i].split(' ')[0]} angle typed (degrees)`;
    });
    orderSel.value = letters;
    kinds.forEach((k) => { k.checked = (k.value === 'intrinsic') === intrinsic; });
  }

  // A drag refreshes every frame: each field, text and attribute is written only when it changes (an
  // unchanged write still costs a style and layout pass over the whole side panel).
  const setValue = (inp, v) => { if (inp.value !== v) inp.value = v; };
  const setText = (e, t) => { if (e.textContent !== t) e.textContent = t; };
  const setAttr = (e, k, v) => { if (e.getAttribute(k) !== v) e.setAttribute(k, v); };
  const out = {
    formula: $('.rot3-formula'), lock: $('.rot3-lock'), link: $('.deeplink'), title: $('.rot3-title'),
    axisBox: root.querySelector('.rot3-rep-axis'), axisNote: null,
  };
  function clearError(msg) { if (!msg.hidden) { msg.textContent = ''; msg.hidden = true; } }
  // The view first (the page's layout is still clean, so the canvas size is read without a forced layout),
  // then the fields and texts; during a drag the fields at most every DRAG_FIELDS_MS.
  let fieldsAt = -Infinity, fieldsTimer = 0;
  function refresh(from) {
    lock = R.lock[orderName()];
    draw();
    if (from === 'drag' && performance.now() - fieldsAt < ROTATE3D_LIMITS.DRAG_FIELDS_MS) {
      if (!fieldsTimer) fieldsTimer = setTimeout(() => writeFields('drag'), ROTATE3D_LIMITS.DRAG_FIELDS_MS);
      return;
    }
    writeFields(from);
  }
  function flushFields() { if (fieldsTimer) writeFields('drag'); }
  function writeFields(from) {
    if (fieldsTimer) { clearTimeout(fieldsTimer); fieldsTimer = 0; }
    fieldsAt = performance.now();
    sliders.forEach((s, i) => setValue(s, String(eul[i])));
    typed.forEach((t, i) => { if (t !== document.activeElement || from !== 'euler') setValue(t, formatNumber(eul[i], { decimals: 2 })); setAttr(t, 'aria-invalid', 'false'); });
    clearError(eulerMsg);
    const m = R.matrix.flat();
    G.matrix.inputs.forEach((inp, i) => setValue(inp, fmt(m[i])));
    G.axis.inputs.forEach((inp, i) => setValue(inp, i < 3 ? fmt(R.axis[i]) : fmt(R.angle)));
    G.vector.inputs.forEach((inp, i) => setValue(inp, fmt(R.rotationVector[i])));
    quatOrder.wxyzAt.forEach((at, k) => setValue(G.quat.inputs[at], fmt(R.quaternion[k])));
    for (const [k, g] of Object.entries(G)) if (k !== from) { clearError(g.msg); g.inputs.forEach((i) => setAttr(i, 'aria-invalid', 'false')); }
    const axisNote = R.angle === 0 ? 'The identity: any axis will do.' : R.angle === 180 ? 'A half turn: the axis and its opposite give the same rotation.' : '';
    if (!out.axisNote) { out.axisNote = el('p', 'rot3-note'); out.axisBox.insertBefore(out.axisNote, G.axis.msg); }
    setText(out.axisNote, axisNote);
    if (out.axisNote.hidden !== !axisNote) out.axisNote.hidden = !axisNote;

    const name = orderName();
    const g = gimbalLetters();
    const [a, b, c] = eul;
    setText(out.formula, intrinsic
      ? `${name}: R = R${letters[0].toLowerCase()}(${fmtDeg(a)}) R${letters[1].toLowerCase()}(${fmtDeg(b)}) R${letters[2].toLowerCase()}(${fmtDeg(c)}) — each turn about the body's axes as the earlier turns left them.`
      : `${name}: R = R${letters[2].toLowerCase()}(${fmtDeg(c)}) R${letters[1].toLowerCase()}(${fmtDeg(b)}) R${letters[0].toLowerCase()}(${fmtDeg(a)}) — turn about the fixed ${letters[0].toLowerCase()} axis first; the same as the intrinsic ${g} with the angles reversed, so the outer ring is ${g[0].toLowerCase()}.`);
    if (lock.locked) {
      const outer = g[0].toLowerCase(), inner = g[2].toLowerCase();
      const sign = lock.sign < 0 ? '−' : '+';
      setText(out.lock, `Gimbal lock: the middle angle is ${fmtDeg(b)}, so the outer ring (about ${outer}) and the inner ring (about ${inner}) `
        + `turn about the same axis. Only first ${sign} third = ${fmtDeg(lock.sum)} matters: the first and the third slider now do the same thing, and one direction of turning is lost.`);
    } else setText(out.lock, `No gimbal lock: the three rings turn about three different axes (lock comes at a middle angle of ${proper() ? '0° or 180°' : '±90°'}).`);
    if (root.dataset.locked !== String(lock.locked)) root.dataset.locked = String(lock.locked);
    setAttr(out.link, 'href', `#fig=rotate3d&order=${name}&e=${eul.map((x) => formatNumber(x, { decimals: 4 })).join(',')}`);
    setText(out.title, compare ? 'Rx(90) then Ry(90) (left) and Ry(90) then Rx(90) (right)' : `The letter F turned by ${name}(${fmtDeg(a)}, ${fmtDeg(b)}, ${fmtDeg(c)})`);
  }

  // ---- drawing -----------------------------------------------------------------------------------------
  // The ring about axis k of a frame F (3 rows): its plane is spanned by F's other two axes (columns).
  const ringModel = (F, k) => {
    const k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    return model4(F.map((row) => [row[k1], row[k2], row[k]]));
  };
  function addBody(p, M, at, scale) {
    p.addMesh(objectKind, model4(M, at, 1.3 * scale), ...colour(objectKind === 'plane' ? C.plane : C.object), true);
    const labels = [];
    for (let k = 0; k < 3; ++k) {
      const tip = [0, 1, 2].map((i) => at[i] + M[i][k] * 1.45 * scale);
      p.addArrow(at[0], at[1], at[2], tip[0], tip[1], tip[2], 3, ...colour(AXIS_HUE[k]));
      labels.push({ at: tip, text: `${'xyz'[k]}′`, className: `rot3-axis-label rot3-axis-${'xyz'[k]}` });
    }
    return labels;
  }
  function draw() {
    if (!R) return;
    const labels = [];
    plot.draw((p) => {
      p.setBackground(1, 1, 1);
      p.setView(32, 22, compare ? 6.8 : 5.6, 40, ortho);
      p.setTarget(0, 0, 0);
      for (let k = 0; k < 3; ++k) {
        const e = [0, 0, 0];
        e[k] = 2.1;
        p.addSegments([-e[0], -e[1], -e[2], e[0], e[1], e[2]], ...colour(C.world), 1);
        labels.push({ at: e, text: 'xyz'[k], className: 'rot3-world-label' });
      }
      if (compare) {
        const a = fromEuler(core3d, 'xyz', [90, 90, 0]), b = fromEuler(core3d, 'yxz', [90, 90, 0]);
        labels.push(...addBody(p, a.matrix, [-1.4, 0, 0], 0.8), ...addBody(p, b.matrix, [1.4, 0, 0], 0.8));
        return labels;
      }
      labels.push(...addBody(p, R.matrix, [0, 0, 0], 1));
      // the gimbal: outer frame turned by the first angle, middle by the first two, inner = R
      const g = gimbalLetters(), ga = gimbalAngles();
      const frames = [fromEuler(core3d, g, [ga[0], 0, 0]).matrix, fromEuler(core3d, g, [ga[0], ga[1], 0]).matrix, R.matrix];
      for (let i = 0; i < 3; ++i) {
        const k = AXIS_INDEX[g[i]];
        const lit = lock.locked && i !== 1;
        const hue = lit ? C.lock : AXIS_HUE[k];
        p.addRing(ringModel(frames[i], k), RING_RADIUS[i], lit ? 6 : 3, ...colour(hue, lit ? 1 : 0.85));
        // a bead on each ring shows the ring's own turn
        const k1 = (k + 1) % 3, F = frames[i];
        p.addPoint(F[0][k1] * RING_RADIUS[i], F[1][k1] * RING_RADIUS[i], F[2][k1] * RING_RADIUS[i], 9, ...colour(hue));
      }
      return labels;
    });
    const [a, b, c] = eul;
    setAttr(canvas, 'aria-label', compare
      ? 'Two copies of the letter F: left turned by Rx(90) then Ry(90), right by Ry(90) then Rx(90); they end up differently.'
      : `The letter F turned by ${orderName()} angles ${fmtDeg(a)}, ${fmtDeg(b)}, ${fmtDeg(c)}, with its body axes and three gimbal rings${lock.locked ? '; gimbal lock: the outer and inner rings are aligned' : ''}.`);
  }

  // ---- events ------------------------------------------------------------------------------------------
  orderSel.addEventListener('change', () => { letters = orderSel.value; configureSliders(); setFromRotation(R, null); });
  kinds.forEach((k) => k.addEventListener('change', () => { if (k.checked) { intrinsic = k.value === 'intrinsic'; configureSliders(); setFromRotation(R, null); } }));
  sliders.forEach((s, i) => s.addEventListener('input', () => { eul[i] = Number(s.value); setFromEuler(); }));
  typed.forEach((t, i) => t.addEventListener('change', () => {
    const r = evalNumber(core, t.value);
    const lo = i === 1 ? middleRange()[0] : -180, hi = i === 1 ? middleRange()[1] : 180;
    let problem = '';
    if (!r.ok) problem = `${typedLabels[i].textContent}: ${r.error}`;
    else if (r.value < lo || r.value > hi) problem = `${typedLabels[i].textContent}: ${formatNumber(r.value)}° is outside ${lo}…${hi} for ${orderName()}`;
    if (problem) { showError(eulerMsg, t, `${problem}; the figure keeps ${fmtDeg(eul[i])}.`); return; }
    eul[i] = r.value;
    setFromEuler();
  }));

  function readGroup(g) {
    const out = [];
    for (const inp of g.inputs) {
      const r = evalNumber(core, inp.value);
      if (!r.ok) { showError(g.msg, inp, `${inp.getAttribute('aria-label')}: ${r.error}; the figure keeps the last rotation.`); return null; }
      inp.setAttribute('aria-invalid', 'false');
      out.push(r.value);
    }
    return out;
  }
  function applyGroup(key, make) {
    const g = G[key];
    g.inputs.forEach((inp) => inp.addEventListener('change', () => {
      const v = readGroup(g);
      if (!v) return;
      const r = make(v);
      if (typeof r === 'string') { showError(g.msg, null, `${r}; the figure keeps the last rotation.`); return; }
      if (!r.ok) { showError(g.msg, null, `${r.error}; the figure keeps the last rotation.`); return; }
      setFromRotation(r, key);
    }));
  }
  applyGroup('matrix', (v) => fromMatrix(core3d, [v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)]));
  applyGroup('axis', (v) => (Math.abs(v[3]) > ROTATE3D_LIMITS.ANGLE_MAX_ABS
    ? `the angle ${formatNumber(v[3])}° is outside ±${ROTATE3D_LIMITS.ANGLE_MAX_ABS}°` : fromAxisAngle(core3d, v.slice(0, 3), v[3])));
  applyGroup('vector', (v) => (Math.hypot(...v) > ROTATE3D_LIMITS.ANGLE_MAX_ABS
    ? `the rotation vector's length ${formatNumber(Math.hypot(...v))}° is over ${ROTATE3D_LIMITS.ANGLE_MAX_ABS}°` : fromRotationVector(core3d, v)));
  applyGroup('quat', (v) => fromQuaternionInOrder(core3d, quatOrder.order, v));
  // a new order relabels the four fields and shows the same rotation in it (nothing typed is lost: the
  // fields always show the current rotation)
  quatOrderSel.addEventListener('change', () => { setQuatOrder(quatOrderSel.value); refresh(null); });

  // arcball: a drag (dx, dy) turns about the screen axis perpendicular to it, in world coordinates
  // from: 'drag' (a pointer drag: the fields follow at most every DRAG_FIELDS_MS) or 'key'
  function turnBy(dx, dy, deg, from = 'key') {
    const ax = plot.gl ? plot.gl.cameraAxes() : null;
    if (!ax || !(deg > 0)) return;
    const axis = [0, 1, 2].map((i) => ax.up[i] * dx + ax.right[i] * dy);
    const r = turn(core3d, R.matrix, axis, deg);
    if (r.ok) setFromRotation(r, from);
  }
  let drag = null, pendingDrag = null;
  canvas.addEventListener('pointerdown', (e) => {
    if (compare) return;
    drag = { x: e.clientX, y: e.clientY, id: e.pointerId };
    try { canvas.setPointerCapture(e.pointerId); } catch { /* the pointer is already gone: the drag still works over the canvas */ }
    canvas.focus();
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (!pendingDrag) {
      pendingDrag = { dx: 0, dy: 0 };
      requestAnimationFrame(() => {
        const d = pendingDrag;
        pendingDrag = null;
        turnBy(d.dx, d.dy, Math.hypot(d.dx, d.dy) * ROTATE3D_LIMITS.DRAG_DEG_PER_PX, drag ? 'drag' : 'key');
      });
    }
    pendingDrag.dx += dx;
    pendingDrag.dy += dy;
  });
  const endDrag = (e) => { if (drag && e.pointerId === drag.id) { drag = null; flushFields(); } };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 1 : ROTATE3D_LIMITS.KEY_STEP_DEG;
    const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
    if (!dir || compare) return;
    e.preventDefault();
    turnBy(dir[0], dir[1], step);
  });

  const compareBtn = $('.rot3-compare');
  compareBtn.addEventListener('click', () => {
    compare = !compare;
    compareBtn.setAttribute('aria-pressed', String(compare));
    const t = $('.rot3-compare-text');
    t.hidden = !compare;
    if (compare) {
      const a = fromEuler(core3d, 'xyz', [90, 90, 0]), b = fromEuler(core3d, 'yxz', [90, 90, 0]);
      const q = (r) => `(w, x, y, z) = (${r.quaternion.map(fmt).join(', ')})`;
      t.textContent = `Rx(90) then Ry(90) = Ry(90)·Rx(90): quaternion ${q(a)}, a turn of ${fmtDeg(a.angle)} about (${a.axis.map(fmt).join(', ')}). `
        + `Ry(90) then Rx(90) = Rx(90)·Ry(90): quaternion ${q(b)}, ${fmtDeg(b.angle)} about (${b.axis.map(fmt).join(', ')}). `
        + 'Different: rotations in 3D do not commute.';
    }
    refresh(null);
  });

  configureSliders();
  if (R) setFromRotation(R, null); else setFromEuler();
  return {
    state: () => ({ order: orderName(), euler: eul.slice(), matrix: R.matrix, quaternion: R.quaternion, locked: lock.locked, compare }),
    unmount() { if (fieldsTimer) clearTimeout(fieldsTimer); plot.destroy(); root.remove(); },
  };
}
