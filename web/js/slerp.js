// slerp.js — the "Interpolating rotations" figure: two orientations and a t slider (with play/pause),
// three copies side by side: Euler-angle interpolation (the angles lerped), matrix lerp (entrywise: not a
// rotation — det and the column lengths printed, the object visibly squashed) and slerp; the path of a body
// axis tip drawn on each copy's unit sphere; a q vs −q toggle showing the long and the short way.
//
// Deep link / mount params:  #fig=slerp&from=0,0,0&to=90,90,0&t=0.5&flip=1&order=XYZ
//   from, to: three numbers (Euler angles in degrees, in `order`) or four (a quaternion w, x, y, z);
//   t in [0, 1]; flip=1 uses −q₂; order one of ORDERS. Every number comes from the core (figures3d.hpp
//   slerp_figure through bindings_fig3d.cpp); typed numbers are read by the core's evalNumber on the 3D
//   module (the router fetches only transformlab3d for this figure: app.js CORE3D_ONLY; `core` is null).
// mount(container, { params }) -> { unmount(), state() }
import { evalNumber } from './core.js';
import { matrixToMathML } from './mathml.js';
import { el, vecText, num, setHtml, setText, setAttr, createReadout, linkCss, load3d, call3d, createView3d, createNumberControl, addAxesAndSphere, model4, colour, FIG3D_LIMITS } from './fig3d-util.js';

export const SLERP_LIMITS = Object.freeze({ PLAY_SECONDS: 4 });   // one pass of t from 0 to 1 while playing
const ORDERS = ['XYZ', 'ZYX', 'ZXZ', 'xyz'];
const PRESETS = [
  { id: 'quarter', name: 'A quarter turn about z', from: '0, 0, 0', to: '0, 0, 90' },
  { id: 'two', name: 'Two angles move: Euler strays', from: '0, 0, 0', to: '90, 90, 0' },
  { id: 'half', name: 'A half turn: the matrix lerp collapses', from: '0, 0, 0', to: '0, 0, 180' },
  { id: 'tilted', name: 'Tilted start and end', from: '30, -20, 10', to: '-40, 60, 120' },
  { id: 'quat', name: 'As quaternions', from: '1, 0, 0, 0', to: '0, 0.7071, 0, 0.7071' },
];
const METHODS = [
  { id: 'euler', name: 'Euler angles lerped', color: '#d0612a', x: -2.7 },
  { id: 'mlerp', name: 'Matrix lerp (entrywise)', color: '#c02a5a', x: 0 },
  { id: 'slerp', name: 'Slerp (quaternions)', color: '#2457c5', x: 2.7 },
];
const AXIS_NAMES = ['x', 'y', 'z'];

