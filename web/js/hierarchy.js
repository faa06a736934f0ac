// hierarchy.js — the "Hierarchy" figure: CS184's skeleton (torso, head, arms, legs) drawn by a matrix-stack
// program (push / translate / rotate / draw / pop, one statement per line), posed by joint sliders. The
// program is listed with the current line highlighted; Step / Back / Run move through it, the matrix stack
// (depth, each entry) beside it, and each part appears as its draw statement runs. "One transform per part"
// flattens the scene: turning a shoulder then moves only the upper arm (the hand stays) — the hierarchy's
// one edit moves the whole arm. RPI's scene graph (Transform { Translate 1 0.5 0  Scale 2 2 2  Sphere }) is
// a preset with the flattened matrix T(1, 0.5, 0)·S(2) shown equal to the stack's.
//
// Deep link / mount params:  #fig=hierarchy&preset=skeleton&pose=shoulder_l:60,elbow_l:30&step=12&flat=1
//   preset skeleton | rpi; pose joint:degrees pairs; step how many statements have run (default: all);
//   flat=1 one transform per part (flattened at the rest pose). Every matrix comes from the core
//   (hierarchy.hpp through hierarchy_figure.hpp and bindings_fig3d.cpp); a typed joint angle in the link is
//   read by the core's evalNumber on the 3D module (the router fetches only transformlab3d for this figure:
//   app.js CORE3D_ONLY; `core` is null).
// mount(container, { params }) -> { unmount(), state() }
import { evalNumber } from './core.js';
import { matrixToMathML } from './mathml.js';
import { el, num, setHtml, setText, setAttr, createReadout, pointerHeld, linkCss, load3d, call3d, createView3d, model4, colour } from './fig3d-util.js';

export const HIERARCHY_LIMITS = Object.freeze({ JOINT_MAX_ABS: 180 });   // a joint slider's range (degrees)
// Display geometry only: each part's shape in its own coordinates (the joint at the origin, hanging along −y).
const BOX = (cx, cy, cz, sx, sy, sz) => ({ mesh: 'box', rows: [[sx, 0, 0], [0, sy, 0], [0, 0, sz]], t: [cx, cy, cz] });
export const SHAPES = {
  torso: [BOX(0, -0.5, 0, 2.8, 7, 1.6)],
  head: [{ mesh: 'sphere', rows: [[1.5, 0, 0], [0, 1.6, 0], [0, 0, 1.4]], t: [0, 0.4, 0] }, BOX(0, 0.4, 1.4, 0.5, 0.5, 0.6)],
  upper_arm: [BOX(0, -1.5, 0, 0.9, 3, 0.9)],
  lower_arm: [BOX(0, -1.5, 0, 0.8, 3, 0.8)],
  hand: [BOX(0, -0.7, 0.1, 0.9, 1.4, 0.45)],
  upper_leg: [BOX(0, -2, 0, 1.2, 4, 1.2)],
  leg: [BOX(0, -2, 0, 1.2, 4, 1.2)],
  lower_leg: [BOX(0, -2, 0, 1, 4, 1)],
  foot: [BOX(0, -0.4, 0.6, 1.1, 0.8, 2.2)],
  sphere: [{ mesh: 'sphere', rows: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t: [0, 0, 0] }],
  box: [BOX(0, 0, 0, 1, 1, 1)],
  cube: [BOX(0, 0, 0, 1, 1, 1)],
  cylinder: [{ mesh: 'cylinder', rows: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t: [0, 0, 0] }],
  cone: [{ mesh: 'cone', rows: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t: [0, 0, 0] }],
};
export const COLORS = { torso: '#5c6675', head: '#d0a15c', upper_arm: '#2457c5', lower_arm: '#4f7fe0', hand: '#8a5cc7', upper_leg: '#1e8a4c',
  leg: '#1e8a4c', lower_leg: '#3fae6a', foot: '#7c5a2a', sphere: '#d0612a', box: '#5c6675', cube: '#5c6675', cylinder: '#2457c5', cone: '#c02a5a' };
const VIEWS = { skeleton: { target: [0, 7, 0], dist: 29, yaw: 25, pitch: 10 }, rpi: { target: [1, 0.5, 0], dist: 10, yaw: 30, pitch: 20 } };
const PRESET_NAMES = { skeleton: 'CS184 skeleton', rpi: 'RPI scene graph: Translate 1 0.5 0, Scale 2 2 2, Sphere' };
const JOINT_WORDS = { head: 'head (turns about y)', shoulder_l: 'left shoulder', elbow_l: 'left elbow', wrist_l: 'left wrist', shoulder_r: 'right shoulder',
  elbow_r: 'right elbow', wrist_r: 'right wrist', hip_l: 'left hip', knee_l: 'left knee', ankle_l: 'left ankle', hip_r: 'right hip', knee_r: 'right knee', ankle_r: 'right ankle' };

