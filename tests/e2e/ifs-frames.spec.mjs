// ifs-frames.spec.mjs — the geometry of the 2D lab's overlay (web/js/ifs/frames.js), run in Node (no DOM,
// no core): maps as images of a reference box, the drags through a frame's handles, the estimate and the
// choice of the reference box, and the layout that keeps every handle's hit area off every other map's.
// The page's side (sizes in the DOM, real pointer drags, the fern's spread) is in ifs-handles.spec.mjs.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { frameOf, mapOf, corners, dragMap, rotateMap, scaleMap, attractorBox, fixedPoint, chooseBox, layoutHandles, UNIT_BOX }
  from '../../web/js/ifs/frames.js';
import { HANDLE_HIT_PX, HANDLE_GAP_PX, HANDLE_INSET_PX, LABEL_CLEAR_PX, HANDLES_ALL_MAPS } from '../../web/js/ifs/constants.js';

const FERN = [
  { a: 0, b: 0, c: 0, d: 0.16, e: 0, f: 0, p: 0.01 }, { a: 0.85, b: 0.04, c: -0.04, d: 0.85, e: 0, f: 1.6, p: 0.85 },
  { a: 0.2, b: -0.26, c: 0.23, d: 0.22, e: 0, f: 1.6, p: 0.07 }, { a: -0.15, b: 0.28, c: 0.26, d: 0.24, e: 0, f: 0.44, p: 0.07 }];
const SIERPINSKI = [{ a: 0.5, b: 0, c: 0, d: 0.5, e: 0, f: 0, p: 1 }, { a: 0.5, b: 0, c: 0, d: 0.5, e: 0.5, f: 0, p: 1 },
  { a: 0.5, b: 0, c: 0, d: 0.5, e: 0.25, f: 0.433013, p: 1 }];
const FERN_BOX = { xmin: -2.2, xmax: 2.7, ymin: 0, ymax: 10 };
const near = (p, q, eps = 1e-9) => Math.hypot(p[0] - q[0], p[1] - q[1]) < eps;

test('a frame and its map are one and the same: mapOf(frameOf(m)) = m for the unit square and a box', () => {
  for (const box of [UNIT_BOX, FERN_BOX]) {
    for (const m of FERN) {
      const back = mapOf(frameOf(m, box), box, m);
      for (const k of ['a', 'b', 'c', 'd', 'e', 'f', 'p']) assert.ok(Math.abs(back[k] - m[k]) < 1e-12, `${k}: ${back[k]} vs ${m[k]}`);
    }
  }
  const fr = frameOf(FERN[1], FERN_BOX);
  assert.ok(near(fr.o, corners(FERN[1], FERN_BOX)[0]) && near(fr.u, [corners(FERN[1], FERN_BOX)[1][0] - fr.o[0], corners(FERN[1], FERN_BOX)[1][1] - fr.o[1]]));
});

test('dragging a corner of a frame moves that corner with the pointer and keeps the others (unit square and a box)', () => {
  const d = [0.3, -0.2];
  for (const box of [UNIT_BOX, FERN_BOX]) {
    const m0 = FERN[2];
    const P0 = corners(m0, box);
    const p0 = [1, 1], p1 = [1 + d[0], 1 + d[1]];
    const moved = (P, k) => near(P[k], [P0[k][0] + d[0], P0[k][1] + d[1]], 1e-9);
    let P = corners(dragMap('c10', m0, p0, p1, box), box);
    assert.ok(moved(P, 1) && near(P[0], P0[0]) && near(P[3], P0[3]), 'c10: f(x1,y0) follows, f(x0,y0) and f(x0,y1) stay');
    P = corners(dragMap('c01', m0, p0, p1, box), box);
    assert.ok(moved(P, 3) && near(P[0], P0[0]) && near(P[1], P0[1]), 'c01: f(x0,y1) follows');
    P = corners(dragMap('move', m0, p0, p1, box), box);
    assert.ok([0, 1, 2, 3].every((k) => moved(P, k)), 'move: every corner follows');
    // c11: a uniform scale about f(x0,y0), the diagonal corner follows the pointer's component along it
    const m = dragMap('c11', m0, p0, p1, box);
    P = corners(m, box);
    assert.ok(near(P[0], P0[0]), 'c11 keeps f(x0,y0)');
    const s = (m.a / m0.a);
    for (const k of ['b', 'c', 'd']) assert.ok(Math.abs(m[k] / m0[k] - s) < 1e-9, `c11 scales ${k} by the same factor`);
    assert.notEqual(s, 1);
  }
  // with the unit square, c10 sets the first column as it always did: (a, c) = f(1,0) + d − (e, f)
  const m0 = SIERPINSKI[1];
  const m = dragMap('c10', m0, [0, 0], [0.1, 0.25]);
  assert.ok(Math.abs(m.a - (m0.a + 0.1)) < 1e-12 && Math.abs(m.c - (m0.c + 0.25)) < 1e-12 && m.b === m0.b && m.d === m0.d && m.e === m0.e);
});

