// ifs3d-view.spec.mjs — what the 3D IFS view shows a student: the Menger sponge's tunnels as points in the
// opening view (seen through: background pixels where the central tunnel is, points where the sponge is
// solid), the whole object inside a phone's portrait canvas, only the chosen mode's controls live, and
// the busy bar saying what the page thread is doing while a big cube mesh goes to WebGL.
import assert from 'node:assert/strict';
import { labTest, canvasPixels } from './harness.mjs';

// World point -> canvas pixel of the last frame (the page's own projection, IfsLab3D.project).
async function toPixel(page, img, p) {
  const q = await page.evaluate((xyz) => window.ifs3dProject(...xyz), p);
  assert.ok(q.x !== null, `(${p}) is in front of the eye`);
  return { x: q.x * img.width, y: q.y * img.height, fx: q.x, fy: q.y };
}
const px = (img, x, y) => { const i = (Math.round(y) * img.width + Math.round(x)) * 4; return img.data.slice(i, i + 3); };
const isBg = (c, bg) => Math.abs(c[0] - bg[0]) + Math.abs(c[1] - bg[1]) + Math.abs(c[2] - bg[2]) <= 6;
// fraction of background pixels in the (2r+1)² window around (x, y)
function bgFraction(img, x, y, r, bg) {
  let n = 0, b = 0;
  for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) { n++; if (isBg(px(img, x + dx, y + dy), bg)) b++; }
  return b / n;
}
const ready = (page) => page.waitForFunction(() => Number(document.getElementById('ifs3d-status')?.dataset.count) > 0, null, { timeout: 30000 });

labTest('Menger as points: the opening view sees through the central tunnel, the solid parts are drawn, depth darkens', '#fig=ifs3d&entry=menger', async ({ page, lab }) => {
  await ready(page);
  await page.waitForTimeout(400);
  const img = await canvasPixels(page, '#ifs3d-canvas');
  const bg = img.data.slice(0, 3);
  // the tunnel along z through the middle of the [0,1]³ sponge, (1/3, 2/3)² × [0, 1], is empty: the
  // eye's rays through the points around its centre leave it at the back face, so there is background
  for (const [x, y, r] of [[0.5, 0.5, 6], [0.47, 0.47, 3], [0.53, 0.53, 3], [0.47, 0.53, 3], [0.53, 0.47, 3]]) {
    const c = await toPixel(page, img, [x, y, 0.5]);
    assert.equal(bgFraction(img, c.x, c.y, r, bg), 1, `the tunnel at (${x}, ${y}, 0.5) is seen through: background around pixel (${c.x.toFixed(0)}, ${c.y.toFixed(0)})`);
  }
  // the front face (z = 1, towards the eye) is solid along the lines x, y = 1/3 and 2/3 away from the hole
  const solid = [[1 / 3, 1 / 6], [2 / 3, 1 / 6], [1 / 3, 5 / 6], [2 / 3, 5 / 6], [1 / 6, 1 / 3], [1 / 6, 2 / 3], [5 / 6, 1 / 3], [5 / 6, 2 / 3]];
  for (const [x, y] of solid) {
    const c = await toPixel(page, img, [x, y, 1]);
    const f = bgFraction(img, c.x, c.y, 2, bg);
    assert.ok(f < 0.2, `the solid face at (${x.toFixed(3)}, ${y.toFixed(3)}, 1) is drawn: ${(f * 100).toFixed(0)} % background`);
  }
  // depth reads: every map's hue has the same value (max of r, g, b) at full brightness, so the value
  // is the depth shading alone. The front face is much brighter than what is drawn deep inside.
  const value = (c) => Math.max(c[0], c[1], c[2]);
  let front = 0, n = 0;
  for (const [x, y] of solid) {
    const c = await toPixel(page, img, [x, y, 1]);
    for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) {
      const v = px(img, c.x + dx, c.y + dy);
      if (!isBg(v, bg)) { front += value(v); n++; }
    }
  }
  front /= n;
  const drawn = [];
  for (let i = 0; i < img.data.length; i += 4) {
    const c = [img.data[i], img.data[i + 1], img.data[i + 2]];
    if (!isBg(c, bg)) drawn.push(value(c));
  }
  drawn.sort((a, b) => a - b);
  const deep = drawn[Math.floor(drawn.length * 0.02)];
  assert.ok(front - deep > 50, `the front face (value ${front.toFixed(0)}) is much brighter than the deepest 2 % of the drawn pixels (${deep})`);
  assert.match(await page.locator('#ifs3d-status').textContent(), /Menger: 1,000,000 points/);
  // Reset view returns to this opening view
  await page.getByRole('button', { name: 'Rotate left' }).click();
  await page.getByRole('button', { name: 'Reset view' }).click();
  await page.waitForTimeout(300);
  const again = await canvasPixels(page, '#ifs3d-canvas');
  const c = await toPixel(page, again, [0.5, 0.5, 0.5]);
  assert.equal(bgFraction(again, c.x, c.y, 4, bg), 1, 'Reset view sees through the tunnel again');
  lab.expectNoErrors();
});

