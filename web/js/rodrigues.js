// rodrigues.js — the "Rodrigues" figure: a rotation by α about a unit axis k as the sum of three terms,
//   R = cos α I + (1 − cos α) k kᵀ + sin α [k]×,
// shown as matrices with their numbers and as vectors acting on a chosen v: cos α v, the part along k
// (1 − cos α)(k·v) k, and the perpendicular part turned, sin α (k × v), drawn tip to tail in 3D with their
// sum R v, and a check that the three matrices add up to R.
//
// Deep link / mount params:  #fig=rodrigues&k=1,1,1&a=120&v=1,0,0   k the axis (normalized for you), a = α
// in degrees, v the vector. Every number comes from the core (figures3d.hpp rodrigues_figure through
// bindings_fig3d.cpp); typed numbers are read by the core's evalNumber on the 3D module (the router fetches
// only transformlab3d for this figure: app.js CORE3D_ONLY; the `core` it passes is null).
// mount(container, { params }) -> { unmount(), state() }
import { evalNumber } from './core.js';
import { matrixToMathML } from './mathml.js';
import {
  el, vecText, num, setHtml, setText, setAttr, createReadout, linkCss, load3d, call3d, createView3d, createHandle, createVectorField, createNumberControl,
  addAxesAndSphere, raySphere, rayPlane, model4, colour, FIG3D_LIMITS,
} from './fig3d-util.js';

export const RODRIGUES_LIMITS = Object.freeze({ ANGLE_MAX_ABS: 360 });   // α typed or linked within ±this (degrees)
const C = { k: '#8a5cc7', v: '#5c6675', cos: '#d0612a', par: '#1e8a4c', perp: '#c02a5a', rv: '#2457c5', circle: '#9aa3b2' };
const DEFAULTS = { k: [1, 1, 1], a: 60, v: [1, 0, 0.5] };

