// projection.js — the "Projection" figure: RPI's two perspective forms side by side on one small scene (a box
// at depths 2..4), each drawn in 3D with its eye, its image plane, the projectors (scene point -> eye) and the
// image of the box on the plane, with the matrix and one chosen corner's projection shown live with d:
//   P(d)  the eye at the origin, the image plane z = d:        (x, y, z) -> (d·x/z, d·y/z, d)
//   Pa(d) the eye at (0, 0, −d), the image plane z = 0:        (x, y, z) -> (x, y, 0) / (z/d + 1)
// d runs over a slider of stops (arrow keys step through them) whose last stop is d = ∞, where Pa(d) is the
// orthographic Po and P(d) has no picture; d can be typed too ("2.5", "5/2", "inf" or "∞").
//
// Deep link / mount params:  #fig=projection&d=2&pt=7   d a number in (0, 1000] or inf, pt the corner 0..7.
// Every number comes from the core (src/core/viewing/projection_figure.hpp through src/web/3d/bindings_view.cpp);
// typed numbers are read by the core's evalNumber. The router fetches only the 3D module (app.js CORE3D_ONLY).
// mount(container, { params }) -> { unmount(), state() }
import { evalNumber } from './core.js';
import { formatEntry } from './display.js';
import { el, vecText, num, linkCss, load3d, call3d, createView3d, createNumberControl, colour } from './fig3d-util.js';
import { createDepthPanel } from './depth-panel.js';

// Limits: the core's kProjectionFigureMaxD (d in (0, 1000] or ∞) is checked by the core; the stops are the slider's.
export const PROJECTION_STOPS = Object.freeze([0.5, 1, 1.5, 2, 3, 4, 6, 8, 12, 20, Infinity]);
const INF_WORDS = new Set(['inf', 'infinity', '∞', '+inf', '+∞']);
const C = { box: '#2457c5', image: '#c02a5a', proj: '#9aa3b2', eye: '#1e8a4c', plane: '#d0612a', pick: '#b04a17' };
const DEFAULTS = { d: 2, pt: 7 };
const VIEW_REACH = 8;   // the drawn projectors stop at |z| = this when the eye is farther (display only)

