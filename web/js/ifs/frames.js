// frames.js — the geometry of the 2D lab's overlay, with no DOM: every map fᵢ is drawn as the image of a
// reference box B (the unit square, or the attractor's bounding box when the unit square is small in the
// picture, as the IFS Construction Kit draws its frames), the drags that edit a map through its frame,
// and where the handles go on screen so that they are large enough to hit and never sit on another map's.
//
//   A frame is { o, u, v }: o = f(B's lower-left corner), u = f(lower-right) − o, v = f(upper-left) − o.
//   frameOf(m, box) / mapOf(fr, box, m)   map <-> frame (inverse of each other while B has an area)
//   corners(m, box)                      [f(x0,y0), f(x1,y0), f(x1,y1), f(x0,y1)]
//   dragMap(kind, m0, p0, p1, box)        the map after a drag of a handle from world point p0 to p1
//   rotateMap(m0, t, box), scaleMap(m0, s, box)   about the frame's centre (keyboard)
//   attractorBox(points)                 the bounding box of flat [x, y, x, y, …] points, or null
//   fixedPoint(m)                        the point a contracting map keeps fixed (in the attractor), or null
//   chooseBox(choice, bbox)              { box, kind: 'unit' | 'attractor' } for 'auto' | 'unit' | 'attractor'
//   layoutHandles(frames, opts)          screen positions of every map's handles and label (see below)
import { HANDLE_HIT_PX, HANDLE_GAP_PX, HANDLE_INSET_PX, KNOB_OUT_PX, LABEL_CLEAR_PX, LAYOUT_ROUNDS,
  AUTO_BOX_MIN_SHARE, BOX_MAX_COORD } from './constants.js';

export const UNIT_BOX = Object.freeze({ xmin: 0, xmax: 1, ymin: 0, ymax: 1 });
const add = (p, q) => [p[0] + q[0], p[1] + q[1]];
const sub = (p, q) => [p[0] - q[0], p[1] - q[1]];
const mul = (p, s) => [p[0] * s, p[1] * s];
const apply = (m, x, y) => [m.a * x + m.b * y + m.e, m.c * x + m.d * y + m.f];

export function frameOf(m, box = UNIT_BOX) {
  const o = apply(m, box.xmin, box.ymin);
  return { o, u: sub(apply(m, box.xmax, box.ymin), o), v: sub(apply(m, box.xmin, box.ymax), o) };
}

export function mapOf(fr, box = UNIT_BOX, m0 = {}) {
  const w = box.xmax - box.xmin, h = box.ymax - box.ymin;
  const a = fr.u[0] / w, c = fr.u[1] / w, b = fr.v[0] / h, d = fr.v[1] / h;
  return { ...m0, a, b, c, d, e: fr.o[0] - a * box.xmin - b * box.ymin, f: fr.o[1] - c * box.xmin - d * box.ymin };
}

export function corners(m, box = UNIT_BOX) {
  return [apply(m, box.xmin, box.ymin), apply(m, box.xmax, box.ymin), apply(m, box.xmax, box.ymax), apply(m, box.xmin, box.ymax)];
}

const centreOf = (fr) => add(fr.o, mul(add(fr.u, fr.v), 0.5));
const rot = (p, cs, sn) => [cs * p[0] - sn * p[1], sn * p[0] + cs * p[1]];

