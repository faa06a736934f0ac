// pipeline.js — the "Pipeline" figure: one object (an extruded letter F, asymmetric so its orientation shows)
// followed through the whole viewing pipeline, one stage at a time:
//   object --M--> world --V (gluLookAt)--> eye --P (gluPerspective)--> clip --divide by w--> NDC --viewport--> window
// Each space is drawn with its own axes and, where it matters, the view volume (the frustum in world and eye
// space, its image in clip space, the NDC cube, the window box); this stage's matrix and the product so far are
// shown as tables; one chosen vertex is traced, its coordinates printed in every space reached so far.
// Next / Back (buttons; keys N / B, PageDown / PageUp, or → / ← on the figure, Home / End) step through the stages.
// M (its top three rows), eye / target / up, fovy / near / far and the viewport size are typed (the core's
// evalNumber); a value the core refuses is named and the last good state kept. aspect = width / height.
//
// Deep link / mount params:  #fig=pipeline&stage=3&vertex=8&m=1,0,0,0,0,1,0,0,0,0,1,0&eye=3,2,6&target=0.5,0.75,0&up=0,1,0
//   &fovy=45&near=2&far=12&w=640&h=480   (stage 0..5 or its name; m: M's top three rows; w, h: the viewport)
// Every number comes from the core (src/core/viewing/pipeline_figure.hpp through src/web/3d/bindings_pipeline.cpp).
// mount(container, { params }) -> { unmount(), state() }
import { evalNumber } from './core.js';
import { formatEntry } from './display.js';
import { el, vecText, num, linkCss, load3d, call3d, createView3d, createVectorField, createNumberControl, colour } from './fig3d-util.js';

export const PIPELINE_STAGES = Object.freeze([
  { name: 'object', title: 'Object space', what: 'The F as it was modelled: its own axes, its own origin.' },
  { name: 'world', title: 'World space', what: 'M places the object in the world: world = M · object. The camera (the eye and its view volume) is drawn too.' },
  { name: 'eye', title: 'Eye (camera) space', what: 'V = gluLookAt(eye, target, up) moves the world so that the eye is at the origin looking down −z with y up: eye = V · M · object.' },
  { name: 'clip', title: 'Clip space', what: 'P = gluPerspective(fovy, aspect, near, far): clip = P · V · M · object, four coordinates (x, y, z, w) with w = −z_eye. Drawn: x, y, z; the view volume is −w ≤ x, y, z ≤ w.' },
  { name: 'ndc', title: 'Normalized device coordinates', what: 'The perspective divide (x, y, z) / w: no matrix. The view volume has become the cube [−1, 1]³ (near at z = −1, far at +1).' },
  { name: 'window', title: 'Window (screen) space', what: 'The viewport: x_w = (x + 1)·width/2, y_w = (y + 1)·height/2 (y up, as OpenGL), depth = (z + 1)/2. The canvas row counts from the top: row = height − y_w.' },
]);
const MATRIX_NAMES = ['', 'M (model)', 'V (view, gluLookAt)', 'P (projection, gluPerspective)', '', 'W (viewport)'];
const PRODUCT_NAMES = ['I (nothing yet)', 'M', 'V · M', 'P · V · M', '', ''];
const C = { obj: '#2457c5', vol: '#d0612a', pick: '#c02a5a', eye: '#1e8a4c', faint: '#9aa3b2' };
export const PIPELINE_DEFAULTS = Object.freeze({
  m: [0.8660254037844387, 0, 0.5, 0.5, 0, 1, 0, 0, -0.5, 0, 0.8660254037844387, -1, 0, 0, 0, 1],
  eye: [3, 2, 6], target: [0.5, 0.75, 0], up: [0, 1, 0], fovy: 45, near: 2, far: 12, width: 640, height: 480, stage: 0, vertex: 8,
});
const FIELD_NAMES = { m: 'M', eye: 'eye', target: 'target', up: 'up', fovy: 'fovy', near: 'near', far: 'far', width: 'viewport width', height: 'viewport height', stage: 'stage', vertex: 'vertex' };

