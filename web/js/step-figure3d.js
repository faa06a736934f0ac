// step-figure3d.js — the figures of 3D worksheet steps (worksheets/README.md, "3D step figures"), drawn by the
// 3D module's renderer (plot3d.js: Plot3D) in a compact step mode. Fetched only by a 3D sheet's steps (the
// 2D sheets and figures never load it). Every number comes from the core: the figure's matrices, mark, pose
// and t from wsFigure3d (src/core/worksheet/figure3d.hpp, evaluated in the variant), rotations from core3d.js,
// the skeleton's parts from the Hierarchy figure's program (fig3dHierarchy); the JS only places them.
//
//   rotation3d   the letter F turned by m (the target); `start`: the orientation before (faint); `then`: a
//                second copy (the other order) beside it; the axis and angle of m drawn through the origin
//   point3d      the frame moved by m and the step's point or direction (the step's "from"); after checking
//                the image M p (orange) and the student's point (blue)
//   rodrigues3d  the axis k and angle of m, the vector v (`mark`) and the circle its tip turns on; `target`:
//                the matrix the step asks for (a term of the formula, default m), shown as target·v
//   slerp3d      the orientations `first` and `then`, the slerp path of the body x axis, the orientation at `t`
//   skeleton3d   CS184's skeleton in the `pose`, the part whose matrix is start·m in colour (others grey)
//   projection3d the eye (`eye`; none: orthographic, projectors along z), the image plane z = `plane`, the step's
//                point p (or `mark` for a matrix step) and its projector; after Check m p (orange) and the
//                student's point, or the student's matrix applied to p (blue)
//   camera3d     the camera of `view` and `projection` in the world (the core's camera: eye, axes u v w, the
//                frustum from near to far, far pulled in), the target `mark`, the step's point in its `space`;
//                after Check the target m p and the student's point taken back to the world from the `answer`
//                space (camera: V⁻¹; ndc, window: (P V)⁻¹, z clamped to the far plane for points at infinity),
//                a direction as a ray from the eye, a view matrix (or its inverse) as the camera it describes
//
// After Check, showAnswer(verdict) draws the student's answer as read by the core (verdict.value) in blue
// beside the target in orange, and says how far apart they are (data-answer on the figure: "match" | "differs").
// An edit of the answer after Check clears the drawn answer and says so (clearAnswer(note): data-answer "stale").
//
// mount(container, { core3d, step, data }) -> { unmount(), showAnswer(verdict), clearAnswer(note), snapshot(), state() }
//   data: the wsFigure3d answer ({ ok, figure, matrices, mark, pose, t } or { ok: false, error, field })
import { createPlot3d, colour, model4 } from './plot3d.js';
import * as rot from './core3d.js';
import { formatNumber, formatCoordinate } from './display.js';

const C = { target: '#d0612a', answer: '#2457c5', then: '#2a8f8f', before: '#9aa3b0', axis: '#8a5cc7', world: '#aab1bd', v: '#3b4350', grey: '#c5cad3' };
const AXIS_HUE = ['#c8372d', '#2b8a3e', '#2457c5'];
// Display tolerances: below them the answer is drawn as matching the target.
export const STEP_FIGURE3D_LIMITS = Object.freeze({ MATCH_DEG: 0.05, MATCH_DIST: 1e-3, CANVAS_PX: 300, CANVAS_PX_NARROW: 240 });

const I3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const rows3 = (M) => M.slice(0, 3).map((r) => r.slice(0, 3));
const tr4 = (M) => [M[0][3], M[1][3], M[2][3]];
const mul4 = (A, B) => A.map((r) => [0, 1, 2, 3].map((c) => r[0] * B[0][c] + r[1] * B[1][c] + r[2] * B[2][c] + r[3] * B[3][c]));
const as4 = (M) => (M.length === 4 ? M : [...M.map((r) => [...r, 0]), [0, 0, 0, 1]]);
const apply4 = (M, p) => [0, 1, 2, 3].map((i) => M[i][0] * p[0] + M[i][1] * p[1] + M[i][2] * p[2] + M[i][3] * (p.length > 3 ? p[3] : 1));
const apply3 = (M, v) => [0, 1, 2].map((i) => M[i][0] * v[0] + M[i][1] * v[1] + M[i][2] * v[2]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a, s) => a.map((x) => x * s);
const norm = (a) => Math.hypot(a[0], a[1], a[2]);
const deg = (x) => `${formatNumber(x, { decimals: 1 })}°`;
const pt = (p) => `(${p.map((x) => formatCoordinate(x, 2)).join(', ')})`;
// a point of space from homogeneous coordinates (w = 0: a direction, kept as is)
const affine = (p) => (p.length > 3 && p[3] !== 0 && p[3] !== 1 ? [p[0] / p[3], p[1] / p[3], p[2] / p[3]] : p.slice(0, 3));

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// The rotation a verdict's value names (rows 3x3), or { error } — read by the core (core3d.js).
function answerRotation(core3d, value, target) {
  let r = null;
  if (Array.isArray(value.matrix)) return { rows: rows3(value.matrix), matrix: true };
  if (Array.isArray(value.quaternion)) r = rot.fromQuaternion(core3d, value.quaternion);
  else if (Array.isArray(value.euler)) r = rot.fromEuler(core3d, value.order, value.euler);
  else if (Array.isArray(value.axis)) r = rot.fromAxisAngle(core3d, value.axis, value.angle);
  else if (Array.isArray(value.rotation_vector)) r = rot.fromRotationVector(core3d, value.rotation_vector);
  else if (typeof value.number === 'number' && target && target.ok) r = rot.fromAxisAngle(core3d, target.axis, value.number);
  if (!r) return null;
  return r.ok ? { rows: r.matrix } : { error: r.error };
}

