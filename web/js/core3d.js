// core3d.js — the 3D figures' one door to the rotation core (transformlab3d, src/web/3d/bindings_rotation.cpp).
// The bindings return JSON text made by the C++ core (rotation_json: the same JSON `transformlab rotation`
// prints); this module JSON.parses it and maps the snake_case keys, in ONE place, to the objects the
// figures use. A rotation:
//   { ok, matrix: 3 rows of 3, quaternion: [w, x, y, z], axis: [x, y, z], angle (deg), rotationVector,
//     euler: { XYZ: [a, b, c], … all 24 }, lock: { XYZ: { locked, sign, sum }, … }, second: { XYZ: […] … } }
// and every answer that can fail has ok, error ('' when ok), code ('' when ok), column (-1 when none).
// Every function takes the loaded module (`core3d`, from wasm3d.js) first.

function call(core3d, name, ...args) {
  const j = JSON.parse(core3d[name](...args));
  if (j.error !== undefined) return { ok: false, error: j.error, code: j.code, column: j.column, j: null };
  return { ok: true, error: '', code: '', column: -1, j };
}
const failure = ({ error, code, column }) => ({ ok: false, error, code, column });

function rotation(r) {
  if (!r.ok) return failure(r);
  const j = r.j;
  return {
    ok: true, error: '', code: '', column: -1, matrix: j.matrix, quaternion: j.quaternion, axis: j.axis, angle: j.angle,
    rotationVector: j.rotation_vector, euler: j.euler, lock: j.gimbal_lock, second: j.second,
    wasUnit: j.was_unit === undefined ? true : j.was_unit,
  };
}
const text = (v) => JSON.stringify(v);

export const fromMatrix = (core3d, rows) => rotation(call(core3d, 'rotationJson', text(rows)));
export const fromEuler = (core3d, order, [a, b, c]) => rotation(call(core3d, 'eulerToRotationJson', String(order), a, b, c));
export const fromQuaternion = (core3d, [w, x, y, z]) => rotation(call(core3d, 'quaternionToRotationJson', w, x, y, z));
// four numbers typed in `order`: 'wxyz' (scalar first, the project's order) or 'xyzw' (scalar last); the core
// reads them (from_xyzw) — the page never reorders a quaternion itself
export const fromQuaternionInOrder = (core3d, order, [a, b, c, d]) => rotation(call(core3d, 'quaternionInOrderToRotationJson', String(order), a, b, c, d));
// { ok, order, components: the four letters in the typed order, wxyzAt: where w, x, y, z stand in a list typed
// in that order } — so typed[wxyzAt[k]] is component k of (w, x, y, z)
export function quaternionOrder(core3d, order) {
  const r = call(core3d, 'quaternionOrderJson', String(order));
  return r.ok ? { ok: true, error: '', order: r.j.order, components: r.j.components, wxyzAt: r.j.wxyz_at } : failure(r);
}
export const fromAxisAngle = (core3d, [x, y, z], deg) => rotation(call(core3d, 'axisAngleToRotationJson', x, y, z, deg));
export const fromRotationVector = (core3d, [x, y, z]) => rotation(call(core3d, 'rotationVectorToRotationJson', x, y, z));
// R(deg, axis) · rows: the rotation turned about a world axis
export const turn = (core3d, rows, [x, y, z], deg) => rotation(call(core3d, 'turnRotationJson', text(rows), x, y, z, deg));

export function toEuler(core3d, rows, order) {
  const r = call(core3d, 'matrixToEulerJson', text(rows), String(order));
  if (!r.ok) return failure(r);
  const j = r.j;
  return { ok: true, error: '', order: j.order, angles: j.angles, second: j.second, locked: j.gimbal_lock, lockSign: j.lock_sign, lockSum: j.lock_sum };
}

export function slerp(core3d, q0, q1, t, longWay = false) {
  const r = call(core3d, 'slerpJson', text(q0), text(q1), t, Boolean(longWay));
  return r.ok ? { ok: true, error: '', quaternion: r.j.quaternion, matrix: r.j.matrix, angleBetween: r.j.angle_between } : failure(r);
}

export function rodriguesTerms(core3d, deg, [x, y, z]) {
  const r = call(core3d, 'rodriguesTermsJson', deg, x, y, z);
  if (!r.ok) return failure(r);
  const j = r.j;
  return { ok: true, error: '', axis: j.axis, cosTerm: j.cos_term, axisTerm: j.axis_term, crossTerm: j.cross_term, matrix: j.matrix };
}

export const eulerOrders = (core3d) => call(core3d, 'eulerOrdersJson').j.orders;