test('rotating and scaling by keyboard turn a frame about its own centre', () => {
  const centre = (m, box) => { const P = corners(m, box); return [(P[0][0] + P[2][0]) / 2, (P[0][1] + P[2][1]) / 2]; };
  for (const box of [UNIT_BOX, FERN_BOX]) {
    const m0 = FERN[3];
    const r = rotateMap(m0, 0.3, box), s = scaleMap(m0, 1.2, box);
    assert.ok(near(centre(r, box), centre(m0, box), 1e-9) && near(centre(s, box), centre(m0, box), 1e-9));
    const f0 = frameOf(m0, box), fr = frameOf(r, box), fs = frameOf(s, box);
    assert.ok(Math.abs(Math.hypot(...fr.u) - Math.hypot(...f0.u)) < 1e-9, 'rotation keeps the edge lengths');
    assert.ok(Math.abs(Math.hypot(...fs.v) / Math.hypot(...f0.v) - 1.2) < 1e-9, 'scale 1.2');
    const turn = Math.atan2(fr.u[1], fr.u[0]) - Math.atan2(f0.u[1], f0.u[0]);
    assert.ok(Math.abs(Math.atan2(Math.sin(turn - 0.3), Math.cos(turn - 0.3))) < 1e-9, 'turned by 0.3 rad');
  }
});

test('the attractor box is rounded outwards, widened when it is a line, and refused when points run away', () => {
  assert.deepEqual(attractorBox([-2.18, 0.001, 2.655, 9.998, 0.5, 5]), { xmin: -2.2, xmax: 2.7, ymin: 0, ymax: 10 });
  const line = attractorBox([0, 0, 0, 1.6, 0, 0.8]);
  assert.ok(line.xmax - line.xmin >= 1.6 / 20 && line.xmin < 0 && line.xmax > 0, JSON.stringify(line));
  assert.equal(attractorBox([0, 0, Infinity, 1, NaN, 2, 1e300, 3]), null, 'most points ran away: no box');
  assert.equal(attractorBox([]), null);
  assert.deepEqual(fixedPoint(FERN[0]), [0, 0], "the fern's stem foot");
  const q = fixedPoint(FERN[1]);
  assert.ok(near([0.85 * q[0] + 0.04 * q[1], -0.04 * q[0] + 0.85 * q[1] + 1.6], q, 1e-9), 'f2 keeps its fixed point');
  assert.equal(fixedPoint({ a: 1.5, b: 0, c: 0, d: 0.5, e: 0, f: 0 }), null, 'no fixed point taken from a map that stretches');
});