export async function mount(container, { core3d, step = {}, data } = {}) {
  const root = el('figure', 'ws3-fig');
  Object.assign(root.style, { display: 'block', margin: '0', width: '100%' });
  root.dataset.figure = (data && data.figure) || '';
  const wrap = el('div', 'ws3-canvas');
  Object.assign(wrap.style, { position: 'relative', width: '100%', maxWidth: '640px', height: `${matchMedia('(max-width: 700px)').matches ? STEP_FIGURE3D_LIMITS.CANVAS_PX_NARROW : STEP_FIGURE3D_LIMITS.CANVAS_PX}px` });
  const caption = el('figcaption', 'ws3-caption');
  Object.assign(caption.style, { display: 'block', marginTop: '0.4rem' });
  const diff = el('p', 'ws3-diff');
  diff.hidden = true;
  root.append(wrap, caption, diff);
  container.append(root);
  if (!data || !data.ok) {
    wrap.remove();
    caption.textContent = `(This step's figure could not be drawn: ${data ? data.error : 'no figure data'}.)`;
    return { unmount() { root.remove(); }, showAnswer() {}, clearAnswer() {}, snapshot: () => [], state: () => ({ ok: false }) };
  }
  const M = data.matrices || {};
  const kind = data.figure;
  const plot = createPlot3d(wrap, core3d, { label: 'step figure', className: 'ws3-plot' });
  Object.assign(plot.element.style, { width: '100%', height: '100%' });
  let answer = null;   // { rows } | { point } | { error }
  let diffState = '';

  // ---- per figure: what it shows, its view, its caption --------------------------------------------------
  const target = M.m ? rot.fromMatrix(core3d, rows3(M.m)) : null;   // ok: false when m is not a rotation
  let skeleton = null;
  if (kind === 'skeleton3d') skeleton = await loadSkeleton(core3d, data.pose || {}, M);

  function addFrame(p, R, at, s, alpha = 1) {
    for (let k = 0; k < 3; ++k) {
      const tip = [0, 1, 2].map((i) => at[i] + R[i][k] * s);
      p.addArrow(at[0], at[1], at[2], tip[0], tip[1], tip[2], 3, ...colour(AXIS_HUE[k], alpha));
    }
  }
  function addWorld(p, len) {
    const labels = [];
    for (let k = 0; k < 3; ++k) {
      const e = [0, 0, 0];
      e[k] = len;
      p.addSegments([-e[0], -e[1], -e[2], e[0], e[1], e[2]], ...colour(C.world), 1);
      labels.push({ at: e, text: 'xyz'[k], className: 'ws3-world' });
    }
    return labels;
  }
  const letter = (p, R, at, hex, alpha, s = 1.3) => p.addMesh('letterF', model4(R, at, s), ...colour(hex, alpha), true);

  function drawRotation(p) {
    const labels = addWorld(p, 2);
    const side = M.then ? 1.5 : 0;
    const at = [-side, 0, 0];
    if (M.start) letter(p, rows3(M.start), at, C.before, 0.3);
    letter(p, rows3(M.m), at, C.target, answer ? 0.45 : 1);
    if (!answer) addFrame(p, rows3(M.m), at, 1.35);
    if (target && target.ok && target.angle > 1e-9) {
      const k = target.axis;
      p.addSegments([at[0] - 1.8 * k[0], at[1] - 1.8 * k[1], at[2] - 1.8 * k[2], at[0] + 1.8 * k[0], at[1] + 1.8 * k[1], at[2] + 1.8 * k[2]], ...colour(C.axis), 3);
      labels.push({ at: [at[0] + 1.8 * k[0], at[1] + 1.8 * k[1], at[2] + 1.8 * k[2]], text: 'axis', className: 'ws3-axis' });
    }
    if (M.then) {
      letter(p, rows3(M.then), [side, 0, 0], C.then, 1);
      addFrame(p, rows3(M.then), [side, 0, 0], 1.2);
    }
    if (answer && answer.rows) {
      letter(p, answer.rows, at, C.answer, 1);
      addFrame(p, answer.rows, at, 1.35);
    }
    return labels;
  }

  function pointFrom() { return Array.isArray(step.from) ? step.from.map(Number) : [0, 0, 0]; }
  function drawPoint(p) {
    const from = pointFrom();
    const dir = from.length > 3 && from[3] === 0;
    const img = affine(apply4(M.m, from));
    const raw = from.slice(0, 3);
    const labels = addWorld(p, Math.max(2, reach()));
    addFrame(p, rows3(M.m), tr4(M.m), 1, 0.9);
    labels.push({ at: tr4(M.m), text: 'M', className: 'ws3-frame' });
    if (dir) p.addArrow(0, 0, 0, ...raw, 3, ...colour(C.v));
    else p.addPoint(...raw, 11, ...colour(C.v));
    labels.push({ at: raw, text: from.length > 3 && !dir && from[3] !== 1 ? `(x, y, z) of the 4 numbers` : (dir ? 'd' : 'p'), className: 'ws3-v' });
    if (from.length > 3 && !dir && from[3] !== 1) p.addSegments([0, 0, 0, ...raw], ...colour(C.before), 1.5);   // the line of (x, y, z, w) ≡ (x/w, y/w, z/w, 1)
    if (answer) {
      if (dir) p.addArrow(0, 0, 0, ...img, 3, ...colour(C.target, 0.8)); else p.addPoint(...img, 13, ...colour(C.target, 0.8));
      labels.push({ at: img, text: 'target', className: 'ws3-target' });
      if (answer.point) {
        const a = affine(answer.point);
        if (dir) p.addArrow(0, 0, 0, ...a, 3, ...colour(C.answer)); else p.addPoint(...a, 10, ...colour(C.answer));
        labels.push({ at: a, text: 'yours', className: 'ws3-answer' });
      }
    }
    return labels;
  }
  function reach() {   // the half size of what a point figure shows
    const from = pointFrom();
    const pts = [from.slice(0, 3), affine(apply4(M.m, from)), tr4(M.m)];
    if (answer && answer.point) pts.push(affine(answer.point));
    return Math.max(1.5, ...pts.map(norm)) * 1.15;
  }

  function drawRodrigues(p) {
    const labels = addWorld(p, 1.9);
    const v = data.mark || [0, 1, 0];
    const k = target && target.ok && target.angle > 1e-9 ? target.axis : [0, 0, 1];
    p.addArrow(-1.7 * k[0], -1.7 * k[1], -1.7 * k[2], 1.7 * k[0], 1.7 * k[1], 1.7 * k[2], 4, ...colour(C.axis));
    labels.push({ at: scale(k, 1.7), text: `k, α = ${target && target.ok ? deg(target.angle) : '?'}`, className: 'ws3-axis' });
    p.addArrow(0, 0, 0, ...v, 3, ...colour(C.v));
    labels.push({ at: v, text: 'v', className: 'ws3-v' });
    // the circle the tip of v turns on: centre (k·v) k, in the plane across k
    const c = scale(k, dot(k, v)), r = norm(sub(v, c));
    if (r > 1e-6) {
      const e1 = scale(sub(v, c), 1 / r), e2 = [k[1] * e1[2] - k[2] * e1[1], k[2] * e1[0] - k[0] * e1[2], k[0] * e1[1] - k[1] * e1[0]];
      p.addRing(model4([[e1[0], e2[0], k[0]], [e1[1], e2[1], k[1]], [e1[2], e2[2], k[2]]], c), r, 1.5, ...colour(C.axis, 0.6));
      p.addSegments([...c, ...v], ...colour(C.before), 1.5);
    }
    if (answer) {
      const T = rows3(M.target || M.m);
      const tv = apply3(T, v);
      p.addArrow(0, 0, 0, ...tv, 4, ...colour(C.target, 0.85));
      labels.push({ at: tv, text: 'target', className: 'ws3-target' });
      const av = answer.rows ? apply3(answer.rows, v) : answer.point ? answer.point.slice(0, 3) : null;
      if (av) { p.addArrow(0, 0, 0, ...av, 3, ...colour(C.answer)); labels.push({ at: av, text: 'yours', className: 'ws3-answer' }); }
    }
    return labels;
  }

  function slerpQuats() {
    const a = rot.fromMatrix(core3d, rows3(M.first)), b = rot.fromMatrix(core3d, rows3(M.then));
    return a.ok && b.ok ? [a.quaternion, b.quaternion] : null;
  }
  function drawSlerp(p) {
    const labels = addWorld(p, 1.9);
    const qs = slerpQuats();
    letter(p, rows3(M.first), [0, 0, 0], C.before, 0.35);
    letter(p, rows3(M.then), [0, 0, 0], C.then, 0.35);
    if (qs) {
      const path = [];
      for (let i = 0; i <= 32; ++i) {
        const s = rot.slerp(core3d, qs[0], qs[1], i / 32);
        if (s.ok) path.push(s.matrix[0][0] * 1.6, s.matrix[1][0] * 1.6, s.matrix[2][0] * 1.6);
      }
      if (path.length >= 6) p.addLines(path, ...colour(C.axis), 3);
      labels.push({ at: [M.first[0][0] * 1.6, M.first[1][0] * 1.6, M.first[2][0] * 1.6], text: 'a', className: 'ws3-v' },
        { at: [M.then[0][0] * 1.6, M.then[1][0] * 1.6, M.then[2][0] * 1.6], text: 'b', className: 'ws3-then' });
      if (answer) {
        const s = rot.slerp(core3d, qs[0], qs[1], data.t);
        if (s.ok) letter(p, s.matrix, [0, 0, 0], C.target, 0.45);
        if (answer.rows) { letter(p, answer.rows, [0, 0, 0], C.answer, 1); addFrame(p, answer.rows, [0, 0, 0], 1.3); }
      }
    }
    return labels;
  }
  function slerpTarget() {
    const qs = slerpQuats();
    const s = qs ? rot.slerp(core3d, qs[0], qs[1], data.t) : null;
    return s && s.ok ? s.matrix : null;
  }

  function drawSkeleton(p) {
    if (!skeleton || !skeleton.ok) return [];
    const labels = [];
    const W = skeleton.world;
    for (const d of skeleton.draws) {
      const on = d === skeleton.part;
      for (const s of skeleton.shapes[d.part] || []) p.addMesh(s.mesh, skeleton.partModel(d.matrix, s), ...colour(on ? skeleton.colors[d.part] : C.grey, on ? (answer ? 0.5 : 1) : 0.35), true);
    }
    addFrame(p, rows3(W), tr4(W), 1.6);
    if (answer && answer.rows && skeleton.part) {
      const A = mul4(M.start || [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], as4(answer.rows4 || answer.rows));
      for (const s of skeleton.shapes[skeleton.part.part] || []) p.addMesh(s.mesh, skeleton.partModel(A, s), ...colour(C.answer, 0.85), true);
      addFrame(p, rows3(A), tr4(A), 1.6);
    }
    if (answer && (answer.point || step.kind === 'point')) {
      const t = affine(apply4(W, pointFrom()));
      p.addPoint(...t, 13, ...colour(C.target, 0.9));
      labels.push({ at: t, text: 'target', className: 'ws3-target' });
      if (answer.point) { p.addPoint(...affine(answer.point), 10, ...colour(C.answer)); labels.push({ at: affine(answer.point), text: 'yours', className: 'ws3-answer' }); }
    }
    return labels;
  }

  // ---- projection3d -----------------------------------------------------------------------------------
  function projSubject() {   // the step's point (or direction), else the figure's mark
    const f = Array.isArray(step.from) ? step.from.map(Number) : data.mark ? [...data.mark, 1] : [1, 1, 2];
    return f.length === 3 ? [...f, 1] : f;
  }
  function projImage(M4, p) {   // where M4 sends p, as a point of space (null when at infinity)
    const h = apply4(M4, p);
    return Math.abs(h[3]) < 1e-12 ? null : [h[0] / h[3], h[1] / h[3], h[2] / h[3]];
  }
  function projReach() {
    const p = projSubject(), img = projImage(M.m, p);
    const pts = [p.slice(0, 3), img || [0, 0, 0], data.eye || [0, 0, 0]];
    if (answer && answer.point) pts.push(affine(answer.point));
    return Math.max(2, ...pts.map(norm)) * 1.1;
  }
  function drawProjection(p) {
    const R = projReach();
    const labels = addWorld(p, R);
    const z = data.plane, S = Math.min(R, Math.max(1.5, R * 0.8));
    p.addLines([-S, -S, z, S, -S, z, S, S, z, -S, S, z, -S, -S, z], ...colour(C.axis, 0.7), 2);
    labels.push({ at: [S, S, z], text: `image plane z = ${formatNumber(z, { decimals: 2 })}`, className: 'ws3-axis' });
    const subj = projSubject(), dir = subj[3] === 0, raw = subj.slice(0, 3);
    const eye = data.eye || null;
    const img = projImage(M.m, subj);
    if (eye) { p.addPoint(...eye, 12, ...colour(C.v)); labels.push({ at: eye, text: 'eye', className: 'ws3-v' }); }
    if (dir) {
      p.addArrow(0, 0, 0, ...raw, 3, ...colour(C.v));
      labels.push({ at: raw, text: 'd', className: 'ws3-v' });
      if (eye && img) p.addSegments([...eye, ...img], ...colour(C.before), 1.5);   // the line through the eye along d
    } else {
      p.addPoint(...raw, 11, ...colour(C.v));
      labels.push({ at: raw, text: 'p', className: 'ws3-v' });
      if (img) p.addSegments(eye ? [...eye, ...(norm(sub(img, eye)) > norm(sub(raw, eye)) ? img : raw)] : [...raw, ...img], ...colour(C.before), 1.5);
    }
    if (answer && img) {
      p.addPoint(...img, 13, ...colour(C.target, 0.8));
      labels.push({ at: img, text: 'target', className: 'ws3-target' });
      const a = answer.point ? affine(answer.point) : answer.matrix ? projImage(answer.matrix, subj) : null;
      if (a) { p.addPoint(...a, 10, ...colour(C.answer)); labels.push({ at: a, text: 'yours', className: 'ws3-answer' }); }
    }
    return labels;
  }

  // ---- camera3d -----------------------------------------------------------------------------------------
  const cam = data.camera || null;
  const camSubject = () => (Array.isArray(step.from) ? (step.from.length === 3 ? [...step.from.map(Number), 1] : step.from.map(Number)) : null);
  const clampNdc = (q) => [q[0], q[1], Math.max(-1, Math.min(1, q[2])), 1];
  // a point or direction of `space` in the world: { at } or { dir }
  function toWorld(h, space) {
    if (!cam) return null;
    if (space === 'window') {
      const [W, H] = data.viewport || [1, 1];
      return toWorld([2 * h[0] / W - 1, 2 * h[1] / H - 1, 2 * h[2] - 1, 1], 'ndc');
    }
    if (space === 'ndc') {
      const q = Math.abs(h.length > 3 ? h[3] : 1) < 1e-12 ? null : affine(h.length > 3 ? h : [...h, 1]);
      if (!q) return null;
      const w = apply4(cam.ndc_to_world, clampNdc(q));
      return Math.abs(w[3]) < 1e-12 ? null : { at: [w[0] / w[3], w[1] / w[3], w[2] / w[3]] };
    }
    const v = h.length > 3 ? h : [...h, 1];
    const w = space === 'camera' ? apply4(cam.to_world, v) : v;
    if (Math.abs(w[3]) < 1e-12) return { dir: w.slice(0, 3) };
    return { at: affine(w) };
  }
  const camScale = () => (data.mark && cam ? Math.max(1, norm(sub(data.mark, cam.eye))) : 3);
  function putWorld(p, labels, wpt, hex, size, text, cls) {
    if (!wpt) return;
    if (wpt.at) { p.addPoint(...wpt.at, size, ...colour(hex)); labels.push({ at: wpt.at, text, className: cls }); return; }
    const n = norm(wpt.dir);
    if (n < 1e-12) return;
    const tip = cam.eye.map((x, i) => x + (wpt.dir[i] / n) * camScale() * 1.2);
    p.addArrow(...cam.eye, ...tip, 3, ...colour(hex));
    labels.push({ at: tip, text, className: cls });
  }
  function camAxes(p, eye, u, v, w, alpha = 1, s = 0.3 * camScale()) {
    [u, v, w].forEach((a, k) => p.addArrow(...eye, ...eye.map((x, i) => x + a[i] * s), 3, ...colour(AXIS_HUE[k], alpha)));
  }
  function camReach() {
    if (!cam) return 3;
    const pts = [cam.eye, ...cam.far, ...(data.mark ? [data.mark] : [])];
    const c = pts.reduce((a, q) => a.map((x, i) => x + q[i] / pts.length), [0, 0, 0]);
    return { c, r: Math.max(2, ...pts.map((q) => norm(sub(q, c)))) };
  }
  function drawCamera(p) {
    if (!cam) return [];
    const labels = addWorld(p, 1.5);
    camAxes(p, cam.eye, cam.u, cam.v, cam.w, answer && answer.camera ? 0.4 : 1);
    labels.push({ at: cam.eye, text: 'eye', className: 'ws3-v' });
    const [n, f] = [cam.near, cam.far];
    const ring = (q) => [...q[0], ...q[1], ...q[2], ...q[3], ...q[0]];
    p.addLines(ring(n), ...colour(C.axis), 2);
    p.addLines(ring(f), ...colour(C.axis, 0.5), 1.5);
    p.addSegments(f.flatMap((q) => [...cam.eye, ...q]), ...colour(C.axis, 0.45), 1);
    labels.push({ at: n[2], text: 'near', className: 'ws3-axis' });
    if (data.mark) { p.addPoint(...data.mark, 11, ...colour(C.then)); labels.push({ at: data.mark, text: 'target', className: 'ws3-then' }); }
    const subj = camSubject();
    if (subj) putWorld(p, labels, toWorld(subj, data.space || 'world'), C.v, 11, subj[3] === 0 ? 'd' : 'p', 'ws3-v');
    if (answer) {
      const space = data.answer || 'world';
      if (subj && M.m) putWorld(p, labels, toWorld(apply4(M.m, subj), space), C.target, 13, 'target', 'ws3-target');
      if (answer.point) putWorld(p, labels, toWorld(answer.point, space), C.answer, 10, 'yours', 'ws3-answer');
      if (answer.camera) {
        camAxes(p, answer.camera.eye, ...answer.camera.axes, 1, 0.36 * camScale());
        labels.push({ at: answer.camera.eye, text: 'your camera', className: 'ws3-answer' });
      }
    }
    return labels;
  }
  // the camera a student's view matrix (world -> camera: rows u, v, w, eye = −Rᵀ t) or its inverse (columns) describes
  function answerCamera(rows) {
    const R = rows3(rows), t = tr4(rows);
    if (data.answer === 'view') return { eye: [0, 1, 2].map((i) => -(R[0][i] * t[0] + R[1][i] * t[1] + R[2][i] * t[2])), axes: [R[0], R[1], R[2]] };
    if (data.answer === 'camera_to_world') return { eye: t, axes: [0, 1, 2].map((k) => [R[0][k], R[1][k], R[2][k]]) };
    return null;
  }

  const VIEWS = {
    rotation3d: () => ({ yaw: 32, pitch: 22, dist: M.then ? 7.2 : 5.2, at: [0, 0, 0] }),
    point3d: () => ({ yaw: 32, pitch: 24, dist: reach() * 2.4, at: [0, 0, 0] }),
    rodrigues3d: () => ({ yaw: 35, pitch: 20, dist: Math.max(5, norm(data.mark || [0, 1, 0]) * 3), at: [0, 0, 0] }),
    slerp3d: () => ({ yaw: 32, pitch: 28, dist: 5.4, at: [0, 0, 0] }),
    skeleton3d: () => ({ yaw: 20, pitch: 10, dist: 26, at: [-1.5, 8, 0] }),
    projection3d: () => ({ yaw: 58, pitch: 18, dist: projReach() * 2.6, at: [0, 0, (data.plane || 0) / 2] }),
    // from the camera's side (yaw 65° round from behind it), so the frustum is seen open, not end on
    camera3d: () => { const r = camReach(); return { yaw: cam ? Math.atan2(cam.w[0], cam.w[2]) * 180 / Math.PI + 65 : 35, pitch: 25, dist: r.r * 2.4, at: r.c }; },
  };
  const DRAW = { rotation3d: drawRotation, point3d: drawPoint, rodrigues3d: drawRodrigues, slerp3d: drawSlerp, skeleton3d: drawSkeleton, projection3d: drawProjection, camera3d: drawCamera };
  const CAPTIONS = {
    rotation3d: () => `The letter F turned by the step's rotation (orange)${M.start ? ', from the grey orientation before it' : ''}${M.then ? '; beside it, teal, the other order' : ''}; purple: its axis.`,
    point3d: () => `The frame moved by M (its x, y, z axes in red, green, blue) and the ${pointFrom().length > 3 && pointFrom()[3] === 0 ? 'direction d' : 'point p'} (dark).`,
    rodrigues3d: () => `The axis k (purple), v (dark) and the circle its tip turns on about k${M.target ? '; the step asks for one term of the formula, shown acting on v' : ''}.`,
    slerp3d: () => `The orientations a (grey) and b (teal) and the slerp path of the body x axis (purple) between them.`,
    skeleton3d: () => `The skeleton in the step's pose; in colour the part the step is about${skeleton && skeleton.part ? ` (${skeleton.part.part.replace('_', ' ')})` : ''} with its frame.`,
    projection3d: () => `${data.eye ? `The eye at ${pt(data.eye)}` : 'An eye at infinity (orthographic: the projectors are parallel to z)'}, the image plane z = ${formatNumber(data.plane, { decimals: 2 })} (purple), the ${projSubject()[3] === 0 ? 'direction d' : 'point p'} (dark) and its projector (grey).`,
    camera3d: () => `The camera at the eye with its axes u, v, w (red, green, blue), its view volume from the near rectangle to the far one (purple; far drawn nearer when it is far away)${data.mark ? ', the target (teal)' : ''}${camSubject() ? `, and the step's ${camSubject()[3] === 0 ? 'direction (from the eye)' : 'point'} (dark)` : ''}.`,
  };
  const legend = () => (answer ? ' After Check: orange is the target, blue your answer.' : '');

  function draw() {
    const v = (VIEWS[kind] || VIEWS.rotation3d)();
    const g = plot.gl;
    if (!g) return;
    const aspect = plot.canvas.clientWidth / Math.max(1, plot.canvas.clientHeight);
    g.setTarget(...v.at);
    g.setView(v.yaw, v.pitch, aspect < 1.2 ? v.dist * (1.25 / Math.max(0.5, aspect)) : v.dist, 40, false);
    g.setBackground(1, 1, 1);
    plot.draw((p) => (DRAW[kind] || (() => []))(p));
    caption.textContent = ((CAPTIONS[kind] || (() => ''))()) + legend();
    plot.canvas.setAttribute('aria-label', caption.textContent + (diff.hidden ? '' : ` ${diff.textContent}`));
  }
  if (!DRAW[kind]) caption.textContent = `(The figure “${kind}” is not a 3D step figure.)`;
  else draw();

  // ---- the student's answer -----------------------------------------------------------------------------
  function say(text, state) { diff.textContent = text; diff.hidden = !text; diffState = state; root.dataset.answer = state; }
  function showAnswer(verdict) {
    const value = verdict && verdict.value;
    if (!value || !DRAW[kind]) return;
    answer = null;
    if (kind === 'projection3d' || kind === 'camera3d') { showViewingAnswer(verdict, value); draw(); return; }
    if (Array.isArray(value.point)) {
      answer = { point: value.point.map(Number) };
      const from = pointFrom();
      const tgt = kind === 'skeleton3d' ? affine(apply4(skeleton && skeleton.ok ? skeleton.world : M.m, from))
        : kind === 'rodrigues3d' ? apply3(rows3(M.target || M.m), data.mark || [0, 1, 0]) : affine(apply4(M.m, from));
      const d = norm(sub(affine(answer.point), tgt));
      say(d < STEP_FIGURE3D_LIMITS.MATCH_DIST ? `Your point ${pt(affine(answer.point))} (blue) is the target (orange).`
        : `Your point ${pt(affine(answer.point))} (blue) is ${formatNumber(d, { decimals: 3 })} away from the target (orange).`, d < STEP_FIGURE3D_LIMITS.MATCH_DIST ? 'match' : 'differs');
    } else {
      const r = answerRotation(core3d, value, target);
      if (!r) return;
      if (r.error) { say(`Your answer cannot be drawn as a rotation: ${r.error}`, 'differs'); draw(); return; }
      answer = { rows: r.rows, rows4: Array.isArray(value.matrix) && value.matrix.length === 4 ? value.matrix : null };
      const goal = kind === 'slerp3d' ? slerpTarget() : kind === 'skeleton3d' ? null : rows3(M.target || M.m);
      say(compare(r.rows, goal), diffState);
    }
    draw();
  }
  // projection3d / camera3d: a point is compared with the target where the step's answer lives; a matrix by the
  // core's verdict (a projective matrix is right up to a factor) and its largest entry difference from m.
  function showViewingAnswer(verdict, value) {
    const right = verdict.status === 'correct';
    if (Array.isArray(value.point)) {
      answer = { point: value.point.map(Number) };
      const subj = kind === 'camera3d' ? camSubject() : projSubject();
      const tgt = subj && M.m ? apply4(M.m, subj) : null;
      const dirAnswer = answer.point.length > 3 && answer.point[3] === 0;
      const a = dirAnswer ? answer.point.slice(0, 3) : affine(answer.point);
      const t = !tgt ? null : dirAnswer ? tgt.slice(0, 3) : Math.abs(tgt[3]) < 1e-12 ? null : affine(tgt);
      const d = t ? (dirAnswer ? 180 / Math.PI * Math.acos(Math.max(-1, Math.min(1, dot(a, t) / Math.max(1e-12, norm(a) * norm(t))))) : norm(sub(a, t))) : NaN;
      if (right || (Number.isFinite(d) && d < (dirAnswer ? STEP_FIGURE3D_LIMITS.MATCH_DEG : STEP_FIGURE3D_LIMITS.MATCH_DIST))) say(`Your ${dirAnswer ? 'direction' : 'point'} ${pt(a)} (blue) is the target (orange).`, 'match');
      else if (Number.isFinite(d)) say(dirAnswer ? `Your direction ${pt(a)} (blue) is ${deg(d)} away from the target's (orange).` : `Your point ${pt(a)} (blue) is ${formatNumber(d, { decimals: 3 })} away from the target (orange).`, 'differs');
      else say(`Your point ${pt(a)} is drawn in blue.`, 'differs');
      return;
    }
    if (Array.isArray(value.matrix) && value.matrix.length === 4) {
      answer = { matrix: value.matrix };
      if (kind === 'camera3d') { const c = answerCamera(value.matrix); if (c) answer.camera = c; }
      const goal = M.m || null;
      const e = goal ? Math.max(...goal.flatMap((r, i) => r.map((x, j) => Math.abs(x - value.matrix[i][j])))) : NaN;
      if (right) say(kind === 'camera3d' && answer.camera ? 'Your matrix is the camera’s (blue axes on the eye).' : 'Your matrix is right: it sends p where the target goes.', 'match');
      else say(`${kind === 'camera3d' && answer.camera ? 'Your matrix describes the blue camera. ' : kind === 'projection3d' ? 'Your matrix sends p to the blue point. ' : ''}${Number.isFinite(e) ? `Its entries differ from the target's by up to ${formatNumber(e, { decimals: 3 })}.` : ''}`.trim(), 'differs');
    }
  }

  // How far the student's rotation (or matrix) is from the target: the angle between them when both are
  // rotations (the core's quaternion angle), else the largest entry difference.
  function compare(rows, goal) {
    const targetRows = goal || (kind === 'skeleton3d' && skeleton && skeleton.ok ? rows3(skeleton.world) : null);
    const ref = kind === 'skeleton3d' && skeleton && skeleton.ok ? (M.start ? mul4(M.start, as4(answer.rows4 || rows)) : as4(answer.rows4 || rows)) : null;
    if (kind === 'skeleton3d' && ref && skeleton.ok) {
      const W = skeleton.world;
      const e = Math.max(...W.flatMap((r, i) => r.map((x, j) => Math.abs(x - ref[i][j]))));
      diffState = e < STEP_FIGURE3D_LIMITS.MATCH_DIST ? 'match' : 'differs';
      return e < STEP_FIGURE3D_LIMITS.MATCH_DIST ? 'Your matrix (blue) puts the part where the target (orange) is.'
        : `Your matrix (blue) puts the part elsewhere: its entries differ from the target's (orange) by up to ${formatNumber(e, { decimals: 3 })}.`;
    }
    if (!targetRows) return '';
    if (kind === 'rodrigues3d') {   // a term of the formula need not be a rotation: compare what it does to v
      const v = data.mark || [0, 1, 0];
      const e = Math.max(...rows.flatMap((r, i) => r.map((x, j) => Math.abs(x - targetRows[i][j]))));
      diffState = e < STEP_FIGURE3D_LIMITS.MATCH_DIST ? 'match' : 'differs';
      return diffState === 'match' ? 'Your matrix takes v where the target does (the blue and orange arrows agree).'
        : `Your matrix takes v to ${pt(apply3(rows, v))} (blue), the target to ${pt(apply3(targetRows, v))} (orange).`;
    }
    const a = rot.fromMatrix(core3d, rows), b = rot.fromMatrix(core3d, targetRows);
    if (a.ok && b.ok) {
      const s = rot.slerp(core3d, a.quaternion, b.quaternion, 0);
      const ang = s.ok ? s.angleBetween : 0;
      diffState = ang < STEP_FIGURE3D_LIMITS.MATCH_DEG ? 'match' : 'differs';
      return diffState === 'match' ? 'Your answer (blue) is the target orientation (orange).'
        : `Your answer (blue) is the target (orange) turned by a further ${deg(ang)}.`;
    }
    const e = Math.max(...rows.flatMap((r, i) => r.map((x, j) => Math.abs(x - targetRows[i][j]))));
    diffState = e < STEP_FIGURE3D_LIMITS.MATCH_DIST ? 'match' : 'differs';
    if (diffState === 'match') return 'Your matrix (blue) is the target (orange).';
    return `Your matrix (blue) differs from the target (orange) by up to ${formatNumber(e, { decimals: 3 })} in an entry.`;
  }

  return {
    unmount() { plot.destroy(); root.remove(); },
    showAnswer,
    // the student edited the answer after Check: the drawn answer goes, `note` says why (data-answer = "stale")
    clearAnswer(note = '') { if (!answer && !diffState) return; answer = null; say(note, note ? 'stale' : ''); draw(); },
    // the figure as pictures for the print view: drawn and copied in the same task (WebGL keeps no buffer)
    snapshot() {
      if (!plot.gl || !plot.redraw()) return [];
      try { return [plot.canvas.toDataURL('image/png')]; } catch (e) { return []; }
    },
    state: () => ({ ok: true, figure: kind, answer: diffState, frames: Number(plot.element.dataset.frames || 0) }),
  };
}

// The CS184 skeleton of the Hierarchy figure in a pose (the core runs its program: fig3dHierarchy), and the
// part the step is about: the draw whose matrix is start·m (world).
async function loadSkeleton(core3d, pose, M) {
  const hi = await import('./hierarchy.js');
  const presets = JSON.parse(core3d.fig3dHierarchyPresets());
  const full = Object.assign({}, presets.skeleton.pose, pose);
  const run = JSON.parse(core3d.fig3dHierarchy(presets.skeleton.program, JSON.stringify(full), ''));
  if (run.error !== undefined) return { ok: false, error: run.error };
  const world = M.start ? mul4(M.start, M.m) : M.m;
  let part = null, best = Infinity;
  for (const d of run.draws) {
    const e = Math.max(...d.matrix.flatMap((r, i) => r.map((x, j) => Math.abs(x - world[i][j]))));
    if (e < best) { best = e; part = d; }
  }
  return { ok: true, draws: run.draws, part: best < 1e-6 ? part : null, world, shapes: hi.SHAPES, colors: hi.COLORS, partModel: hi.partModel };
}
