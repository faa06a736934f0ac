// ifs-handles.spec.mjs — the 2D IFS lab's handles as a student meets them (#fig=ifs): at least 24 px with a
// larger hit area, the hit areas of different maps never overlapping (Sierpinski: shared corners; fern:
// the stem), the numbers never covered, the fern drawn as images of its bounding box so the handles spread
// over the picture, a pointer drag on a frame's corner editing the map as the table then says, the
// keyboard on a focused map, and the sliders showing their values. The geometry itself: ifs-frames.spec.mjs.
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';
import { editorValue } from './ifs-util.mjs';

// Every handle's visible size and hit circle, every map number's box, the stage's box (client px).
const measure = (page) => page.evaluate(() => {
  const box = (e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; };
  const shown = (e) => e.closest('.ifs-map-handles') && getComputedStyle(e.closest('.ifs-map-handles')).display !== 'none';
  return {
    visible: [...document.querySelectorAll('#ifs-overlay .ifs-handle')].filter(shown).map((e) => ({ i: e.closest('g[data-i]').dataset.i, ...box(e) })),
    hits: [...document.querySelectorAll('#ifs-overlay .ifs-hit')].filter(shown).map((e) => {
      const b = box(e);
      return { i: e.closest('g[data-i]').dataset.i, k: e.dataset.handle, cx: b.x + b.w / 2, cy: b.y + b.h / 2, r: b.w / 2 };
    }),
    labels: [...document.querySelectorAll('#ifs-overlay .ifs-map-label')].map((e) => ({ n: e.textContent, ...box(e) })),
    stage: box(document.getElementById('ifs-stage')),
    maps: Number(document.getElementById('ifs-overlay').dataset.maps),
  };
});

function checkHandles(m, what) {
  assert.ok(m.hits.length >= 4 * m.maps, `${what}: ${m.hits.length} hit areas for ${m.maps} maps`);
  for (const v of m.visible) assert.ok(v.w >= 24 - 0.01 && v.h >= 24 - 0.01, `${what}: a handle of map ${+v.i + 1} is ${v.w.toFixed(1)}×${v.h.toFixed(1)} px`);
  for (const h of m.hits) assert.ok(2 * h.r >= 32, `${what}: hit area ${(2 * h.r).toFixed(1)} px, larger than the handle`);
  let closest = Infinity;
  for (let s = 0; s < m.hits.length; s++) {
    for (let t = s + 1; t < m.hits.length; t++) {
      const A = m.hits[s], B = m.hits[t];
      const d = Math.hypot(A.cx - B.cx, A.cy - B.cy);
      if (A.i !== B.i) closest = Math.min(closest, d - A.r - B.r);
      assert.ok(d >= A.r + B.r - 0.01, `${what}: hit areas of map ${+A.i + 1} ${A.k} and map ${+B.i + 1} ${B.k} overlap (${d.toFixed(1)} px apart)`);
    }
    // no hit area over a map's number (circle against the number's box)
    const h = m.hits[s];
    for (const L of m.labels) {
      const qx = Math.max(L.x, Math.min(h.cx, L.x + L.w)), qy = Math.max(L.y, Math.min(h.cy, L.y + L.h));
      assert.ok(Math.hypot(h.cx - qx, h.cy - qy) >= h.r - 0.01, `${what}: a handle of map ${+h.i + 1} covers the number ${L.n}`);
    }
    // inside the picture
    assert.ok(h.cx >= m.stage.x && h.cx <= m.stage.x + m.stage.w && h.cy >= m.stage.y && h.cy <= m.stage.y + m.stage.h, `${what}: a handle outside the picture`);
  }
  return closest;
}