function matrixTable(rows, cls, label) {
  const body = rows.map((r) => `<tr>${r.map((x) => `<td>${formatEntry(x, 4)}</td>`).join('')}</tr>`).join('');
  return `<div class="pl-wrap"><table class="pl-matrix ${cls}" aria-label="${label}"><tbody>${body}</tbody></table></div>`;
}
const stageOf = (v) => {
  const i = PIPELINE_STAGES.findIndex((s) => s.name === v);
  if (i >= 0) return i;
  const n = Number(v);
  return Number.isInteger(n) && n >= 0 && n < PIPELINE_STAGES.length ? n : -1;
};
const typingIn = (t) => t && (t.matches('input, select, textarea, canvas') || t.isContentEditable);

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss('pipeline');
  const m3 = await load3d();
  const core = m3;   // evalNumber: bindings_core.cpp is in both modules
  const tryCore = (inp) => call3d(m3, 'figPipeline', JSON.stringify(inp));

  // ---- the link's params: each checked by the core on its own, a bad one named and the default kept ----
  let inp = { ...PIPELINE_DEFAULTS };
  const problems = [];
  const linkParam = (key, field, parse, what) => {
    if (!params.has(key)) return;
    const raw = params.get(key), v = parse(raw);
    const next = { ...inp, [field]: v };
    if (v !== null && !Number.isNaN(v) && tryCore(next).ok) inp = next;
    else problems.push(`${key}=${raw} is not ${what}; the default is used`);
  };
  const number = (s) => (s.trim() === '' ? NaN : Number(s));
  linkParam('stage', 'stage', (s) => { const i = stageOf(s); return i < 0 ? null : i; }, 'a stage 0 to 5 (or object, world, eye, clip, ndc, window)');
  linkParam('vertex', 'vertex', (s) => (Number.isInteger(Number(s)) ? Number(s) : null), 'a vertex 0 to 19');
  const list3 = (s) => { const a = s.split(',').map(number); return a.length === 3 && a.every(Number.isFinite) ? a : null; };
  linkParam('m', 'm', (s) => { const a = s.split(',').map(number); return a.length === 12 && a.every(Number.isFinite) ? [...a, 0, 0, 0, 1] : null; }, 'M\'s top three rows, 12 numbers within ±1000');
  linkParam('eye', 'eye', list3, 'an eye point x,y,z the camera can use');
  linkParam('target', 'target', list3, 'a target point x,y,z the camera can use');
  linkParam('up', 'up', list3, 'an up vector x,y,z not along the view');
  linkParam('fovy', 'fovy', number, 'an angle fovy in (0°, 180°)');
  linkParam('near', 'near', number, 'a near distance above 0 and below far');
  linkParam('far', 'far', number, 'a far distance above near, at most 1000');
  linkParam('w', 'width', number, 'a viewport width of 16 to 4096 pixels');
  linkParam('h', 'height', number, 'a viewport height of 16 to 4096 pixels');

  const root = el('section', 'figure figure-pipeline');
  root.setAttribute('aria-labelledby', 'pl-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="pl-title">The viewing pipeline: object → world → eye → clip → NDC → window</h1>
      <p class="lead">One letter F followed through every stage of OpenGL's pipeline. Each step multiplies by one matrix
        (or divides by w); the table follows one vertex through every space. Step with Next and Back (or the keys N and B).</p>
    </header>
    <nav class="pl-steps" aria-label="Pipeline stages">
      <button type="button" class="pl-back">Back</button>
      <ol class="pl-list"></ol>
      <button type="button" class="pl-next">Next</button>
    </nav>
    <p class="pl-problem dp-message" role="status" hidden></p>
    <p id="pl-msg" class="dp-message" role="alert" hidden></p>
    <div class="pl-layout">
      <section class="pl-space" aria-labelledby="pl-stage-title">
        <h2 id="pl-stage-title" aria-live="polite"></h2>
        <p class="pl-what f3-note"></p>
        <div class="pl-slot"></div>
        <p class="caption pl-legend"></p>
      </section>
      <section class="pl-numbers" aria-label="The matrices and the traced vertex">
        <div class="pl-vertex"><label for="pl-vertex">The traced vertex</label> <select id="pl-vertex"></select></div>
        <table class="pl-trace f3-table" aria-label="The traced vertex in every space so far"><tbody></tbody></table>
        <p class="pl-notes f3-note"></p>
        <div class="pl-mats"></div>
      </section>
    </div>
    <details class="pl-edit" open>
      <summary>Change M, the camera and the viewport</summary>
      <div class="pl-edit-grid">
        <fieldset class="pl-m f3-vector"><legend>M (the model matrix; its last row stays 0 0 0 1)</legend><div class="pl-m-grid"></div></fieldset>
        <div class="pl-cam"></div>
        <div class="pl-proj"></div>
      </div>
    </details>
    <p class="deeplink-row"><a class="deeplink" href="#fig=pipeline">Link to this figure</a></p>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.pl-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.pl-problem').hidden = false; }
  $('.pl-legend').innerHTML = [[C.obj, 'the F'], [C.vol, 'the view volume / NDC cube / window'], [C.eye, 'the eye'], [C.pick, 'the traced vertex']]
    .map(([c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');

  const list = $('.pl-list');
  const stageButtons = PIPELINE_STAGES.map((s, i) => {
    const li = el('li');
    const b = el('button', 'pl-stage', `${i}. ${s.name === 'ndc' ? 'NDC' : s.name}`);
    b.type = 'button';
    b.addEventListener('click', () => setStage(i));
    li.append(b);
    list.append(li);
    return b;
  });
  const msg = $('#pl-msg');
  let last = null;
  const v3 = createView3d($('.pl-slot'), m3, { label: 'The F in the current space', yaw: 35, pitch: 20, dist: 10, draw: (p) => draw(p) });

  // ---- drawing the current space ----
  const S = (s) => last.spaces[s];
  function winScale() { return 4 / Math.max(inp.width, inp.height); }
  function pt3(s, q) {   // a space's point -> drawing coordinates (clip: x, y, z; window: scaled pixels, flat)
    if (!q) return null;
    if (s === 5) { const k = winScale(); return [q[0] * k, q[1] * k, 0]; }
    return [q[0], q[1], q[2]];
  }
  function draw(p) {
    if (!last) return [];
    const s = inp.stage, sp = S(s), labels = [];
    const pts = sp.points.map((q) => pt3(s, q));
    const segs = (edges, P, c, a, w) => {
      const out = [];
      for (const [i, k] of edges) if (P[i] && P[k]) out.push(...P[i], ...P[k]);
      if (out.length) p.addSegments(out, ...colour(c, a), w);
    };
    const box = [];
    // the axes of this space
    const ax = s === 5 ? 0 : s === 4 ? 1.3 : s === 3 ? Math.max(1.5, inp.near) : 1.5;
    if (ax) {
      p.addArrow(0, 0, 0, ax, 0, 0, 1.5, 0.8, 0.25, 0.2, 0.9);
      p.addArrow(0, 0, 0, 0, ax, 0, 1.5, 0.2, 0.6, 0.25, 0.9);
      p.addArrow(0, 0, 0, 0, 0, ax, 1.5, 0.2, 0.35, 0.85, 0.9);
      labels.push({ at: [ax * 1.08, 0, 0], text: 'x' }, { at: [0, ax * 1.08, 0], text: 'y' }, { at: [0, 0, ax * 1.08], text: 'z' });
      box.push([0, 0, 0], [ax, ax, ax]);
    }
    if (sp.volume) {
      const V = sp.volume.points.map((q) => pt3(s, q));
      segs(sp.volume.edges, V, C.vol, 0.9, 2);
      if (s >= 3) box.push(...V);
      else box.push(...V.slice(0, 4));   // world, eye: frame the near rectangle and the eye, not the far plane
      if (s === 5) {
        labels.push({ at: V[0], text: '(0, 0)' }, { at: V[3], text: `(${inp.width}, ${inp.height})` });
      }
      if (s === 4) labels.push({ at: [1, 1, 1], text: '(1, 1, 1)' });
    }
    if (s === 1 || s === 2) {   // the eye
      const e = s === 1 ? inp.eye : [0, 0, 0];
      p.addPoint(...e, 11, ...colour(C.eye));
      labels.push({ at: e, text: 'eye' });
      box.push(e);
      if (s === 1) {   // the object's own axes, carried by M
        const m = inp.m, o = [m[3], m[7], m[11]];
        for (let c = 0; c < 3; c++) p.addSegments([...o, o[0] + 0.8 * m[c], o[1] + 0.8 * m[4 + c], o[2] + 0.8 * m[8 + c]], ...colour(C.faint, 0.9), 1.5);
      }
    }
    segs(last.object.edges, pts, C.obj, 1, 2.5);
    box.push(...pts.filter(Boolean));
    const tp = pts[inp.vertex];
    if (tp) { p.addPoint(...tp, 12, ...colour(C.pick)); labels.push({ at: tp, text: `v${inp.vertex}` }); }
    frame(box, s);
    return labels;
  }
  function frame(box, s) {
    const lo = [0, 1, 2].map((k) => Math.min(...box.map((q) => q[k]))), hi = [0, 1, 2].map((k) => Math.max(...box.map((q) => q[k])));
    const c = lo.map((x, k) => (x + hi[k]) / 2), r = Math.max(0.5, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
    if (v3.plot) v3.plot.setTarget(...c);
    const want = (1.15 * r) / Math.sin((20 * Math.PI) / 180);
    if (Math.abs(v3.view.dist - want) > 1e-6) { v3.view.dist = want; v3.redraw(); }
    void s;
  }

  // ---- the readout ----
  function writeNumbers() {
    const j = last, s = inp.stage, t = j.trace;
    const st = PIPELINE_STAGES[s];
    $('#pl-stage-title').textContent = `Stage ${s} of 5: ${st.title}`;
    $('.pl-what').textContent = st.what;
    stageButtons.forEach((b, i) => { if (i === s) b.setAttribute('aria-current', 'step'); else b.removeAttribute('aria-current'); b.classList.toggle('pl-done', i < s); });
    const back = $('.pl-back'), next = $('.pl-next');
    // a focused button that becomes disabled hands the focus to the other one (the keys keep working)
    if (s === 0 && document.activeElement === back) next.focus();
    if (s === PIPELINE_STAGES.length - 1 && document.activeElement === next) back.focus();
    back.disabled = s === 0;
    next.disabled = s === PIPELINE_STAGES.length - 1;
    root.dataset.stage = st.name;
    const v = (a, d = 4) => (a ? vecText(a, d) : '—');
    const rows = [
      ['object', 'object p', v(t.stages[0].vector)],
      ['world', 'world M·p', v(t.stages[1].vector)],
      ['eye', 'eye V·M·p', v(t.stages[2].vector)],
      ['clip', 'clip (x, y, z, w) = P·V·M·p', v(t.stages[3].vector)],
      ['ndc', 'NDC (x/w, y/w, z/w)', t.ndc ? v(t.ndc) : `none: w = ${num(t.divide.w)} (${t.divide.side.replace('_', ' ')})`],
      ['window', 'window (x px, y px up, depth)', t.window ? `${v(t.window)}; canvas row ${num(t.canvas_row, 2)} (from the top)` : 'none: not in front of the eye'],
    ];
    $('.pl-trace tbody').innerHTML = rows.slice(0, s + 1).map(([name, label, val], i) =>
      `<tr data-space="${name}"${i === s ? ' class="pl-now"' : ''}><th scope="row">${label}</th><td>${val}</td></tr>`).join('');
    $('.pl-notes').textContent = t.notes.join(' ');
    const sp = j.spaces[s];
    let mats = '';
    if (sp.matrix) mats += `<h3>This stage: ${MATRIX_NAMES[s]}</h3>${matrixTable(sp.matrix, `pl-m-${st.name}`, MATRIX_NAMES[s])}`;
    if (s === 4) mats += '<h3>This stage: divide by w (no matrix)</h3><p class="f3-note">NDC = (x/w, y/w, z/w) of clip.</p>';
    if (s === 5) mats += '<p class="f3-note">window = W · (x_ndc, y_ndc, z_ndc, 1)</p>';
    if (sp.product && s > 0) mats += `<h3>So far: ${PRODUCT_NAMES[s]}</h3>${matrixTable(sp.product, 'pl-m-product', `The product so far, ${PRODUCT_NAMES[s]}`)}`;
    if (s >= 4) mats += `<h3>So far: P · V · M, then the divide${s === 5 ? ', then W' : ''}</h3>${matrixTable(j.spaces[3].product, 'pl-m-product', 'P · V · M')}`;
    $('.pl-mats').innerHTML = mats;
    const sel = $('#pl-vertex');
    sel.value = String(inp.vertex);
    v3.canvas.setAttribute('aria-label', `${st.title}: the F${sp.volume ? ' and the view volume' : ''}; vertex ${inp.vertex} at ${rows[s][2]}`);
    const list = (a) => a.map((x) => num(x, 6).replace('−', '-')).join(',');
    $('.deeplink').href = `#fig=pipeline&stage=${s}&vertex=${inp.vertex}&m=${list(inp.m.slice(0, 12))}&eye=${list(inp.eye)}&target=${list(inp.target)}&up=${list(inp.up)}&fovy=${num(inp.fovy, 4)}&near=${num(inp.near, 4)}&far=${num(inp.far, 4)}&w=${inp.width}&h=${inp.height}`;
  }

  // Asks the core for the figure with `patch`; a refusal is named (at `where`) and the last good state kept.
  function update(patch, onRefuse) {
    const next = { ...inp, ...patch };
    const r = tryCore(next);
    if (!r.ok) {
      const name = FIELD_NAMES[r.field] || r.field;
      msg.textContent = `${name}: ${r.error}; the figure keeps the last good ${name}.`;
      msg.hidden = false;
      root.dataset.error = r.field;
      if (onRefuse) onRefuse();
      return false;
    }
    msg.hidden = true;
    delete root.dataset.error;
    inp = next;
    last = r.j;
    writeNumbers();
    v3.now();
    return true;
  }
  // The window is a flat rectangle: seen head-on there (y up), from the side again when leaving it.
  function faceView(s) {
    if (s === 5) Object.assign(v3.view, { yaw: 0, pitch: 0 });
    else if (inp.stage === 5) Object.assign(v3.view, { yaw: 35, pitch: 20 });
  }
  function setStage(s) { if (s >= 0 && s < PIPELINE_STAGES.length && s !== inp.stage) { faceView(s); update({ stage: s }); } }
  $('.pl-next').addEventListener('click', () => setStage(inp.stage + 1));
  $('.pl-back').addEventListener('click', () => setStage(inp.stage - 1));
  root.addEventListener('keydown', (e) => {
    if (typingIn(e.target) || e.ctrlKey || e.metaKey || e.altKey) return;
    const k = e.key;
    let s = null;
    if (k === 'n' || k === 'N' || k === 'PageDown' || k === 'ArrowRight') s = inp.stage + 1;
    else if (k === 'b' || k === 'B' || k === 'PageUp' || k === 'ArrowLeft') s = inp.stage - 1;
    else if (k === 'Home') s = 0;
    else if (k === 'End') s = PIPELINE_STAGES.length - 1;
    if (s === null) return;
    e.preventDefault();
    setStage(Math.max(0, Math.min(PIPELINE_STAGES.length - 1, s)));
  });

  // ---- the vertex ----
  const sel = $('#pl-vertex');
  sel.addEventListener('change', () => update({ vertex: Number(sel.value) }));

  // ---- M: its top three rows typed ----
  const mg = $('.pl-m-grid');
  const mInputs = [];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 4; c++) {
    const input = el('input', 'dp-input f3-num pl-m-cell');
    input.type = 'text';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.id = `pl-m-${r}${c}`;
    input.setAttribute('aria-label', `M row ${r + 1}, column ${c + 1}`);
    input.setAttribute('aria-describedby', 'pl-msg');
    mg.append(input);
    mInputs.push(input);
    input.addEventListener('change', () => {
      const k = r * 4 + c, v = evalNumber(core, input.value);
      const back = () => { input.value = num(inp.m[k], 4); };
      if (!v.ok) {
        msg.textContent = `M row ${r + 1}, column ${c + 1}: ${v.error}; the figure keeps ${num(inp.m[k], 4)}.`;
        msg.hidden = false;
        input.setAttribute('aria-invalid', 'true');
        root.dataset.error = 'm';
        return;
      }
      const m = inp.m.slice();
      m[k] = v.value;
      if (update({ m })) { input.setAttribute('aria-invalid', 'false'); back(); } else { input.setAttribute('aria-invalid', 'true'); }
    });
  }
  for (const c of [0, 1, 2, 3]) { const cell = el('span', 'pl-m-fixed', c === 3 ? '1' : '0'); cell.setAttribute('aria-hidden', 'true'); mg.append(cell); }
  const showM = () => mInputs.forEach((input, k) => { input.value = num(inp.m[k], 4); });
  showM();

  // ---- the camera and the projection ----
  const vf = {};
  for (const [k, label] of [['eye', 'eye'], ['target', 'target'], ['up', 'up']]) {
    vf[k] = createVectorField(m3, $('.pl-cam'), { id: `pl-${k}`, label, value: inp[k], onChange: (v) => { if (!update({ [k]: v })) vf[k].refuse(msg.textContent); else vf[k].set(v); } });
  }
  const nc = {};
  for (const [k, label, min, max, step, unit] of [['fovy', 'fovy', 1, 179, 1, '°'], ['near', 'near', 0.1, 50, 0.1, ''], ['far', 'far', 1, 1000, 1, ''],
    ['width', 'viewport width', 16, 4096, 1, ' px'], ['height', 'viewport height', 16, 4096, 1, ' px']]) {
    nc[k] = createNumberControl(core, $('.pl-proj'), { id: `pl-${k}`, label, min, max, step, unit, value: inp[k], onChange: (v) => { if (!update({ [k]: v })) nc[k].set(inp[k]); } });
  }

  if (inp.stage === 5) Object.assign(v3.view, { yaw: 0, pitch: 0 });
  if (!update({})) update({ ...PIPELINE_DEFAULTS });
  last.object.points.forEach((q, i) => sel.append(new Option(`v${i} ${vecText(q, 2)}`, String(i))));
  sel.value = String(inp.vertex);
  return {
    state: () => ({ ...inp, figure: last }),
    unmount() { v3.destroy(); nc.fovy && Object.values(nc).forEach((c) => c.dispose()); root.remove(); },
  };
}