// The map after a drag of `kind` from world point p0 to p1, starting from map m0:
//   move    the frame moves (e, f)            c10   f(x1,y0) follows: the first edge u (a, c)
//   c01     f(x0,y1) follows: the edge v (b, d)   c11   uniform scale about f(x0,y0), along the diagonal
//   rotate  about the frame's centre, by the angle the pointer turned
export function dragMap(kind, m0, p0, p1, box = UNIT_BOX) {
  const d = sub(p1, p0);
  const fr = frameOf(m0, box);
  if (kind === 'move') return { ...m0, e: m0.e + d[0], f: m0.f + d[1] };
  if (kind === 'c10') return mapOf({ ...fr, u: add(fr.u, d) }, box, m0);
  if (kind === 'c01') return mapOf({ ...fr, v: add(fr.v, d) }, box, m0);
  if (kind === 'c11') {
    const diag = add(fr.u, fr.v);
    const len2 = diag[0] * diag[0] + diag[1] * diag[1];
    if (len2 < 1e-18) return { ...m0 };
    const s = Math.max(0.02, Math.min(50, ((diag[0] + d[0]) * diag[0] + (diag[1] + d[1]) * diag[1]) / len2));
    return mapOf({ o: fr.o, u: mul(fr.u, s), v: mul(fr.v, s) }, box, m0);
  }
  if (kind === 'rotate') {
    const c = centreOf(fr);
    const t = Math.atan2(p1[1] - c[1], p1[0] - c[0]) - Math.atan2(p0[1] - c[1], p0[0] - c[0]);
    return rotateMap(m0, t, box);
  }
  return { ...m0 };
}

// Rotate a map's frame by t radians about its centre.
export function rotateMap(m0, t, box = UNIT_BOX) {
  const fr = frameOf(m0, box);
  const c = centreOf(fr);
  const cs = Math.cos(t), sn = Math.sin(t);
  const u = rot(fr.u, cs, sn), v = rot(fr.v, cs, sn);
  return mapOf({ o: sub(c, mul(add(u, v), 0.5)), u, v }, box, m0);
}

// Scale a map's frame by s about its centre.
export function scaleMap(m0, s, box = UNIT_BOX) {
  const fr = frameOf(m0, box);
  const c = centreOf(fr);
  const u = mul(fr.u, s), v = mul(fr.v, s);
  return mapOf({ o: sub(c, mul(add(u, v), 0.5)), u, v }, box, m0);
}

// The bounding box of flat points (non-finite ones and ones beyond BOX_MAX_COORD are left out: a point
// that runs away), or null when fewer than nine in ten are usable (no bounded attractor to frame). A box
// with no width or height (a line) is widened to a twentieth of its other side, so that it has an area;
// the box is rounded outwards to round numbers (within a thousandth of the rounding step).
export function attractorBox(points) {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity, n = 0;
  for (let i = 0; i + 1 < points.length; i += 2) {
    const x = points[i], y = points[i + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y) || Math.abs(x) > BOX_MAX_COORD || Math.abs(y) > BOX_MAX_COORD) continue;
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    n += 1;
  }
  if (n === 0 || n < 0.9 * (points.length / 2)) return null;
  const side = Math.max(x1 - x0, y1 - y0, 1e-9) / 20;
  if (x1 - x0 < side) { const m = (x0 + x1) / 2; x0 = m - side / 2; x1 = m + side / 2; }
  if (y1 - y0 < side) { const m = (y0 + y1) / 2; y0 = m - side / 2; y1 = m + side / 2; }
  // outwards to round numbers (a tenth of the larger side's power of ten): a box a student can read
  const step = 10 ** (Math.floor(Math.log10(Math.max(x1 - x0, y1 - y0))) - 1);
  const down = (x) => Math.floor(x / step + 1e-3) * step, up = (x) => Math.ceil(x / step - 1e-3) * step;
  const r = (x) => Number(x.toPrecision(12));
  return { xmin: r(down(x0)), xmax: r(up(x1)), ymin: r(down(y0)), ymax: r(up(y1)) };
}

// The fixed point of a map that contracts in the max norm (|a| + |b| < 1 and |c| + |d| < 1): a point of
// the attractor that the chaos game seldom reaches (the fern's stem foot at (0, 0)), or null.
export function fixedPoint(m) {
  if (!(Math.abs(m.a) + Math.abs(m.b) < 1 && Math.abs(m.c) + Math.abs(m.d) < 1)) return null;
  const det = (1 - m.a) * (1 - m.d) - m.b * m.c;
  return [((1 - m.d) * m.e + m.b * m.f) / det, (m.c * m.e + (1 - m.a) * m.f) / det];
}