for (const [label, viewport] of [['laptop', { width: 1300, height: 1000 }], ['phone', { width: 390, height: 844 }]]) {
  labTest(`handles are at least 24 px, hit areas of different maps never overlap, numbers stay uncovered (Sierpinski, fern, ${label})`, '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
    await page.waitForFunction(() => document.querySelectorAll('#ifs-overlay .ifs-hit').length === 12);
    const sier = await measure(page);
    const g1 = checkHandles(sier, `Sierpinski ${label}`);
    assert.match(await page.locator('.ifs-ref-label').textContent(), /unit square/, 'the Sierpinski triangle keeps the unit square');
    await page.getByLabel('Library entry').selectOption({ label: 'Fern' });
    await page.waitForFunction(() => document.querySelectorAll('#ifs-overlay .ifs-hit').length === 16);
    await page.waitForFunction(() => /attractor's box/.test(document.querySelector('.ifs-ref-label')?.textContent));
    const fern = await measure(page);
    const g2 = checkHandles(fern, `fern ${label}`);
    // the fern's handles spread over the picture (they were all in a 60×100 px knot at the stem)
    const xs = fern.hits.map((h) => h.cx), ys = fern.hits.map((h) => h.cy);
    const spreadX = Math.max(...xs) - Math.min(...xs), spreadY = Math.max(...ys) - Math.min(...ys);
    console.log(`${label}: closest hit areas of different maps ${g1.toFixed(1)} px (Sierpinski), ${g2.toFixed(1)} px (fern); fern handles spread ${spreadX.toFixed(0)}×${spreadY.toFixed(0)} px in a ${fern.stage.w.toFixed(0)}×${fern.stage.h.toFixed(0)} picture`);
    assert.ok(spreadY >= 0.6 * fern.stage.h, `fern handles spread ${spreadY} px of ${fern.stage.h} vertically`);
    assert.ok(spreadX >= Math.min(200, 0.5 * fern.stage.w), `fern handles spread ${spreadX} px horizontally`);
    // the frames' note names the reference box; forcing the unit square draws the old frames (still apart)
    assert.match(await page.locator('#ifs-frames-note').textContent(), /attractor's bounding box \[-2\.\d+, 2\.\d+\] × \[0, 10\]/);
    await page.getByLabel('Each map drawn as the image of').selectOption('unit');
    await page.waitForFunction(() => /unit square/.test(document.querySelector('.ifs-ref-label').textContent));
    checkHandles(await measure(page), `fern on the unit square ${label}`);
    lab.expectNoErrors();
  }, { viewport });
}

labTest('dragging a frame corner of the fern edits the map: the corner follows the pointer and the table says so', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await page.waitForFunction(() => /attractor's box/.test(document.querySelector('.ifs-ref-label')?.textContent));
  const corners = () => page.$eval('.ifs-map[data-i="2"] .ifs-map-body', (p) => p.getAttribute('points').split(' ').map((q) => q.split(',').map(Number)));
  const before = await corners();
  const v0 = {};
  for (const k of ['a', 'b', 'c', 'd']) v0[k] = Number(await editorValue(page, 3, k));
  const hb = await page.locator('.ifs-map-handles[data-i="2"] .ifs-hit[data-handle="c10"]').boundingBox();
  const x = hb.x + hb.width / 2, y = hb.y + hb.height / 2;
  assert.equal(await page.evaluate(([px, py]) => document.elementFromPoint(px, py).closest('g[data-i]').dataset.i, [x, y]), '2', 'the point under the handle is map 3’s');
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 30, y - 24, { steps: 6 });
  await page.waitForTimeout(100);
  const held = await page.locator('.ifs-map-handles[data-i="2"] .ifs-hit[data-handle="c10"]').boundingBox();
  const slip = Math.hypot(held.x + held.width / 2 - x - 30, held.y + held.height / 2 - y + 24);
  assert.ok(slip < 3, `the grabbed handle stayed under the pointer (${slip.toFixed(1)} px off)`);
  await page.mouse.up();
  await page.waitForFunction(() => !document.getElementById('ifs-overlay').classList.contains('dragging'));
  const after = await corners();
  const moved = (k, dx, dy) => Math.hypot(after[k][0] - before[k][0] - dx, after[k][1] - before[k][1] - dy);
  assert.ok(moved(1, 30, -24) < 1.5, `f(x1,y0) followed the pointer: ${before[1]} -> ${after[1]}`);
  assert.ok(moved(0, 0, 0) < 1 && moved(3, 0, 0) < 1, 'f(x0,y0) and f(x0,y1) stayed');
  const v1 = {};
  for (const k of ['a', 'b', 'c', 'd']) v1[k] = Number(await editorValue(page, 3, k));
  assert.equal(v1.b, v0.b, 'b unchanged');
  assert.equal(v1.d, v0.d, 'd unchanged');
  const da = v1.a - v0.a, dc = v1.c - v0.c;
  assert.ok(da > 0.01 && dc > 0.01, `the first column moved right and up: Δa ${da}, Δc ${dc}`);
  assert.ok(Math.abs(dc / da - 24 / 30) < 0.08, `Δc/Δa = ${dc / da}, the pointer's 24/30`);
  assert.ok(await page.getByRole('button', { name: 'Undo' }).isEnabled(), 'one undoable edit');
  lab.expectNoErrors();
});

