// ifs3d.spec.mjs — the 3D IFS view (#fig=ifs3d): cubes render and the Menger level changes the picture
// (level 4 = 160,000 cubes as one mesh of their visible faces; level 3 while the camera moves), points render, the orbit camera answers to drag, wheel and keys.
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelStats, pixelDiff } from './harness.mjs';

const status = (page) => page.locator('#ifs3d-status').textContent();

labTest('Menger sponge as cubes: non-blank, and the level changes the picture', '#fig=ifs3d&entry=menger', async ({ page, lab }) => {
  await page.getByLabel('Cubes (deterministic level k)').check();
  await page.waitForFunction(() => document.getElementById('ifs3d-status').dataset.show === 'cubes');
  await page.waitForTimeout(300);
  // level 3 of the sponge: 2·20³ + 4·8³ = 18,048 visible faces, merged into fewer quads
  const m3 = /level 3: 8,000 cubes as one mesh of ([\d,]+) visible triangles/.exec(await status(page));
  assert.ok(m3, await status(page));
  const t3 = Number(m3[1].replace(/,/g, ''));
  assert.ok(t3 > 0 && t3 < 2 * 18048, `level 3 triangles: ${t3}`);
  const l3 = await canvasPixels(page, '#ifs3d-canvas');
  const s3 = pixelStats(l3);
  assert.ok(s3.nonBackground > 0.1, `cubes cover ${s3.nonBackground} of the canvas`);
  assert.ok(s3.colours > 50, 'lit faces give many shades');
  const level = page.getByLabel('Level k', { exact: true });
  await level.focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /level 4: 160,000 cubes/.test(document.getElementById('ifs3d-status').textContent));
  // the wasm build finds the same 336,384 visible faces as the native unit test, merged into the same
  // 191,328 quads (a 32-bit hash once left 26 shared pairs in place here)
  assert.match(await status(page), /level 4: 160,000 cubes as one mesh of 382,656 visible triangles/);
  await page.waitForTimeout(300);
  const l4 = await canvasPixels(page, '#ifs3d-canvas');
  assert.ok(pixelStats(l4).nonBackground > 0.1);
  const d34 = pixelDiff(l3, l4);
  assert.ok(d34 > 0.02, `level 4 differs from level 3 on ${d34} of the pixels`);
  await page.keyboard.press('Home');
  await page.keyboard.press('Home');
  await page.waitForFunction(() => /level 0: 1 cube as one mesh of 12 visible triangles/.test(document.getElementById('ifs3d-status').textContent));
  await page.waitForTimeout(300);
  assert.ok(pixelDiff(l3, await canvasPixels(page, '#ifs3d-canvas')) > 0.05, 'level 0 (one cube) differs from level 3');
  // orbiting level 4 stays interactive: report the frame rate (not asserted: a benchmark, not a timed test)
  await page.keyboard.press('End');
  await page.waitForFunction(() => /level 4: 160,000/.test(document.getElementById('ifs3d-status').textContent));
  const canvas = await page.locator('#ifs3d-canvas').boundingBox();
  await page.mouse.move(canvas.x + 200, canvas.y + 200);
  await page.mouse.down();
  for (let i = 0; i < 30; i++) await page.mouse.move(canvas.x + 200 + i * 6, canvas.y + 200);
  await page.mouse.up();
  assert.ok((await page.evaluate(() => window.ifs3dStats.coarseFrames)) > 0, 'the coarser mesh was drawn while dragging');
  await page.waitForFunction(() => !/while the camera moves/.test(document.getElementById('ifs3d-status').textContent));
  assert.match(await status(page), /level 4: 160,000 cubes as one mesh/);
  const st = await page.evaluate(() => window.ifs3dStats);
  console.log(`Menger level 4 (160,000 cubes) while orbiting: ${st.fps.toFixed(1)} frames/s, draw call ${st.lastDrawMs.toFixed(1)} ms`);
  lab.expectNoErrors();
});

labTest('tetrahedron as points; the orbit camera answers to drag, wheel and arrow keys', '#fig=ifs3d&entry=tetrahedron', async ({ page, lab }) => {
  await page.waitForFunction(() => Number(document.getElementById('ifs3d-status').dataset.count) > 0);
  await page.waitForTimeout(300);
  assert.match(await status(page), /200,000 points/);
  const a = await canvasPixels(page, '#ifs3d-canvas');
  assert.ok(pixelStats(a).nonBackground > 0.02, 'points visible');
  const box = await page.locator('#ifs3d-canvas').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 6 });
  await page.mouse.up();
  await page.waitForTimeout(200);
  const b = await canvasPixels(page, '#ifs3d-canvas');
  assert.ok(pixelDiff(a, b) > 0.01, 'dragging rotated the view');
  await page.mouse.wheel(0, -400);
  await page.waitForTimeout(200);
  const c = await canvasPixels(page, '#ifs3d-canvas');
  assert.ok(pixelStats(c).nonBackground > pixelStats(b).nonBackground, 'zooming in makes the attractor larger');
  const cam0 = await status(page);
  await page.locator('#ifs3d-canvas').focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('-');
  await page.waitForTimeout(200);
  assert.notEqual(await status(page), cam0, 'keys moved the camera');
  await page.getByRole('button', { name: 'Reset view' }).click();
  await page.getByLabel('Library entry').selectOption({ label: 'Fern3d' });
  await page.waitForFunction(() => /Fern3d/.test(document.getElementById('ifs3d-status').textContent));
  assert.match(page.url(), /entry=fern3d/);
  lab.expectNoErrors();
});

labTest('an unknown 3D entry lists the known ones; a 2D name points to the 2D lab', '#fig=ifs3d&entry=nosuch', async ({ page, lab }) => {
  const text = await page.locator('#ifs3d-message').textContent();
  assert.match(text, /no 3D IFS entry called “nosuch”/);
  for (const n of ['tetrahedron', 'menger', 'fern3d']) assert.match(text, new RegExp(n));
  await lab.gotoHash('#fig=ifs3d&entry=fern');
  await page.waitForFunction(() => /2D entry/.test(document.getElementById('ifs3d-message')?.textContent || ''), null, { timeout: 20000 });
  assert.match(await page.locator('#ifs3d-message').textContent(), /2D entry: open it with #fig=ifs&entry=fern/);
  lab.expectNoErrors();
});
