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
//
// After Check, showAnswer(verdict) draws the student's answer as read by the core (verdict.value) in blue
// beside the target in orange, and says how far apart they are (data-answer on the figure: "match" | "differs").
//
// mount(container, { core3d, step, data }) -> { unmount(), showAnswer(verdict), clearAnswer(), state() }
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
    return { unmount() { root.remove(); }, showAnswer() {}, clearAnswer() {}, state: () => ({ ok: false }) };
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

  const VIEWS = {
    rotation3d: () => ({ yaw: 32, pitch: 22, dist: M.then ? 7.2 : 5.2, at: [0, 0, 0] }),
    point3d: () => ({ yaw: 32, pitch: 24, dist: reach() * 2.4, at: [0, 0, 0] }),
    rodrigues3d: () => ({ yaw: 35, pitch: 20, dist: Math.max(5, norm(data.mark || [0, 1, 0]) * 3), at: [0, 0, 0] }),
    slerp3d: () => ({ yaw: 32, pitch: 28, dist: 5.4, at: [0, 0, 0] }),
    skeleton3d: () => ({ yaw: 20, pitch: 10, dist: 26, at: [-1.5, 8, 0] }),
  };
  const DRAW = { rotation3d: drawRotation, point3d: drawPoint, rodrigues3d: drawRodrigues, slerp3d: drawSlerp, skeleton3d: drawSkeleton };
  const CAPTIONS = {
    rotation3d: () => `The letter F turned by the step's rotation (orange)${M.start ? ', from the grey orientation before it' : ''}${M.then ? '; beside it, teal, the other order' : ''}; purple: its axis.`,
    point3d: () => `The frame moved by M (its x, y, z axes in red, green, blue) and the ${pointFrom().length > 3 && pointFrom()[3] === 0 ? 'direction d' : 'point p'} (dark).`,
    rodrigues3d: () => `The axis k (purple), v (dark) and the circle its tip turns on about k${M.target ? '; the step asks for one term of the formula, shown acting on v' : ''}.`,
    slerp3d: () => `The orientations a (grey) and b (teal) and the slerp path of the body x axis (purple) between them.`,
    skeleton3d: () => `The skeleton in the step's pose; in colour the part the step is about${skeleton && skeleton.part ? ` (${skeleton.part.part.replace('_', ' ')})` : ''} with its frame.`,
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
    clearAnswer() { if (!answer) return; answer = null; say('', ''); draw(); },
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