labTest('keyboard on a focused map still moves, scales and rotates it; its handles come on top and stay on its corners', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  const body = page.locator('.ifs-map[data-i="1"] .ifs-map-body');
  await body.focus();
  assert.equal(await page.$eval('.ifs-handles', (g) => g.lastElementChild.dataset.i), '1', 'the focused map’s handles are drawn last (on top)');
  const hb = await page.locator('.ifs-map-handles[data-i="1"] .ifs-hit[data-handle="c01"]').boundingBox();
  const corner = await page.$eval('.ifs-map[data-i="1"] .ifs-map-body', (p) => p.getAttribute('points').split(' ')[3].split(',').map(Number));
  const svg = await page.locator('#ifs-overlay').boundingBox();
  const off = Math.hypot(hb.x + hb.width / 2 - svg.x - corner[0], hb.y + hb.height / 2 - svg.y - corner[1]);
  assert.ok(off <= 10.5, `the focused map's f(0,1) handle is on its corner (the corner map 1 shares), ${off.toFixed(1)} px off`);
  const e0 = Number(await editorValue(page, 2, 'e'));
  await page.keyboard.press('ArrowRight');
  assert.ok(Number(await editorValue(page, 2, 'e')) > e0, 'ArrowRight moved map 2');
  const a0 = Number(await editorValue(page, 2, 'a'));
  await page.keyboard.press('+');
  assert.ok(Math.abs(Number(await editorValue(page, 2, 'a')) / a0 - 1.05) < 1e-3, '+ scaled by 1.05');
  await page.keyboard.press(']');
  assert.ok(Number(await editorValue(page, 2, 'c')) < -0.01, '] rotated clockwise: c < 0');
  await page.keyboard.press('Control+z');
  assert.equal(Number(await editorValue(page, 2, 'c')), 0, 'Ctrl+Z undid the rotation');
  lab.expectNoErrors();
});

labTest('the points, gamma and brightness sliders show their values and follow the keyboard', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  const out = (id) => page.locator(`#${id}`).textContent();
  assert.equal(await out('ifs-points-out'), '5,000,000');
  assert.equal(await out('ifs-gamma-out'), '2.2');
  assert.equal(await out('ifs-brightness-out'), '1.0');
  await page.getByLabel('Number of points').focus();
  await page.keyboard.press('ArrowLeft');
  assert.equal(await out('ifs-points-out'), '2,000,000');
  assert.equal(await page.getByLabel('Points (type any number)').inputValue(), '2,000,000');
  await page.getByLabel('Gamma').focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await out('ifs-gamma-out'), '2.3');
  await page.getByLabel('Brightness').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  assert.equal(await out('ifs-brightness-out'), '0.8');
  await page.getByLabel('Points (type any number)').fill('1234567');
  await page.getByLabel('Points (type any number)').press('Enter');
  assert.equal(await out('ifs-points-out'), '1,234,567', 'a typed count shows beside the slider too');
  lab.expectNoErrors();
});