const dText = (d) => (d === Infinity ? '∞' : num(d, 4));
// "inf"/"∞" -> Infinity; else the core's number reader: { ok, value } | { ok: false, error }
function readD(core, text) {
  const t = String(text).trim().toLowerCase();
  if (INF_WORDS.has(t)) return { ok: true, value: Infinity };
  return evalNumber(core, t);
}
const stopIndex = (d) => {
  if (d === Infinity) return PROJECTION_STOPS.length - 1;
  let best = 0;
  PROJECTION_STOPS.forEach((s, i) => { if (s !== Infinity && Math.abs(s - d) < Math.abs(PROJECTION_STOPS[best] - d)) best = i; });
  return best;
};
function matrixTable(rows, cls, label, hot) {
  const body = rows.map((r, i) => `<tr>${r.map((x, k) => `<td${hot && hot[0] === i && hot[1] === k ? ' class="pj-hot"' : ''}>${formatEntry(x, 4)}</td>`).join('')}</tr>`).join('');
  return `<div class="pj-wrap"><table class="pj-matrix ${cls}" aria-label="${label}"><tbody>${body}</tbody></table></div>`;
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss('projection');
  const m3 = await load3d();
  const core = m3;   // evalNumber: bindings_core.cpp is in both modules
  const problems = [];
  let d = DEFAULTS.d, pt = DEFAULTS.pt;
  if (params.has('d')) {
    const r = readD(core, params.get('d'));
    const ok = r.ok && call3d(m3, 'figProjection', r.value === Infinity ? 1 : r.value, r.value === Infinity, 0).ok;
    if (ok) d = r.value; else problems.push(`d=${params.get('d')} is not a distance in (0, 1000] or inf; 2 is used`);
  }
  if (params.has('pt')) {
    const n = Number(params.get('pt'));
    if (Number.isInteger(n) && n >= 0 && n <= 7) pt = n; else problems.push(`pt=${params.get('pt')} is not a corner 0 to 7; 7 is used`);
  }

  const root = el('section', 'figure figure-projection');
  root.setAttribute('aria-labelledby', 'pj-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="pj-title">Perspective projection: the image plane at z = d, or the eye at −d</h1>
      <p class="lead">Two ways to write a perspective projection with a distance d. P(d) keeps the eye at the origin and
        moves the image plane out to z = d; Pa(d) keeps the image plane at z = 0 and moves the eye back to (0, 0, −d).
        Each projector joins a point of the box to the eye; the image is where it crosses the plane.
        Move d (slider, arrow keys or typed) up to ∞: Pa(d) becomes the orthographic Po.</p>
    </header>
    <div class="pj-controls">
      <div class="pj-d">
        <label for="pj-d-range">d (stops up to ∞)</label>
        <input id="pj-d-range" type="range" min="0" max="${PROJECTION_STOPS.length - 1}" step="1">
        <label for="pj-d-text">d typed (a number, or inf)</label>
        <input id="pj-d-text" class="dp-input f3-num" type="text" autocomplete="off" spellcheck="false" aria-describedby="pj-d-msg">
      </div>
      <div class="pj-pt"><label for="pj-pt">The chosen corner</label> <select id="pj-pt"></select></div>
      <p class="deeplink-row"><a class="deeplink" href="#fig=projection">Link to this figure</a></p>
    </div>
    <p id="pj-d-msg" class="dp-message" role="alert" hidden></p>
    <p class="pj-problem dp-message" role="status" hidden></p>
    <div class="pj-pair">
      <section class="pj-side pj-simple" style="--hue:${C.image}" aria-labelledby="pj-s-title">
        <h2 id="pj-s-title">P(d): eye at the origin, image plane z = d</h2>
        <div class="pj-slot-s"></div>
        <p class="pj-s-note f3-note"></p>
        <div class="pj-s-matrix"></div>
        <p class="pj-point pj-s-point" aria-live="polite"></p>
      </section>
      <section class="pj-side pj-alt" style="--hue:${C.eye}" aria-labelledby="pj-a-title">
        <h2 id="pj-a-title" class="pj-a-title">Pa(d): eye at (0, 0, −d), image plane z = 0</h2>
        <div class="pj-slot-a"></div>
        <p class="pj-a-note f3-note"></p>
        <div class="pj-a-matrix"></div>
        <p class="pj-point pj-a-point" aria-live="polite"></p>
        <p class="pj-limit f3-note"></p>
      </section>
    </div>
    <p class="caption pj-legend"></p>
    <div class="pj-depth-slot"></div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.pj-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.pj-problem').hidden = false; }
  $('.pj-legend').innerHTML = [[C.box, 'the box'], [C.proj, 'projectors to the eye'], [C.eye, 'the eye'], [C.plane, 'the image plane'],
    [C.image, 'the image'], [C.pick, 'the chosen corner']].map(([c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');

  const range = $('#pj-d-range'), text = $('#pj-d-text'), msg = $('#pj-d-msg'), sel = $('#pj-pt');
  let last = null;
  const vs = createView3d($('.pj-slot-s'), m3, { label: 'P(d): the box, the eye at the origin, the image plane z = d and the image', yaw: 62, pitch: 18, dist: 12, draw: (p) => draw(p, 'simple') });
  const va = createView3d($('.pj-slot-a'), m3, { label: 'Pa(d): the box, the eye at (0, 0, −d), the image plane z = 0 and the image', yaw: 62, pitch: 18, dist: 12, draw: (p) => draw(p, 'alternate') });

  function draw(p, which) {
    if (!last) return;
    const j = last, side = j[which], pts = j.scene.points, rgba = colour;
    const labels = [];
    const seg = (list, c, a, w) => { if (list.length) p.addSegments(list, ...rgba(c, a), w); };
    // the box
    seg(j.scene.edges.flatMap(([a, b]) => [...pts[a], ...pts[b]]), C.box, 1, 2.5);
    // the eye (when finite) and the projectors
    const eye = side.eye;
    const proj = [];
    pts.forEach((q) => {
      if (eye) {
        let e = eye;
        if (Math.abs(e[2]) > VIEW_REACH) {   // the far eye: draw the projector until z = −VIEW_REACH
          const t = (q[2] + VIEW_REACH) / (q[2] - e[2]);
          e = [q[0] + t * (e[0] - q[0]), q[1] + t * (e[1] - q[1]), -VIEW_REACH];
        }
        proj.push(...q, ...e);
      } else proj.push(...q, q[0], q[1], -1.5);   // Po: parallel projectors, along z through the plane
    });
    seg(proj, C.proj, 0.9, 1.2);
    if (eye && Math.abs(eye[2]) <= VIEW_REACH) { p.addPoint(...eye, 11, ...rgba(C.eye)); labels.push({ at: eye, text: 'eye' }); }
    // the image plane: a rectangle around the image (and the box's footprint) at z = plane_z
    const img = side.image;
    if (side.plane_z !== null) {
      const z = side.plane_z;
      const xs = [-1, 2, ...(img || []).map((q) => q[0])], ys = [-1, 1.5, ...(img || []).map((q) => q[1])];
      const x0 = Math.min(...xs) - 0.3, x1 = Math.max(...xs) + 0.3, y0 = Math.min(...ys) - 0.3, y1 = Math.max(...ys) + 0.3;
      p.addLines([x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z, x0, y0, z], ...rgba(C.plane), 2);
      const grid = [];
      for (let k = 1; k < 4; k++) { const x = x0 + ((x1 - x0) * k) / 4, y = y0 + ((y1 - y0) * k) / 4; grid.push(x, y0, z, x, y1, z, x0, y, z, x1, y, z); }
      seg(grid, C.plane, 0.35, 1);
      labels.push({ at: [x1, y1, z], text: `z = ${dText(z)}` });
    }
    if (img) {
      seg(j.scene.edges.flatMap(([a, b]) => [...img[a], ...img[b]]), C.image, 1, 3);
      p.addPoint(...img[j.point.index], 10, ...rgba(C.pick));
    }
    p.addPoint(...pts[j.point.index], 10, ...rgba(C.pick));
    // the axes (z is the depth)
    p.addArrow(0, 0, 0, 1, 0, 0, 1.5, 0.8, 0.25, 0.2, 0.9);
    p.addArrow(0, 0, 0, 0, 1, 0, 1.5, 0.2, 0.6, 0.25, 0.9);
    p.addArrow(0, 0, 0, 0, 0, 1, 1.5, 0.2, 0.35, 0.85, 0.9);
    labels.push({ at: [0, 0, 1.1], text: 'z' });
    return labels;
  }
  function frame(v3, which) {
    // the camera looks at the middle of what is drawn and stands back far enough (display only)
    const side = last[which];
    const zs = [-1, 4, side.plane_z ?? 0, side.eye ? Math.max(-VIEW_REACH, side.eye[2]) : -1.5];
    const spread = Math.max(2, ...(side.image || []).map((q) => Math.max(Math.abs(q[0]), Math.abs(q[1]))));
    const zmin = Math.min(...zs), zmax = Math.max(...zs);
    if (v3.plot) v3.plot.setTarget(0.5, 0.25, (zmin + zmax) / 2);
    v3.view.dist = 1.3 * Math.max(zmax - zmin, 2 * spread) + 1.5;
  }

  for (let i = 0; i < 8; i++) sel.append(new Option(`corner ${i}`, String(i)));
  const showD = (x) => {
    range.value = String(stopIndex(x));
    range.setAttribute('aria-valuetext', `d = ${dText(x)}`);
    text.value = dText(x);
    text.setAttribute('aria-invalid', 'false');
  };
  const refuse = (problem) => {
    msg.textContent = `d: ${problem}; the figure keeps d = ${dText(d)}.`;
    msg.hidden = false;
    text.setAttribute('aria-invalid', 'true');
    root.dataset.error = 'd';
  };
  function setD(x) {
    if (!update(x, pt)) return;
    msg.hidden = true;
    showD(d);
  }
  range.addEventListener('input', () => setD(PROJECTION_STOPS[Number(range.value)]));
  text.addEventListener('change', () => {
    const r = readD(core, text.value);
    if (!r.ok) { refuse(r.error); return; }
    setD(r.value);
  });
  sel.addEventListener('change', () => update(d, Number(sel.value)));

  // Asks the core for d and the corner; on a refusal says so at the d field and keeps the last good state.
  function update(nd, npt) {
    const inf = nd === Infinity;
    const r = call3d(m3, 'figProjection', inf ? 1 : nd, inf, npt);
    if (!r.ok) { refuse(r.error); return false; }
    delete root.dataset.error;
    d = nd; pt = npt;
    const j = r.j;
    last = j;
    root.dataset.d = dText(d);
    const names = j.scene.points.map((q) => vecText(q, 2));
    [...sel.options].forEach((o, i) => { o.textContent = `corner ${names[i]}`; });
    sel.value = String(pt);
    $('.pj-s-note').textContent = j.simple.note;
    $('.pj-a-note').textContent = j.alternate.note;
    $('.pj-a-title').textContent = inf ? 'Po: d = ∞, the eye infinitely far: orthographic' : 'Pa(d): eye at (0, 0, −d), image plane z = 0';
    $('.pj-s-matrix').innerHTML = matrixTable(j.simple.matrix, 'pj-m-simple', `P(d) for d = ${dText(d)}`, [3, 2]);
    $('.pj-a-matrix').innerHTML = matrixTable(j.alternate.matrix, 'pj-m-alt', `${j.alternate.name} for d = ${dText(d)}`, [3, 2]);
    const p = j.point, o = p.object;
    const clipS = vecText(p.simple.clip, 4), clipA = vecText(p.alternate.clip, 4);
    $('.pj-s-point').textContent = p.simple.image
      ? `${vecText(o, 4)} → (d·x/z, d·y/z, d) = ${vecText(p.simple.image, 4)}   (clip ${clipS}, divided by w = z/d)`
      : `${vecText(o, 4)} → clip ${clipS}: w = 0, a point at infinity — no image`;
    $('.pj-a-point').textContent = `${vecText(o, 4)} → (x, y, 0) / (z/d + 1) = ${vecText(p.alternate.image, 4)}   (clip ${clipA}${inf ? ', w = 1: Po' : ', divided by w = z/d + 1'})`;
    $('.pj-limit').textContent = inf ? 'Pa(d) − Po = 0: the limit is reached.' : `Pa(d) − Po has the single entry 1/d = ${num(j.pa_minus_po, 6)} (row 4, column 3): it goes to 0 as d → ∞.`;
    $('.deeplink').href = `#fig=projection&d=${inf ? 'inf' : encodeURIComponent(num(d, 6))}&pt=${pt}`;
    vs.canvas.setAttribute('aria-label', `P(d), d = ${dText(d)}: ${p.simple.image ? `the corner ${vecText(o, 2)} lands at ${vecText(p.simple.image, 2)} on the plane z = ${dText(d)}` : 'no picture at d = ∞'}`);
    va.canvas.setAttribute('aria-label', `${j.alternate.name}, d = ${dText(d)}: the corner ${vecText(o, 2)} lands at ${vecText(p.alternate.image, 2)} on the plane z = 0`);
    frame(vs, 'simple');
    frame(va, 'alternate');
    vs.now();
    va.now();
    return true;
  }
  update(d, pt);
  showD(d);

  // ---- the depth panel (depth-panel.js, shared with camera.js) ----
  const dp = { near: 1, far: 20, a: 12, b: 13 };
  const panel = createDepthPanel($('.pj-depth-slot'), m3, { prefix: 'pj', names: { a: 'A', b: 'B' } });
  const dc = panel.controls;
  const ctl = {};
  const names = { near: 'near n', far: 'far f', a: 'distance of A', b: 'distance of B' };
  for (const [k, min, max, step] of [['near', 0.1, 10, 0.1], ['far', 1, 100, 1], ['a', 0.1, 100, 0.1], ['b', 0.1, 100, 0.1]]) {
    ctl[k] = createNumberControl(core, dc, { id: `pj-${k}`, label: names[k], min, max, step, value: dp[k], onChange: (x) => setDepth(k, x) });
  }
  const dmsg = el('p', 'dp-message');
  dmsg.id = 'pj-depth-msg';
  dmsg.setAttribute('role', 'alert');
  dmsg.hidden = true;
  dc.append(dmsg);
  function setDepth(k, x) {
    const next = { ...dp, [k]: x };
    const r = call3d(m3, 'figDepth', next.near, next.far, next.a, next.b);
    if (!r.ok) {
      dmsg.textContent = `${names[r.field] || r.field}: ${r.error}; the panel keeps near ${num(dp.near)}, far ${num(dp.far)}, A ${num(dp.a)}, B ${num(dp.b)}.`;
      dmsg.hidden = false;
      ctl[k].set(dp[k]);
      root.dataset.depthError = r.field;
      return;
    }
    dmsg.hidden = true;
    delete root.dataset.depthError;
    Object.assign(dp, next);
    panel.show(r.j);
  }
  setDepth('near', dp.near);
  return {
    state: () => ({ d, pt, ...last }),
    unmount() { vs.destroy(); va.destroy(); panel.destroy(); root.remove(); },
  };
}