test('automatic frames: the unit square for the Sierpinski triangle, the attractor box for the fern; both can be forced', () => {
  assert.equal(chooseBox('auto', { xmin: 0, xmax: 1, ymin: 0, ymax: 0.9 }).kind, 'unit');
  assert.equal(chooseBox('auto', { xmin: -1, xmax: 1, ymin: -0.1, ymax: 1 }).kind, 'unit', 'a dragon-like box around the square');
  assert.equal(chooseBox('auto', FERN_BOX).kind, 'attractor');
  assert.equal(chooseBox('auto', { xmin: 0.4, xmax: 0.5, ymin: 0.4, ymax: 0.5 }).kind, 'attractor', 'a tiny attractor inside the square');
  assert.equal(chooseBox('unit', FERN_BOX).kind, 'unit');
  assert.deepEqual(chooseBox('attractor', FERN_BOX), { box: FERN_BOX, kind: 'attractor' });
  assert.equal(chooseBox('auto', null).kind, 'unit', 'no estimate: the unit square');
});

// The maps' frames on a W×H screen showing the world box `view` (y up).
function screenFrames(maps, box, view, W, H) {
  const sx = (x) => ((x - view.xmin) / (view.xmax - view.xmin)) * W, sy = (y) => ((view.ymax - y) / (view.ymax - view.ymin)) * H;
  return maps.map((m) => ({ P: corners(m, box).map(([x, y]) => [sx(x), sy(y)]) }));
}
function assertApart(L, what) {
  const pts = L.flatMap((o, i) => ['c10', 'c01', 'c11', 'rot'].map((k) => ({ i, k, p: o[k] })));
  let worst = Infinity;
  for (let s = 0; s < pts.length; s++) {
    for (let t = s + 1; t < pts.length; t++) {
      const d = Math.hypot(pts[s].p[0] - pts[t].p[0], pts[s].p[1] - pts[t].p[1]);
      worst = Math.min(worst, d);
      assert.ok(d >= HANDLE_HIT_PX, `${what}: map ${pts[s].i + 1} ${pts[s].k} and map ${pts[t].i + 1} ${pts[t].k} are ${d.toFixed(1)} px apart`);
    }
    for (const o of L) {
      const d = Math.hypot(pts[s].p[0] - o.label[0], pts[s].p[1] - o.label[1]);
      assert.ok(d >= HANDLE_HIT_PX / 2 + LABEL_CLEAR_PX - 1e-6, `${what}: a handle of map ${pts[s].i + 1} covers a number (${d.toFixed(1)} px)`);
    }
  }
  return worst;
}

test('the layout keeps every hit area apart and off the numbers: Sierpinski (shared corners) and the fern', () => {
  for (const [W, H] of [[914, 620], [350, 573]]) {
    const sier = screenFrames(SIERPINSKI, UNIT_BOX, { xmin: -0.05, xmax: 1.05, ymin: -0.05, ymax: 1.05 }, W, H);
    for (const focus of [-1, 0, 2]) {
      const L = layoutHandles(sier, { width: W, height: H, focus });
      assertApart(L, `Sierpinski ${W}×${H} focus ${focus}`);
      if (focus >= 0) {
        // the focused map's corner handles stay at their corners (just inside the frame)
        const P = sier[focus].P;
        for (const [k, c] of [['c10', 1], ['c01', 3], ['c11', 2]]) {
          assert.ok(Math.hypot(L[focus][k][0] - P[c][0], L[focus][k][1] - P[c][1]) <= HANDLE_INSET_PX + 1e-6, `focused ${k} on its corner`);
        }
      }
    }
    // the rotate knob of map 1 is not on map 3's edge (as it was above the shared middle of the square)
    const L = layoutHandles(sier, { width: W, height: H });
    const P3 = sier[2].P;
    const onLeftEdge = Math.abs(L[0].rot[0] - P3[0][0]) < HANDLE_HIT_PX / 2 && L[0].rot[1] < P3[0][1] && L[0].rot[1] > P3[3][1];
    assert.ok(!onLeftEdge, `knob of map 1 at ${L[0].rot} sits on map 3's left edge`);
    const fern = screenFrames(FERN, FERN_BOX, { xmin: -6, xmax: 6.5, ymin: -0.5, ymax: 10.6 }, W, H);
    assertApart(layoutHandles(fern, { width: W, height: H, focus: 1 }), `fern ${W}×${H}`);
    // the unit square frames of the fern (the old overlay): every handle in a knot — the layout still separates them
    const knot = screenFrames(FERN, UNIT_BOX, { xmin: -6, xmax: 6.5, ymin: -0.5, ymax: 10.6 }, W, H);
    assertApart(layoutHandles(knot, { width: W, height: H }), `fern on the unit square ${W}×${H}`);
  }
  assert.ok(HANDLE_HIT_PX >= 24 + 8 && HANDLE_GAP_PX >= 0, 'hit areas larger than the 24 px handles');
});