for (const entry of ['menger', 'tetrahedron']) {
  labTest(`phone portrait (390×844): the whole ${entry} fits in the canvas`, `#fig=ifs3d&entry=${entry}`, async ({ page, lab }) => {
    await ready(page);
    await page.waitForTimeout(400);
    const img = await canvasPixels(page, '#ifs3d-canvas');
    assert.ok(img.height > img.width, `a portrait canvas: ${img.width}×${img.height}`);
    const box = entry === 'menger' ? [[0, 0, 0], [1, 1, 1]] : [[-1, -1, -1], [1, 1, 1]];
    for (let k = 0; k < 8; k++) {
      const p = [0, 1, 2].map((d) => box[(k >> d) & 1][d]);
      const q = await toPixel(page, img, p);
      assert.ok(q.fx > 0 && q.fx < 1 && q.fy > 0 && q.fy < 1, `corner (${p}) is inside the canvas: at (${q.fx.toFixed(3)}, ${q.fy.toFixed(3)})`);
    }
    // and nothing is drawn on the canvas' left and right edges
    const bg = img.data.slice(0, 3);
    for (const x of [0, 1, img.width - 2, img.width - 1])
      for (let y = 0; y < img.height; y++) assert.ok(isBg(px(img, x, y), bg), `pixel (${x}, ${y}) on the edge is background`);
    lab.expectNoErrors();
  }, { viewport: { width: 390, height: 844 }, deviceScaleFactor: 1 });
}

labTest('only the chosen mode\'s controls are live: points and point size, or the level', '#fig=ifs3d&entry=tetrahedron', async ({ page, lab }) => {
  await ready(page);
  const points = page.locator('#ifs3d-points');
  const size = page.getByLabel('Point size');
  const level = page.getByLabel('Level k', { exact: true });
  assert.ok(await points.isEnabled() && await size.isEnabled(), 'points mode: points controls enabled');
  assert.ok(await level.isDisabled(), 'points mode: the level is disabled');
  await page.getByLabel('Cubes (deterministic level k)').check();
  await page.waitForFunction(() => document.getElementById('ifs3d-status').dataset.show === 'cubes');
  assert.ok(await points.isDisabled() && await size.isDisabled(), 'cubes mode: points controls disabled');
  assert.ok(await level.isEnabled(), 'cubes mode: the level is enabled');
  await page.getByLabel('Points (chaos game)').check();
  await page.waitForFunction(() => document.getElementById('ifs3d-status').dataset.show === 'points');
  assert.ok(await level.isDisabled() && await points.isEnabled());
  lab.expectNoErrors();
});

labTest('Menger level 4: while the mesh goes to WebGL (the page thread is busy) the bar is up and says so', '#fig=ifs3d&entry=menger', async ({ page, lab }) => {
  await ready(page);
  await page.getByLabel('Cubes (deterministic level k)').check();
  await page.waitForFunction(() => /level 3: 8,000 cubes/.test(document.getElementById('ifs3d-status').textContent));
  // What the bar said in each painted frame is noted as it changes, and when the status first names
  // level 4 (a mutation record: it comes in the task that handed the mesh to WebGL, after the upload).
  await page.evaluate(() => {
    window.__log = { texts: [], level4At: Infinity };
    let painted = '';
    const frame = () => { const t = window.ifsBusy.shown ? document.getElementById('ifs3d-busy-text').textContent : ''; if (t !== painted) { painted = t; window.__log.texts.push({ t: performance.now(), text: t }); } requestAnimationFrame(frame); };
    requestAnimationFrame(frame);
    const status = document.getElementById('ifs3d-status');
    new MutationObserver(() => {
      if (window.__log.level4At === Infinity && /level 4: 160,000 cubes/.test(status.textContent)) window.__log.level4At = performance.now();
    }).observe(status, { childList: true, characterData: true, subtree: true });
  });
  await page.getByLabel('Level k', { exact: true }).focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /level 4: 160,000 cubes as one mesh of 382,656 visible triangles/.test(document.getElementById('ifs3d-status').textContent), null, { timeout: 60000 });
  await page.waitForTimeout(300);
  const log = await page.evaluate(() => window.__log);
  // The upload and first frame hold the page thread (about 1 s on a slow SwiftShader, a few tens of ms
  // on a fast one): the bar saying so was painted before they began, and the mesh went to WebGL after.
  const handing = log.texts.find((x) => /Showing level 4: handing 382,656 triangles to WebGL/.test(x.text));
  assert.ok(handing, `a frame showed the bar saying the mesh goes to WebGL: ${JSON.stringify(log.texts)}`);
  assert.ok(log.level4At < Infinity && log.level4At > handing.t,
    `the mesh was handed to WebGL after that frame was painted: painted at ${handing.t}, level 4 at ${log.level4At}`);
  assert.ok(!(await page.evaluate(() => window.ifsBusy.shown)), 'the bar is gone once level 4 is drawn');
  lab.expectNoErrors();
});

labTest('3D fern as cubes: the frond tip is a narrow tip, not one slab a third of the fern tall', '#fig=ifs3d&entry=fern3d', async ({ page, lab }) => {
  await ready(page);
  await page.getByLabel('Cubes (deterministic level k)').check();
  await page.waitForFunction(() => /level 7: 16,384 cubes/.test(document.getElementById('ifs3d-status').textContent));
  await page.waitForTimeout(400);
  const img = await canvasPixels(page, '#ifs3d-canvas');
  const bg = img.data.slice(0, 3);
  // per row: the width of what is drawn (leftmost to rightmost non-background pixel)
  const widths = [];
  for (let y = 0; y < img.height; y++) {
    let lo = -1, hi = -1;
    for (let x = 0; x < img.width; x++) if (!isBg(px(img, x, y), bg)) { if (lo < 0) lo = x; hi = x; }
    widths.push(lo < 0 ? 0 : hi - lo + 1);
  }
  const top = widths.findIndex((w) => w > 0), bottom = widths.length - 1 - [...widths].reverse().findIndex((w) => w > 0);
  const widest = Math.max(...widths);
  const tip = Math.max(...widths.slice(top, top + Math.round(0.15 * (bottom - top))));
  // the opening view has the frond's tip at the top; the old level 7 drew f₁⁷(box) there, ~⅓ of the fern wide
  assert.ok(tip < 0.2 * widest, `the top 15 % of the fern is ${tip} px wide, the fern ${widest} px`);
  lab.expectNoErrors();
});