function readTriple(m3, text) {
  const parts = String(text).split(',');
  if (parts.length !== 3) return null;
  const out = parts.map((s) => evalNumber(m3, s));
  return out.every((r) => r.ok && Math.abs(r.value) <= FIG3D_LIMITS.MAX_ABS) ? out.map((r) => r.value) : null;
}
const unit = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
// a frame whose z axis is the unit vector n (for the circle v travels around k)
function frameAbout(n) {
  const t = Math.abs(n[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const x = unit(cross(t, n)), y = cross(n, x);
  return [[x[0], y[0], n[0]], [x[1], y[1], n[1]], [x[2], y[2], n[2]]];
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss();
  const m3 = await load3d();
  const problems = [];
  let k = DEFAULTS.k.slice(), alpha = DEFAULTS.a, v = DEFAULTS.v.slice();
  if (params.has('k')) { const t = readTriple(m3, params.get('k')); if (t && Math.hypot(...t) > 0) k = t; else problems.push(`k=${params.get('k')} is not an axis kx,ky,kz (not all zero); (1, 1, 1) is used`); }
  if (params.has('a')) { const r = evalNumber(m3, params.get('a')); if (r.ok && Math.abs(r.value) <= RODRIGUES_LIMITS.ANGLE_MAX_ABS) alpha = r.value; else problems.push(`a=${params.get('a')} is not an angle within ±${RODRIGUES_LIMITS.ANGLE_MAX_ABS}°; 60 is used`); }
  if (params.has('v')) { const t = readTriple(m3, params.get('v')); if (t) v = t; else problems.push(`v=${params.get('v')} is not a vector vx,vy,vz; (1, 0, 0.5) is used`); }

  const root = el('section', 'figure figure-rodrigues');
  root.setAttribute('aria-labelledby', 'rod-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="rod-title">Rodrigues' formula: a turn about any axis in three terms</h1>
      <p class="lead">R = cos α I + (1 − cos α) k kᵀ + sin α [k]×. Acting on v, the first term shrinks v, the second
        keeps the part of v along k, the third turns the part across k by 90° and scales it by sin α.
        Drag the tip of k on the sphere or of v (or use the arrow keys on them), type k, α and v.</p>
    </header>
    <div class="lin-layout f3-layout">
      <div class="side">
        <div class="rod-k"></div><p class="rod-k-unit f3-note"></p>
        <div class="rod-alpha"></div>
        <div class="rod-v"></div>
        <p class="rod-problem dp-message" role="status" hidden></p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=rodrigues">Link to this figure</a></p>
      </div>
      <figure class="panel f3-panel"><figcaption><h2 class="rod-caption">R v as the sum of three vectors</h2></figcaption>
        <div class="f3-slot"></div>
        <p class="caption rod-legend"></p></figure>
    </div>
    <section class="f3-readout" aria-labelledby="rod-terms-title" aria-live="polite">
      <h2 id="rod-terms-title">The three terms, as matrices and acting on v</h2>
      <div class="rod-terms f3-terms"></div>
      <p class="rod-check f3-check"></p>
      <table class="rod-vectors f3-table"><caption>Each term applied to v</caption>
        <thead><tr><th scope="col">term</th><th scope="col">vector</th></tr></thead><tbody></tbody></table>
    </section>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.rod-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.rod-problem').hidden = false; }
  $('.rod-legend').innerHTML = [['k', C.k, 'the axis k'], ['v', C.v, 'v'], ['cos', C.cos, 'cos α v'], ['par', C.par, '+ (1 − cos α)(k·v) k'],
    ['perp', C.perp, '+ sin α (k × v)'], ['rv', C.rv, '= R v']].map(([, c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');

  let last = null;
  const kField = createVectorField(m3, $('.rod-k'), { id: 'rod-k', label: 'Axis k', names: ['kx', 'ky', 'kz'], value: k, onChange: (x) => { k = x; update(); } });
  createNumberControl(m3, $('.rod-alpha'), { id: 'rod-alpha', label: 'α (degrees)', min: -RODRIGUES_LIMITS.ANGLE_MAX_ABS, max: RODRIGUES_LIMITS.ANGLE_MAX_ABS, step: 1, value: alpha, unit: '°', onChange: (x, { dragging }) => { alpha = x; update({ drag: dragging }); }, onEnd: () => readout.flush() });
  const vField = createVectorField(m3, $('.rod-v'), { id: 'rod-v', label: 'Vector v', names: ['vx', 'vy', 'vz'], value: v, onChange: (x) => { v = x; update(); } });

  const v3 = createView3d($('.f3-slot'), m3, { label: 'The axis k, the vector v, the three terms tip to tail and R v', dist: 3.8, draw: (p) => draw(p), onView: () => place() });
  const kHandle = createHandle(v3, {
    name: 'tip of the axis k: drag it on the sphere, or arrow keys turn it', color: C.k,
    onDrag: (ray) => { k = raySphere(ray, 1); kField.set(k); update({ drag: true }); },
    onEnd: () => readout.flush(),
    onKey: (dx, dy, dz, shift) => {
      const s = (FIG3D_LIMITS.HANDLE_KEY_STEP * (shift ? 3 : 1) * Math.PI) / 180;
      const u = last ? last.k : unit(k);
      let lon = Math.atan2(u[0], u[2]), lat = Math.asin(Math.max(-1, Math.min(1, u[1])));
      lon += dx * s;
      lat = Math.max(-1.55, Math.min(1.55, lat + dy * s));
      k = [Math.cos(lat) * Math.sin(lon), Math.sin(lat), Math.cos(lat) * Math.cos(lon)];
      kField.set(k);
      update();
    },
  });
  const vHandle = createHandle(v3, {
    name: 'tip of the vector v: drag it, or arrow keys move it in x and y, Page Up and Page Down in z', color: C.v,
    onDrag: (ray) => {
      const back = v3.plot.cameraAxes().back;
      const q = rayPlane(ray, v, back);
      if (!q || !q.every((x) => Math.abs(x) <= 5)) return;
      v = q;
      vField.set(v);
      update({ drag: true });
    },
    onEnd: () => readout.flush(),
    onKey: (dx, dy, dz, shift) => {
      const s = FIG3D_LIMITS.VECTOR_KEY_STEP * (shift ? 5 : 1);
      v = [v[0] + dx * s, v[1] + dy * s, v[2] + dz * s].map((x) => Math.max(-FIG3D_LIMITS.MAX_ABS, Math.min(FIG3D_LIMITS.MAX_ABS, Math.round(x * 1e6) / 1e6)));
      vField.set(v);
      update();
    },
  });

  function draw(p) {
    if (!last) return;
    const j = last;
    const rgba = (c, a = 1) => colour(c, a);
    const reach = Math.max(1.5, Math.hypot(...j.v) * 1.2);
    addAxesAndSphere(p, { axes: reach });
    const u = j.k;
    p.addLines([-1.6 * u[0], -1.6 * u[1], -1.6 * u[2], 1.6 * u[0], 1.6 * u[1], 1.6 * u[2]], ...rgba(C.k, 0.5), 1.5);
    p.addArrow(0, 0, 0, u[0], u[1], u[2], 4, ...rgba(C.k));
    // the circle v travels around k: centre (k·v) k, radius |v − (k·v) k|
    const c = u.map((x) => x * j.k_dot_v);
    const rad = Math.hypot(j.v[0] - c[0], j.v[1] - c[1], j.v[2] - c[2]);
    if (rad > 1e-6) p.addRing(model4(frameAbout(u), c), rad, 1.5, ...rgba(C.circle, 0.9));
    p.addArrow(0, 0, 0, ...j.v, 3, ...rgba(C.v));
    const a1 = j.cos_v, a2 = [a1[0] + j.axis_v[0], a1[1] + j.axis_v[1], a1[2] + j.axis_v[2]];
    p.addArrow(0, 0, 0, ...a1, 3, ...rgba(C.cos));
    p.addArrow(...a1, ...a2, 3, ...rgba(C.par));
    p.addArrow(...a2, ...j.vec_sum, 3, ...rgba(C.perp));
    p.addArrow(0, 0, 0, ...j.Rv, 4, ...rgba(C.rv));
    p.addPoint(...j.Rv, 9, ...rgba(C.rv));
    return [
      { at: u.map((x) => x * 1.12), text: 'k', className: 'f3-lab-k' },
      { at: j.v, text: 'v', className: 'f3-lab-v' },
      { at: j.Rv, text: 'R v', className: 'f3-lab-rv' },
    ];
  }
  function place() {
    if (!last) return;
    kHandle.place(last.k);
    vHandle.place(last.v);
  }

  // drag: a handle or the α slider is being dragged (the readout follows at most every DRAG_READOUT_MS)
  function update({ drag = false } = {}) {
    const r = call3d(m3, 'fig3dRodrigues', k[0], k[1], k[2], alpha, v[0], v[1], v[2]);
    if (!r.ok) {
      // the core refused (a zero axis): say so at the field, keep the last good picture
      const field = r.field === 'v' ? vField : kField;
      field.refuse(`${r.field === 'v' ? 'Vector v' : 'Axis k'}: ${r.error}; the figure keeps the last good ${r.field === 'v' ? 'v' : 'axis'}.`);
      if (last) { k = last.k_given.slice(); v = last.v.slice(); alpha = last.alpha; }
      root.dataset.error = r.field;
      return;
    }
    delete root.dataset.error;
    last = r.j;
    v3.now();   // the view first: the layout is still clean
    if (drag) readout.drag(); else readout.now();
  }
  const readout = createReadout(() => {
    const j = last;
    root.dataset.sumMinusR = num(j.sum_minus_R, 12);
    setText($('.rod-k-unit'), `k normalized: ${vecText(j.k, 4)} (|k| = 1)`);
    const term = (title, rows, cls) => `<div class="f3-term ${cls}"><h3>${title}</h3>${matrixToMathML(rows, { digits: 3 })}</div>`;
    setHtml($('.rod-terms'), [
      term('cos α I', j.terms.cos, 'rod-t-cos'), '<span class="f3-op" aria-hidden="true">+</span>',
      term('(1 − cos α) k kᵀ', j.terms.axis, 'rod-t-axis'), '<span class="f3-op" aria-hidden="true">+</span>',
      term('sin α [k]×', j.terms.cross, 'rod-t-cross'), '<span class="f3-op" aria-hidden="true">=</span>',
      term('the sum', j.sum, 'rod-t-sum'), term('R = rodrigues(α, k), computed on its own', j.R, 'rod-t-r'),
    ].join(''));
    const agree = j.sum_minus_R < 1e-9;
    setText($('.rod-check'), `Check: the largest entry of (sum − R) is ${num(j.sum_minus_R, 12)}: ${agree ? 'the three terms add up to R' : 'they differ'}. det R = ${num(j.det)}.`);
    $('.rod-check').dataset.agree = String(agree);
    const rows = [
      ['cos α v', j.cos_v, C.cos, 'cos'], ['(1 − cos α)(k·v) k, the part along k', j.axis_v, C.par, 'par'],
      ['sin α (k × v), the part across k turned', j.cross_v, C.perp, 'perp'], ['sum of the three', j.vec_sum, C.rv, 'sum'], ['R v', j.Rv, C.rv, 'rv'],
    ];
    setHtml($('.rod-vectors tbody'), rows.map(([t, vec, c, id]) => `<tr data-term="${id}"><th scope="row"><span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}</th><td>${vecText(vec, 4)}</td></tr>`).join('')
      + `<tr data-term="kdotv"><th scope="row">k·v</th><td>${num(j.k_dot_v)}</td></tr>`);
    setText($('.rod-caption'), `R v for α = ${num(alpha)}° about k = ${vecText(j.k, 3)}`);
    setAttr(v3.canvas, 'aria-label', `The axis k = ${vecText(j.k, 3)}, v = ${vecText(j.v, 3)} and R v = ${vecText(j.Rv, 3)}, drawn as cos α v, then the part along k, then the part across k turned`);
    setAttr($('.deeplink'), 'href', `#fig=rodrigues&k=${j.k_given.map((x) => num(x, 6)).join(',')}&a=${encodeURIComponent(num(alpha, 6))}&v=${j.v.map((x) => num(x, 6)).join(',')}`);
  });
  update();
  return {
    state: () => ({ ...last }),
    unmount() { readout.cancel(); v3.destroy(); root.remove(); },
  };
}