test('two maps with the same frame get their handles apart; 16 maps (HANDLES_ALL_MAPS) are laid out in a few milliseconds', () => {
  const same = [SIERPINSKI[0], { ...SIERPINSKI[0] }];
  const fr = screenFrames(same, UNIT_BOX, { xmin: -0.1, xmax: 1.1, ymin: -0.1, ymax: 1.1 }, 600, 600);
  assertApart(layoutHandles(fr, { width: 600, height: 600 }), 'identical frames');
  const many = Array.from({ length: HANDLES_ALL_MAPS }, (_, k) => ({ a: 0.2, b: 0, c: 0, d: 0.2, e: (k % 4) / 4, f: Math.floor(k / 4) / 4, p: 1 }));
  const mf = screenFrames(many, UNIT_BOX, { xmin: -0.1, xmax: 1.3, ymin: -0.1, ymax: 1.3 }, 914, 620);
  layoutHandles(mf, { width: 914, height: 620, focus: 3 });   // warm up
  const t0 = performance.now();
  const L = layoutHandles(mf, { width: 914, height: 620, focus: 3 });
  const ms = performance.now() - t0;
  console.log(`layout of ${HANDLES_ALL_MAPS} maps (${4 * HANDLES_ALL_MAPS} handles): ${ms.toFixed(1)} ms`);
  assert.ok(L.every((o) => ['c10', 'c01', 'c11', 'rot', 'label'].every((k) => Number.isFinite(o[k][0]) && Number.isFinite(o[k][1]))));
  assert.ok(L.every((o) => ['c10', 'c01', 'c11', 'rot'].every((k) => o[k][0] >= 0 && o[k][0] <= 914 && o[k][1] >= 0 && o[k][1] <= 620)), 'inside the picture');
  assert.ok(ms < 500, `${ms} ms`);
});

test('a grabbed handle stays where it was grabbed for the whole drag: pinned offsets and the knob keeps its edge', () => {
  const W = 914, H = 620, view = { xmin: -0.05, xmax: 1.05, ymin: -0.05, ymax: 1.05 };
  const before = layoutHandles(screenFrames(SIERPINSKI, UNIT_BOX, view, W, H), { width: W, height: H });
  // map 2's f(0,1) handle was pushed off the corner it shares with map 1; grabbing it pins that offset
  const L = before[1];
  const off = [L.c01[0] - L.ideal.c01[0], L.c01[1] - L.ideal.c01[1]];
  assert.ok(Math.hypot(...off) > 1, 'the shared corner pushed the handle off its place');
  const pinned = { c10: [0, 0], c01: off, c11: [0, 0], rot: [L.rot[0] - L.ideal.rot[0], L.rot[1] - L.ideal.rot[1]], knobEdge: L.knobEdge };
  const same = layoutHandles(screenFrames(SIERPINSKI, UNIT_BOX, view, W, H), { width: W, height: H, focus: 1, pinned });
  assert.ok(near(same[1].c01, L.c01, 1e-6), 'focused with the pinned offset: the handle did not jump');
  // during a rotation the knob stays on the edge it was grabbed on
  const turned = SIERPINSKI.map((m, i) => (i === 1 ? rotateMap(m, 1.2) : m));
  const during = layoutHandles(screenFrames(turned, UNIT_BOX, view, W, H), { width: W, height: H, focus: 1, pinned });
  assert.equal(during[1].knobEdge, L.knobEdge);
  assertApart(during, 'during the drag');
});
