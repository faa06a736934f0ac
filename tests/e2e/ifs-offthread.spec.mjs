// ifs-offthread.spec.mjs — the 2D IFS lab's heavy pictures run on a worker (IfsImageJob through
// ctx.rasterTask): a large deterministic level, the adaptive algorithm and the PNG export. While one is
// being drawn the page answers, the busy bar offers Cancel, and Cancel keeps the previous picture; a
// small level is still drawn on the page thread (a few milliseconds, no flicker of a busy bar).
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelDiff, pixelStats } from './harness.mjs';
import { waitDone, usePoints } from './ifs-util.mjs';

const status = (page) => page.locator('#ifs-status').textContent();
const thread = (page) => page.evaluate(() => window.ifsLabStats.pictureThread);

labTest('a large level and the adaptive algorithm are drawn on the worker; Cancel keeps the previous picture', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await usePoints(page, 300000);
  await waitDone(page);
  const chaos = await canvasPixels(page, '#ifs-canvas');

  // level 4 of the fern (256 pieces): on the page thread
  await page.getByLabel('Deterministic (apply every map k times)').check();
  await page.waitForFunction(() => /^Level 4: 256 pieces/.test(document.getElementById('ifs-status').textContent));
  assert.equal(await thread(page), 'page');
  const lv4 = await canvasPixels(page, '#ifs-canvas');

  // level 8 (65,536 pieces) by keyboard: on the worker, then adopted into the picture
  await page.getByLabel('Level k').focus();
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /^Level 8: 65,536 pieces/.test(document.getElementById('ifs-status').textContent), null, { timeout: 30000 });
  assert.equal(await thread(page), 'worker');
  const lv8 = await canvasPixels(page, '#ifs-canvas');
  assert.ok(pixelDiff(lv4, lv8) > 0.01, 'level 8 differs from level 4');
  const covered8 = pixelStats(lv8).nonBackground;       // thin pieces: about 1% of the canvas
  assert.ok(covered8 > 0.003, `level 8 is drawn (${covered8})`);

  // the adaptive algorithm at 1 px takes long enough for the busy bar; the page answers meanwhile
  await page.getByLabel('Deterministic until every piece is pixel-sized (adaptive)').check();
  await page.waitForFunction(() => window.ifsBusy.shown, null, { timeout: 10000 });
  assert.match(await page.locator('.ifs-busy-text').textContent(), /Adaptive algorithm: splitting/);
  const t0 = Date.now();
  assert.equal(await page.evaluate(() => 6 * 7), 42);
  assert.ok(Date.now() - t0 < 1000, 'the page thread answers while the picture is drawn');
  await page.getByRole('button', { name: 'Cancel' }).click();
  await page.waitForFunction(() => /Stopped: still showing the previous picture/.test(document.getElementById('ifs-message').textContent));
  assert.ok(!(await page.evaluate(() => window.ifsBusy.shown)), 'the busy bar is gone');
  assert.ok(pixelDiff(lv8, await canvasPixels(page, '#ifs-canvas')) < 0.001, 'the level-8 picture stays after Cancel');

  // asked again, it finishes, on the worker, and matches the chaos game's fern
  await page.getByLabel('Largest piece').selectOption('2');
  await page.waitForFunction(() => /^Adaptive: [\d,]+ images/.test(document.getElementById('ifs-status').textContent), null, { timeout: 30000 });
  assert.equal(await thread(page), 'worker');
  assert.ok(!(await page.evaluate(() => window.ifsBusy.shown)));
  const adaptive = await canvasPixels(page, '#ifs-canvas');
  assert.ok(pixelStats(adaptive).nonBackground > covered8, 'the adaptive picture is drawn, fuller than level 8');
  assert.doesNotMatch(await page.locator('#ifs-message').textContent(), /Stopped/, 'the stale note went away');
  lab.expectNoErrors();
});

labTest('the PNG export of a level runs on the worker, at the size asked', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await page.getByLabel('Deterministic (apply every map k times)').check();
  await page.waitForFunction(() => /^Level 4: 81 pieces/.test(document.getElementById('ifs-status').textContent));
  await page.getByLabel('PNG width').selectOption('2048');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export PNG' }).click()]);
  assert.match(dl.suggestedFilename(), /-2048x\d+\.png$/);
  const buf = await (await dl.createReadStream()).toArray().then((c) => Buffer.concat(c));
  assert.equal(buf.readUInt32BE(16), 2048, 'PNG width');
  assert.ok(!(await page.evaluate(() => window.ifsBusy.shown)));
  lab.expectNoErrors();
});