// rows 4x4 -> the 3x3 and the translation, then the part's shape composed on (display: M · shape)
export function partModel(M, shape) {
  const L = [0, 1, 2].map((r) => [0, 1, 2].map((c) => M[r][0] * shape.rows[0][c] + M[r][1] * shape.rows[1][c] + M[r][2] * shape.rows[2][c]));
  const t = [0, 1, 2].map((r) => M[r][0] * shape.t[0] + M[r][1] * shape.t[1] + M[r][2] * shape.t[2] + M[r][3]);
  return model4(L, t);
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss();
  const problems = [];
  const m3 = await load3d();
  const presets = call3d(m3, 'fig3dHierarchyPresets').j;
  let preset = 'skeleton';
  if (params.has('preset')) { if (['skeleton', 'rpi'].includes(params.get('preset'))) preset = params.get('preset'); else problems.push(`preset=${params.get('preset')} is not skeleton or rpi; skeleton is used`); }
  const pose = { ...presets.skeleton.pose };
  if (params.has('pose')) {
    for (const pair of params.get('pose').split(',')) {
      const [name, value] = pair.split(':');
      const r = value === undefined ? { ok: false } : evalNumber(m3, value);
      if (!Object.prototype.hasOwnProperty.call(pose, name)) problems.push(`pose: “${name}” is not a joint (${Object.keys(pose).join(', ')})`);
      else if (!r.ok || Math.abs(r.value) > HIERARCHY_LIMITS.JOINT_MAX_ABS) problems.push(`pose: ${name} needs an angle within ±${HIERARCHY_LIMITS.JOINT_MAX_ABS}°; 0 is used`);
      else pose[name] = r.value;
    }
  }
  let flat = params.get('flat') === '1';
  if (params.has('flat') && !['0', '1'].includes(params.get('flat'))) problems.push(`flat=${params.get('flat')} is not 0 or 1; 0 is used`);
  let base = flat ? { ...presets.skeleton.pose } : null;
  let stepParam = null;
  if (params.has('step')) { const s = Number(params.get('step')); if (Number.isInteger(s) && s >= 0) stepParam = s; else problems.push(`step=${params.get('step')} is not a whole number of statements; the whole program runs`); }

  const root = el('section', 'figure figure-hierarchy');
  root.setAttribute('aria-labelledby', 'hi-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="hi-title">Hierarchical transforms: a skeleton drawn with a matrix stack</h1>
      <p class="lead">Each part is drawn in its parent's frame: push keeps the parent's matrix, translate and rotate
        right-multiply the current one, draw uses it, pop goes back. Step through the program and watch the stack;
        turn a joint and everything below it follows.</p>
    </header>
    <div class="f3-controls hi-top">
      <label for="hi-preset">Scene</label>
      <select id="hi-preset">${Object.entries(PRESET_NAMES).map(([k, n]) => `<option value="${k}">${n}</option>`).join('')}</select>
      <label class="hi-flat-label"><input type="checkbox" class="hi-flat"> one transform per part (flattened: no hierarchy)</label>
    </div>
    <p class="hi-problem dp-message" role="status" hidden></p>
    <div class="hi-layout">
      <div class="side">
        <h2 class="hi-h">Program</h2>
        <div class="f3-controls hi-steps" role="group" aria-label="Run the program">
          <button type="button" class="hi-reset">Start</button>
          <button type="button" class="hi-back">Back</button>
          <button type="button" class="hi-step">Step</button>
          <button type="button" class="hi-run">Run</button>
        </div>
        <p class="hi-where f3-note" aria-live="polite"></p>
        <ol class="hi-program" tabindex="0" aria-label="The program, one statement per line"></ol>
      </div>
      <figure class="panel f3-panel"><figcaption><h2 class="hi-caption">The scene</h2></figcaption>
        <div class="f3-slot"></div><p class="caption hi-note" aria-live="polite"></p></figure>
      <div class="side">
        <h2 class="hi-h">Joints</h2>
        <div class="hi-joints"></div>
        <h2 class="hi-h">Matrix stack</h2>
        <p class="hi-depth f3-note"></p>
        <ol class="hi-stack" aria-label="The matrix stack, top first"></ol>
        <div class="hi-rpi" hidden></div>
      </div>
    </div>
    <p class="deeplink-row"><a class="deeplink" href="#fig=hierarchy">Link to this figure</a></p>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.hi-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.hi-problem').hidden = false; }
  $('#hi-preset').value = preset;
  $('.hi-flat').checked = flat;

  let last = null, step = 0, scrolledTo = -1;
  const disposers = [];
  const joints = $('.hi-joints');
  const jointOrder = [...Object.keys(JOINT_WORDS).filter((k) => k in pose), ...Object.keys(pose).filter((k) => !(k in JOINT_WORDS))];
  for (const name of jointOrder) {
    const id = `hi-j-${name}`;
    const w = el('div', 'f3-number');
    w.innerHTML = `<label for="${id}">${JOINT_WORDS[name] || name} (${name}), degrees: <output for="${id}">${num(pose[name])}</output></label>
      <input id="${id}" type="range" min="${-HIERARCHY_LIMITS.JOINT_MAX_ABS}" max="${HIERARCHY_LIMITS.JOINT_MAX_ABS}" step="5" value="${pose[name]}">`;
    const input = w.querySelector('input');
    const held = pointerHeld(input, () => readout.flush());
    disposers.push(held.dispose);
    input.addEventListener('input', () => { pose[name] = Number(input.value); setText(w.querySelector('output'), num(pose[name])); update({ drag: held.down() }); });
    joints.append(w);
  }

  let viewKey = preset;
  const v3 = createView3d($('.f3-slot'), m3, { label: 'The scene drawn so far', ...VIEWS[preset], draw: (p) => draw(p) });

  const program = () => presets[preset].program;
  function drawnSoFar() {
    if (!last) return [];
    const lines = new Set(last.steps.slice(0, step).map((s) => s.line));
    const src = flat && last.flat ? last.flat.draws : last.draws;
    return src.filter((d) => lines.has(d.line));
  }
  function draw(p) {
    if (!last) return;
    const current = step > 0 ? last.steps[step - 1] : null;
    for (const d of drawnSoFar()) {
      const justDrawn = current && current.line === d.line;
      const c = colour(COLORS[d.part] || '#5c6675', 1);
      if (justDrawn) c.splice(0, 3, ...c.slice(0, 3).map((x) => Math.min(1, x * 0.7 + 0.35)));
      for (const shape of SHAPES[d.part] || SHAPES.box) p.addMesh(shape.mesh, partModel(d.matrix, shape), ...c, true);
    }
    // the current frame: its axes at the current matrix
    const M = current ? current.matrix : [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    const o = [M[0][3], M[1][3], M[2][3]];
    const len = preset === 'rpi' ? 1 : 2.5;
    const axis = (i, col) => { const d = [M[0][i], M[1][i], M[2][i]]; const n = Math.hypot(...d) || 1; p.addArrow(...o, ...o.map((x, k) => x + (len * d[k]) / n), 3, ...col); };
    axis(0, [0.8, 0.2, 0.15, 1]); axis(1, [0.15, 0.6, 0.2, 1]); axis(2, [0.15, 0.3, 0.85, 1]);
    p.addLines([-8, 0, 0, 8, 0, 0], 0.75, 0.78, 0.82, 1, 1);
    p.addLines([0, 0, -8, 0, 0, 8], 0.75, 0.78, 0.82, 1, 1);
  }

  // the program, the notes and the scene graph check: written with the readout
  function writeScene() {
    const programBefore = $('.hi-program').tlHtml;
    setHtml($('.hi-program'), last.steps.map((s) => `<li data-line="${s.line}">${s.statement.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' }[c]))}</li>`).join(''));
    if ($('.hi-program').tlHtml !== programBefore) scrolledTo = -1;   // new lines: scroll to the step again
    if (flat && last.flat) {
      const f = last.flat;
      setText($('.hi-note'), `One transform per part: each part has its own matrix (${f.draws.length} loads). This edit moved ${f.moved} part${f.moved === 1 ? '' : 's'}; `
        + `in the hierarchy the same joint change moves ${f.moved_hierarchy}. Turn a shoulder: only the upper arm turns, the lower arm and hand stay behind — to raise the arm, every part's matrix must be rewritten. The hierarchy does it with one rotate.`);
      root.dataset.moved = String(f.moved);
      root.dataset.movedHierarchy = String(f.moved_hierarchy);
    } else {
      setText($('.hi-note'), preset === 'skeleton' ? 'The hierarchy: a joint\'s rotate sits before its part\'s draw and inside the push of everything below it, so one edit moves the whole limb.' : '');
      delete root.dataset.moved;
      delete root.dataset.movedHierarchy;
    }
    setText($('.hi-caption'), flat ? 'The scene with one transform per part' : `The scene: ${PRESET_NAMES[preset]}`);
    const rpi = $('.hi-rpi');
    rpi.hidden = preset !== 'rpi';
    if (preset === 'rpi') {
      const c = presets.rpi_check;
      setHtml(rpi, `<h2 class="hi-h">Flattened</h2><p>T(1, 0.5, 0)·S(2), multiplied out:</p>${matrixToMathML(c.product, { digits: 3 })}
        <p>the sphere's matrix from the stack:</p>${matrixToMathML(c.draw, { digits: 3 })}
        <p class="f3-check hi-equal" data-agree="${c.equal}">${c.equal ? 'They are equal: the scene graph is the product of its transforms, outermost first.' : 'They differ.'}</p>`);
    }
    joints.hidden = preset !== 'skeleton';
  }
  // drag: a joint slider is being dragged (the program, stack and texts follow at most every DRAG_READOUT_MS)
  function showStep({ drag = false } = {}) {
    if (!last) return;
    v3.now();   // the view first: the layout is still clean
    if (drag) readout.drag(); else readout.now();
  }
  const readout = createReadout(() => {
    if (!last) return;
    writeScene();
    const n = last.steps.length;
    root.querySelectorAll('.hi-program li').forEach((li, i) => {
      if (i === step - 1) setAttr(li, 'aria-current', 'step'); else if (li.hasAttribute('aria-current')) li.removeAttribute('aria-current');
      if (li.classList.contains('hi-done') !== (i < step - 1)) li.classList.toggle('hi-done', i < step - 1);
    });
    const cur = step > 0 ? last.steps[step - 1] : null;
    setText($('.hi-where'), cur ? `Statement ${step} of ${n} ran: ${cur.statement}` : `Nothing has run yet (statement 0 of ${n}).`);
    // scrolled to when the step changes, not on every redraw (a joint dragged keeps the step)
    const li = step > 0 && step !== scrolledTo ? root.querySelectorAll('.hi-program li')[step - 1] : null;
    if (li) li.scrollIntoView({ block: 'nearest' });
    scrolledTo = step;
    const stack = cur ? cur.stack : [];
    const currentM = cur ? cur.matrix : [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    setText($('.hi-depth'), `Depth ${stack.length}: ${stack.length} saved ${stack.length === 1 ? 'matrix' : 'matrices'} under the current one.`);
    setAttr(root, 'data-depth', String(stack.length));
    setAttr(root, 'data-step', String(step));
    setHtml($('.hi-stack'), [...stack.map((m, i) => `<li><h3>saved ${i + 1} (pushed ${i === 0 ? 'first' : ''})</h3>${matrixToMathML(m, { digits: 2 })}</li>`),
      `<li class="hi-top"><h3>current matrix</h3>${matrixToMathML(currentM, { digits: 2 })}</li>`].join(''));
    $('.hi-back').disabled = step === 0;
    $('.hi-reset').disabled = step === 0;
    $('.hi-step').disabled = step === n;
    $('.hi-run').disabled = step === n;
    const drawn = drawnSoFar();
    setAttr(root, 'data-drawn', String(drawn.length));
    setAttr(v3.canvas, 'aria-label', `The scene after ${step} of ${n} statements: ${drawn.length ? drawn.map((d) => d.part.replace('_', ' ')).join(', ') : 'nothing drawn yet'}`);
    setAttr($('.deeplink'), 'href', `#fig=hierarchy&preset=${preset}${preset === 'skeleton' ? `&pose=${Object.entries(pose).filter(([, v]) => v).map(([k, v]) => `${k}:${num(v)}`).join(',')}` : ''}${step < n ? `&step=${step}` : ''}${flat ? '&flat=1' : ''}`);
  });

  function update({ keepStep = true, drag = false } = {}) {
    const r = call3d(m3, 'fig3dHierarchy', program(), JSON.stringify(preset === 'skeleton' ? pose : {}), flat ? JSON.stringify(preset === 'skeleton' ? base : {}) : '');
    if (!r.ok) { $('.hi-note').textContent = `The program could not run: ${r.error}`; return; }
    const prevN = last ? last.steps.length : 0;
    last = r.j;
    const n = last.steps.length;
    if (!keepStep || prevN !== n) step = stepParam !== null ? Math.min(stepParam, n) : n;
    stepParam = null;
    showStep({ drag });
  }

  $('.hi-step').addEventListener('click', () => { if (last && step < last.steps.length) { step++; showStep(); } });
  $('.hi-back').addEventListener('click', () => { if (step > 0) { step--; showStep(); } });
  $('.hi-run').addEventListener('click', () => { if (last) { step = last.steps.length; showStep(); } });
  $('.hi-reset').addEventListener('click', () => { step = 0; showStep(); });
  $('#hi-preset').addEventListener('change', (e) => {
    preset = e.target.value;
    if (viewKey !== preset) {
      viewKey = preset;
      const v = VIEWS[preset];
      Object.assign(v3.view, { yaw: v.yaw, pitch: v.pitch, dist: v.dist });
      v3.plot.setTarget(...v.target);
    }
    last = null;
    update({ keepStep: false });
  });
  $('.hi-flat').addEventListener('change', (e) => {
    flat = e.target.checked;
    base = flat ? { ...pose } : null;
    update();
  });
  update({ keepStep: false });
  return {
    state: () => ({ ...last, step, flat, preset }),
    unmount() { readout.cancel(); disposers.forEach((d) => d()); v3.destroy(); root.remove(); },
  };
}
