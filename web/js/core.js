// core.js — the page's one door to the 2D core's numbers. The wasm bindings (src/web/bindings_core.cpp)
// return JSON text made by the C++ core (the same JSON `transformlab … --json` prints); this module calls
// them, JSON.parses, and maps the core's snake_case, row-nested JSON to the objects the figures use:
//   a matrix is a flat array of 9 numbers, rows first ([m00, m01, m02, m10, …]; m02 = x translation);
//   every result that can fail has ok, error ('' when ok), column (-1 when none) and code ('' when ok).
// No number here is ever NaN or ±Infinity: the core refuses with a message instead; det() is null when
// |det| is beyond double precision.
// Every function takes the loaded module (`core`, from wasm.js) first.

const flat = (rows) => rows.flat();
const pair = (p) => [p[0], p[1]];

function call(core, name, ...args) {
  const j = JSON.parse(core[name](...args));
  if (j.error !== undefined) return { ok: false, error: j.error, column: j.column, code: j.code, j: null };
  return { ok: true, error: '', column: -1, code: '', j };
}
const failure = ({ error, column, code }) => ({ ok: false, error, column, code });
const text = (M) => JSON.stringify(M);

export function evalTransform(core, src) {
  const r = call(core, 'evalTransformJson', String(src));
  return r.ok ? { ok: true, matrix: flat(r.j.matrix), expression: r.j.expression, error: '', column: -1 } : failure(r);
}

export function evalNumber(core, src) {
  const r = call(core, 'evalNumberJson', String(src));
  return r.ok ? { ok: true, value: r.j.value, error: '', column: -1 } : failure(r);
}

// det M, or null when it is beyond double precision (or M is not 9 finite numbers).
export function det(core, M) {
  const r = call(core, 'detJson', text(M));
  return r.ok ? r.j.det : null;
}

// "first `first`, then `then`" = then·first
export function compose(core, first, then) {
  const r = call(core, 'composeJson', text(first), text(then));
  return r.ok ? { ok: true, matrix: flat(r.j.matrix), error: '', column: -1 } : failure(r);
}

export function invert(core, M) {
  const r = call(core, 'invertJson', text(M));
  return r.ok ? { ok: true, matrix: flat(r.j.matrix), det: det(core, M), error: '', column: -1 } : { ...failure(r), det: det(core, M) };
}

// Image of the homogeneous (x, y, w): { ok, atInfinity, x, y, dx, dy, h: [x', y', w'] }.
export function applyHomogeneous(core, M, x, y, w) {
  const r = call(core, 'applyJson', text(M), x, y, w);
  if (!r.ok) return failure(r);
  const j = r.j;
  const p = j.point ? pair(j.point) : [0, 0], d = j.direction ? pair(j.direction) : [0, 0];
  return { ok: true, atInfinity: j.at_infinity, x: p[0], y: p[1], dx: d[0], dy: d[1], h: j.homogeneous, error: '' };
}
export function applyPoint(core, M, x, y) { return applyHomogeneous(core, M, x, y, 1); }

export function classify(core, M) {
  const r = call(core, 'classifyJson', text(M));
  if (!r.ok) return failure(r);
  const j = r.j;
  return {
    ok: true, kind: j.class, isRigid: j.is_rigid, isSimilarity: j.is_similarity, isAffine: j.is_affine,
    isLinear: j.is_linear, reflection: j.reflection, invertible: j.invertible, preserves: j.preserves,
    summary: j.summary, det: j.det, rcond: j.rcond, rank: j.rank, error: '',
  };
}

// 2x2 results as [a, b, c, d], rows first.
export function decompose(core, M) {
  const r = call(core, 'decomposeJson', text(M));
  if (!r.ok) return failure(r);
  const j = r.j;
  return {
    ok: true, polarQ: flat(j.polar.Q), polarP: flat(j.polar.P), rotationDeg: j.polar.rotation_deg,
    reflection: j.polar.reflection, svdAlphaDeg: j.svd.alpha_deg, sigma1: j.svd.sigma1, sigma2: j.svd.sigma2,
    svdBetaDeg: j.svd.beta_deg, eigenReal: j.eigen.real, eigenvalues: j.eigen.real ? j.eigen.values : [0, 0],
    eigenvectors: j.eigen.real ? j.eigen.vectors : [[1, 0], [0, 1]], thetaDeg: j.rotation_shear.theta_deg,
    scaleX: j.rotation_shear.scale_x, scaleY: j.rotation_shear.scale_y, shear: j.rotation_shear.shear,
    translation: j.translation, error: '',
  };
}

// pairs = [[x, y, u, v] × 3] (affine) or × 4 (projective): (x, y) -> (u, v)
export function solve(core, pairs) {
  const r = call(core, 'solveJson', text(pairs));
  return r.ok ? { ok: true, matrix: flat(r.j.matrix), kind: r.j.kind, error: '', column: -1 } : failure(r);
}
export const solveAffine = solve, solveProjective = solve;