// "a, b, c" or "w, x, y, z" -> { euler: [...] } | { quat: [...] } | { error }
function readEnd(m3, text, label) {
  const parts = String(text).split(',');
  if (parts.length !== 3 && parts.length !== 4) return { error: `${label}: write three Euler angles (degrees) or four quaternion numbers w, x, y, z, separated by commas` };
  const out = [];
  for (let i = 0; i < parts.length; i++) {
    const r = evalNumber(m3, parts[i]);
    if (!r.ok) return { error: `${label}, number ${i + 1}: ${r.error}` };
    if (Math.abs(r.value) > FIG3D_LIMITS.MAX_ABS * (parts.length === 3 ? 3.6 : 1)) return { error: `${label}, number ${i + 1}: ${num(r.value)} is too large` };
    out.push(r.value);
  }
  return parts.length === 3 ? { euler: out } : { quat: out };
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss();
  const m3 = await load3d();
  const problems = [];
  let fromText = PRESETS[1].from, toText = PRESETS[1].to, t = 0.5, flip = false, order = 'XYZ', axis = 0;
  let from = readEnd(m3, fromText, 'from'), to = readEnd(m3, toText, 'to');
  if (params.has('from')) { const e = readEnd(m3, params.get('from'), 'from'); if (e.error) problems.push(`${e.error}; the preset is used`); else { from = e; fromText = params.get('from'); } }
  if (params.has('to')) { const e = readEnd(m3, params.get('to'), 'to'); if (e.error) problems.push(`${e.error}; the preset is used`); else { to = e; toText = params.get('to'); } }
  if (params.has('t')) { const r = evalNumber(m3, params.get('t')); if (r.ok && r.value >= 0 && r.value <= 1) t = r.value; else problems.push(`t=${params.get('t')} is not a number from 0 to 1; 0.5 is used`); }
  if (params.has('flip')) { if (['0', '1'].includes(params.get('flip'))) flip = params.get('flip') === '1'; else problems.push(`flip=${params.get('flip')} is not 0 or 1; 0 is used`); }
  if (params.has('order')) { if (ORDERS.includes(params.get('order'))) order = params.get('order'); else problems.push(`order=${params.get('order')} is not one of ${ORDERS.join(', ')}; XYZ is used`); }

  const root = el('section', 'figure figure-slerp');
  root.setAttribute('aria-labelledby', 'sl-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="sl-title">Interpolating rotations: Euler angles, matrices, quaternions</h1>
      <p class="lead">Three ways from one orientation to another. Lerping the Euler angles gives rotations, but on a
        crooked path; lerping the matrices entry by entry does not even give rotations (the object shrinks and
        shears); slerp turns at constant speed along the shortest arc. q and −q are the same orientation: keeping
        the sign you chose can go the long way round.</p>
    </header>
    <div class="f3-controls sl-ends">
      <div class="f3-field"><label for="sl-preset">Preset</label>
        <select id="sl-preset"><option value="">(typed)</option>${PRESETS.map((p) => `<option value="${p.id}">${p.name}</option>`).join('')}</select></div>
      <div class="f3-field"><label for="sl-order">Euler order</label>
        <select id="sl-order">${ORDERS.map((o) => `<option>${o}</option>`).join('')}</select></div>
      <div class="f3-field"><label for="sl-from">From</label>
        <input id="sl-from" class="dp-input sl-end" type="text" autocomplete="off" spellcheck="false" aria-describedby="sl-end-hint sl-end-msg"></div>
      <div class="f3-field"><label for="sl-to">To</label>
        <input id="sl-to" class="dp-input sl-end" type="text" autocomplete="off" spellcheck="false" aria-describedby="sl-end-hint sl-end-msg"></div>
      <p id="sl-end-hint" class="f3-note">Three Euler angles in degrees (a, b, c in the order chosen), or a quaternion w, x, y, z.</p>
      <p id="sl-end-msg" class="dp-message" role="alert" hidden></p>
    </div>
    <div class="f3-controls sl-time">
      <div class="sl-t"></div>
      <button type="button" class="sl-play" aria-pressed="false">Play</button>
      <label class="f3-check-label"><input type="checkbox" class="sl-flip"> use −q₂ (the same end orientation, the other quaternion)</label>
      <div class="f3-field"><label for="sl-axis">Traced body axis</label>
        <select id="sl-axis">${AXIS_NAMES.map((a, i) => `<option value="${i}">${a}</option>`).join('')}</select></div>
    </div>
    <p class="sl-problem dp-message" role="status" hidden></p>
    <figure class="panel f3-panel sl-panel"><figcaption><h2 class="sl-caption">The three interpolations at t</h2></figcaption>
      <div class="f3-slot"></div></figure>
    <div class="f3-methods" aria-live="polite">${METHODS.map((m) => `<section class="f3-method sl-${m.id}" style="--hue:${m.color}" aria-labelledby="sl-h-${m.id}">
      <h3 id="sl-h-${m.id}">${m.name}</h3><div class="sl-body"></div></section>`).join('')}</div>
    <p class="sl-quat f3-note" aria-live="polite"></p>
    <p class="deeplink-row"><a class="deeplink" href="#fig=slerp">Link to this figure</a></p>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.sl-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.sl-problem').hidden = false; }
  let last = null;
  const fromIn = $('#sl-from'), toIn = $('#sl-to'), endMsg = $('#sl-end-msg');
  fromIn.value = fromText; toIn.value = toText;
  const preset0 = PRESETS.find((p) => p.from === fromText && p.to === toText);
  $('#sl-preset').value = preset0 ? preset0.id : '';
  $('#sl-order').value = order;
  $('.sl-flip').checked = flip;
  const tControl = createNumberControl(m3, $('.sl-t'), { id: 'sl-t', label: 't', min: 0, max: 1, step: 0.01, value: t, onChange: (x, { dragging }) => { t = x; update({ drag: dragging }); }, onEnd: () => readout.flush() });

  const readEnds = () => {
    const a = readEnd(m3, fromIn.value, 'From'), b = readEnd(m3, toIn.value, 'To');
    const e = a.error || b.error;
    fromIn.setAttribute('aria-invalid', a.error ? 'true' : 'false');
    toIn.setAttribute('aria-invalid', b.error ? 'true' : 'false');
    endMsg.textContent = e ? `${e}; the figure keeps the last good orientations.` : '';
    endMsg.hidden = !e;
    if (e) return;
    from = a; to = b;
    update();
  };
  fromIn.addEventListener('change', () => { $('#sl-preset').value = ''; readEnds(); });
  toIn.addEventListener('change', () => { $('#sl-preset').value = ''; readEnds(); });
  $('#sl-preset').addEventListener('change', (e) => {
    const p = PRESETS.find((x) => x.id === e.target.value);
    if (!p) return;
    fromIn.value = p.from; toIn.value = p.to;
    readEnds();
  });
  $('#sl-order').addEventListener('change', (e) => { order = e.target.value; update(); });
  $('.sl-flip').addEventListener('change', (e) => { flip = e.target.checked; update(); });
  $('#sl-axis').addEventListener('change', (e) => { axis = Number(e.target.value); update(); });
  let playing = 0, dir = 1, lastTime = 0;
  const play = $('.sl-play');
  const tick = (now) => {
    if (!playing) return;
    const dt = lastTime ? (now - lastTime) / 1000 : 0;
    lastTime = now;
    t += (dir * dt) / SLERP_LIMITS.PLAY_SECONDS;
    if (t >= 1) { t = 1; dir = -1; } else if (t <= 0) { t = 0; dir = 1; }
    tControl.set(Math.round(t * 1000) / 1000);
    update({ drag: true });   // playing: the view every frame, the numbers as while dragging
    playing = requestAnimationFrame(tick);
  };
  const stop = () => { if (playing) { cancelAnimationFrame(playing); readout.flush(); } playing = 0; play.textContent = 'Play'; play.setAttribute('aria-pressed', 'false'); };
  play.addEventListener('click', () => {
    if (playing) { stop(); return; }
    lastTime = 0;
    play.textContent = 'Pause';
    play.setAttribute('aria-pressed', 'true');
    playing = requestAnimationFrame(tick);
  });

  const v3 = createView3d($('.f3-slot'), m3, { label: 'Three copies: Euler-angle interpolation, matrix lerp and slerp', yaw: 20, pitch: 18, dist: 9, fovy: 26, fitHalfWidth: 4.4, draw: (p) => draw(p) });
  root.querySelector('.f3-canvas-wrap').classList.add('f3-wide');

  function draw(p) {
    if (!last) return;
    const j = last;
    for (const m of METHODS) {
      const c = [m.x, 0, 0];
      addAxesAndSphere(p, { axes: 1.3, at: c });
      const rows = m.id === 'euler' ? j.euler.matrix : m.id === 'mlerp' ? j.mlerp.matrix : j.slerp_long.matrix;
      p.addMesh('plane', model4(rows, c, 0.8), ...colour(m.color, 1), true);
      const path = m.id === 'slerp' ? j.paths.slerp_long : j.paths[m.id];
      p.addLines(path.flatMap((q) => [q[0] + m.x, q[1], q[2]]), ...colour(m.color), 3);
      if (m.id === 'slerp' && !j.short_way) p.addLines(j.paths.slerp.flatMap((q) => [q[0] + m.x, q[1], q[2]]), 0.45, 0.5, 0.58, 0.8, 1.5);
      const tip = rows.map((r) => r[axis]);
      p.addPoint(tip[0] + m.x, tip[1], tip[2], 10, ...colour(m.color));
      const s = path[0], e = path[path.length - 1];
      p.addPoint(s[0] + m.x, s[1], s[2], 7, 0.36, 0.4, 0.46, 1);
      p.addPoint(e[0] + m.x, e[1], e[2], 7, 0.1, 0.1, 0.1, 1);
    }
    return METHODS.map((m) => ({ at: [m.x - 0.9, 1.6, 0], text: m.name, className: `f3-lab-${m.id}` }));
  }

  // drag: the t slider is being dragged (the readout follows at most every DRAG_READOUT_MS)
  function update({ drag = false } = {}) {
    const request = { order, from, to, t, flip, axis };
    const r = call3d(m3, 'fig3dSlerp', JSON.stringify(request));
    if (!r.ok) {
      endMsg.textContent = `${r.field === 'to' ? 'To' : r.field === 'from' ? 'From' : r.field}: ${r.error}; the figure keeps the last good orientations.`;
      endMsg.hidden = false;
      if (r.field === 'from' || r.field === 'to') (r.field === 'from' ? fromIn : toIn).setAttribute('aria-invalid', 'true');
      if (last) { from = last.request.from; to = last.request.to; }
      root.dataset.error = r.field;
      return;
    }
    delete root.dataset.error;
    last = r.j;
    last.request = request;
    v3.now();   // the view first: the layout is still clean
    if (drag) readout.drag(); else readout.now();
  }
  const readout = createReadout(() => {
    const j = last;
    const mat = (rows) => matrixToMathML(rows, { digits: 3 });
    const ml = j.mlerp;
    setHtml($('.sl-euler .sl-body'), `<p>angles (${order}) = ${vecText(j.euler.angles, 2)}°</p>${mat(j.euler.matrix)}<p>a rotation at every t, but the tip's path is not the shortest arc</p>`);
    setHtml($('.sl-mlerp .sl-body'), `${mat(ml.matrix)}<p class="sl-det">det = ${num(ml.det)}</p>
      <p class="sl-cols">|columns| = ${ml.columns.map((x) => num(x)).join(', ')}</p>
      <p class="${ml.rotation ? '' : 'f3-bad'} sl-isrot">${ml.rotation ? 'a rotation here (t = 0 or 1, or equal ends)' : 'not a rotation: det ≠ 1 or the columns are not unit length'}</p>`);
    setHtml($('.sl-slerp .sl-body'), `<p>q(t) = ${vecText(j.slerp_long.quat, 4)}</p>${mat(j.slerp_long.matrix)}`);
    const q2 = flip ? '−q₂' : 'q₂';
    setText($('.sl-quat'), `q₁ = ${vecText(j.from.quat, 4)}, ${q2} = ${vecText(j.to.quat_used, 4)}; q₁·${q2} = ${num(j.dot)}. `
      + `The rotation between them is ${num(j.angle, 2)}°: slerp takes that short way. `
      + (j.short_way ? `Keeping the sign of ${q2} goes the same short way.` : `Keeping the sign of ${q2} (slerp_long) goes the long way: ${num(j.arc_kept, 2)}°; the grey path is the short way.`));
    $('.sl-quat').dataset.arc = num(j.arc_kept, 2);
    setText($('.sl-caption'), `The three interpolations at t = ${num(t, 3)}, tracing the body's ${AXIS_NAMES[axis]} axis`);
    setAttr(v3.canvas, 'aria-label', `Three copies at t = ${num(t, 3)}: Euler-angle interpolation, matrix lerp (det ${num(ml.det)}) and slerp`);
    const endText = (e) => (e.euler ? e.euler : e.quat).map((x) => num(x, 6)).join(',');
    setAttr($('.deeplink'), 'href', `#fig=slerp&from=${endText(from)}&to=${endText(to)}&t=${num(t, 4)}${flip ? '&flip=1' : ''}${order !== 'XYZ' ? `&order=${order}` : ''}`);
  });
  update();
  return {
    state: () => ({ ...last }),
    unmount() { stop(); readout.cancel(); tControl.dispose(); v3.destroy(); root.remove(); },
  };
}