// The reference box for the frames. 'unit': the unit square; 'attractor': the attractor's bounding box
// (the unit square when there is none); 'auto': the unit square while it is a fair frame of the attractor
// — it holds at least AUTO_BOX_MIN_SHARE of the attractor's box and the attractor's box at least that
// share of it (the Sierpinski triangle, the dragon) — else the attractor's box (the fern: the unit square
// is a sliver at its stem, and the images of it pile up there).
export function chooseBox(choice, bbox) {
  if (choice === 'unit' || !bbox) return { box: UNIT_BOX, kind: 'unit' };
  if (choice === 'attractor') return { box: bbox, kind: 'attractor' };
  const ix = Math.max(0, Math.min(1, bbox.xmax) - Math.max(0, bbox.xmin));
  const iy = Math.max(0, Math.min(1, bbox.ymax) - Math.max(0, bbox.ymin));
  const inter = ix * iy;
  const area = (bbox.xmax - bbox.xmin) * (bbox.ymax - bbox.ymin);
  const fair = inter >= AUTO_BOX_MIN_SHARE * area && inter >= AUTO_BOX_MIN_SHARE;
  return fair ? { box: UNIT_BOX, kind: 'unit' } : { box: bbox, kind: 'attractor' };
}

// Where the handles go, in screen pixels. frames[i] = { P: [p00, p10, p11, p01] } (the frame's corners on
// screen). opts = { width, height, focus (index or -1), pinned }. Returns, per map,
//   { c10, c01, c11, rot, label, knobFrom, knobEdge, ideal }   each [x, y]; knobFrom: the edge middle the
//   knob hangs from (knobEdge: 0 top, 1 right, 2 bottom, 3 left); ideal: the handles before they were pushed apart.
// pinned = { c10: [dx, dy], …, knobEdge }: the focused map's handles that far from their ideal places and its
// knob on that edge (a handle grabbed by the pointer stays under it for the whole drag).
// Each corner handle starts just inside its own frame (so the handles of two frames that share a corner
// start apart), the rotate knob beyond the edge whose outside is farthest from every other frame, then
// handles closer than HANDLE_HIT_PX + HANDLE_GAP_PX are pushed apart (and off every map's number) for
// LAYOUT_ROUNDS rounds at most. The focused map's handles do not move: they stay on their corners.
export function layoutHandles(frames, { width, height, focus = -1, pinned = null }) {
  const R = HANDLE_HIT_PX / 2;
  const sep = HANDLE_HIT_PX + HANDLE_GAP_PX;
  const clampX = (x) => Math.max(R, Math.min(width - R, x));
  const clampY = (y) => Math.max(R, Math.min(height - R, y));
  const out = frames.map((fr) => {
    const [p00, p10, p11, p01] = fr.P;
    const c = mul(add(add(p00, p10), add(p11, p01)), 0.25);
    const inset = (p) => {
      const dv = sub(c, p), len = Math.hypot(dv[0], dv[1]);
      return len < 1e-6 ? p : add(p, mul(dv, Math.min(HANDLE_INSET_PX, 0.3 * len) / len));
    };
    return { c10: inset(p10), c01: inset(p01), c11: inset(p11), rot: null, label: c, knobFrom: null, centre: c };
  });
  // the knob: beyond the middle of an edge (top, right, bottom, left), the one whose outside is clearest
  const edges = (P) => [[P[3], P[2]], [P[1], P[2]], [P[0], P[1]], [P[3], P[0]]];
  const segDist = (p, a, b) => {
    const ab = sub(b, a), l2 = ab[0] * ab[0] + ab[1] * ab[1];
    const t = l2 < 1e-12 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2));
    return Math.hypot(p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1]);
  };
  frames.forEach((fr, i) => {
    const c = out[i].centre;
    let best = null;
    edges(fr.P).forEach(([a, b], k) => {
      const mid = mul(add(a, b), 0.5);
      let n = sub(mid, c), len = Math.hypot(n[0], n[1]);
      if (len < 1e-6) {                         // a frame squashed to a line or a point: perpendicular, or up
        const e = sub(b, a), el = Math.hypot(e[0], e[1]);
        n = el < 1e-6 ? [0, -1] : [e[1] / el, -e[0] / el];
        if (k >= 2) n = mul(n, -1);
        len = 1;
      }
      const p = add(mid, mul(n, KNOB_OUT_PX / len));
      let clear = Math.min(p[0], width - p[0], p[1], height - p[1]) - R;   // inside the picture
      clear = clear < 0 ? clear * 4 : Math.min(clear, sep);
      frames.forEach((g, j) => {
        if (j === i) return;
        for (const [s0, s1] of edges(g.P)) clear = Math.min(clear, segDist(p, s0, s1));
        for (const q of [out[j].c10, out[j].c01, out[j].c11]) clear = Math.min(clear, Math.hypot(p[0] - q[0], p[1] - q[1]) - R);
      });
      let score = clear + (k === 0 ? 4 : 0);  // the top edge when it is about as clear
      if (i === focus && pinned && pinned.knobEdge === k) score = Infinity;   // the knob being dragged keeps its edge
      if (!best || score > best.score) best = { score, p, mid, k };
    });
    out[i].rot = best.p;
    out[i].knobFrom = best.mid;
    out[i].knobEdge = best.k;
  });
  out.forEach((o, i) => {
    o.ideal = { c10: [...o.c10], c01: [...o.c01], c11: [...o.c11], rot: [...o.rot] };
    if (i === focus && pinned) for (const k of Object.keys(o.ideal)) if (pinned[k]) o[k] = add(o[k], pinned[k]);
  });
  // push apart: every handle from every other handle, and from every map's number (a number moves a little
  // too, and all the way off a handle of the focused map, which does not move)
  const pts = [];
  out.forEach((o, i) => {
    for (const k of ['c10', 'c01', 'c11', 'rot']) { o[k] = [clampX(o[k][0]), clampY(o[k][1])]; pts.push({ i, p: o[k], fixed: i === focus, label: false }); }
  });
  out.forEach((o, i) => { o.label = [o.label[0], o.label[1]]; pts.push({ i, p: o.label, fixed: false, label: true }); });
  const put = (p, x, y) => { p[0] = clampX(x); p[1] = clampY(y); };
  const clearLabel = R + LABEL_CLEAR_PX;
  for (let round = 0; round < LAYOUT_ROUNDS; round++) {
    let moved = false;
    for (let s = 0; s < pts.length; s++) {
      const A = pts[s], pa = A.p;
      for (let t = s + 1; t < pts.length; t++) {
        const B = pts[t], pb = B.p;
        if ((A.fixed && B.fixed) || (A.label && B.label)) continue;
        const need = A.label || B.label ? clearLabel : sep;
        let dx = pb[0] - pa[0], dy = pb[1] - pa[1];
        const dist = Math.hypot(dx, dy);
        if (dist >= need) continue;
        if (dist < 1e-6) {                      // on the same spot: apart along the line between the frames
          dx = out[B.i].centre[0] - out[A.i].centre[0]; dy = out[B.i].centre[1] - out[A.i].centre[1];
          if (Math.hypot(dx, dy) < 1e-6) { dx = Math.cos(t); dy = Math.sin(t); }
        }
        const len = Math.hypot(dx, dy), ux = dx / len, uy = dy / len;
        const push = need - dist + 0.5;
        let wa = 0.5;
        if (A.fixed) wa = 0; else if (B.fixed) wa = 1; else if (A.label) wa = 0.2; else if (B.label) wa = 0.8;
        const wb = 1 - wa;
        put(pa, pa[0] - ux * push * wa, pa[1] - uy * push * wa);
        put(pb, pb[0] + ux * push * wb, pb[1] + uy * push * wb);
        moved = true;
      }
    }
    if (!moved) break;
  }
  return out;
}
