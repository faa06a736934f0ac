// ifs-io.spec.mjs — the 2D IFS lab (#fig=ifs), second half (split from ifs.spec.mjs to keep each ctest
// short): import a malformed .ifs file and see the line/column message with the old IFS kept, import good
// files and pasted text, export PNG and .ifs, operate it by keyboard only, bad input (zero probabilities,
// absurd point counts, a non-contractive map) gets messages, tone-mapping controls.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { labTest, canvasPixels, pixelStats, pixelDiff } from './harness.mjs';
import { editorValue, waitDone, usePoints } from './ifs-util.mjs';

labTest('a malformed .ifs file shows line and column, and the previous IFS stays', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await usePoints(page, 300000);
  await waitDone(page);
  const before = await canvasPixels(page, '#ifs-canvas');
  await page.getByLabel('Import .ifs file').setInputFiles({
    name: 'broken.ifs', mimeType: 'text/plain',
    buffer: Buffer.from('good {\n  0.5 0 0 0.5 0 0 0.5\n  0.5 0 0 0.5 0.5 x 0.5\n}\n'),
  });
  const alert = page.locator('#ifs-message');
  await page.waitForFunction(() => /broken\.ifs/.test(document.getElementById('ifs-message').textContent));
  const text = await alert.textContent();
  assert.match(text, /line 3, column 19/);
  assert.match(text, /previous IFS is kept/);
  assert.equal(await page.locator('.ifs-map-body').count(), 4, 'still the fern');
  assert.equal(await editorValue(page, 2, 'a'), '0.85');
  assert.ok(pixelDiff(before, await canvasPixels(page, '#ifs-canvas')) < 0.01, 'picture unchanged');
  // a good file (two entries) by the file picker, then pasted text
  await page.getByLabel('Import .ifs file').setInputFiles({
    name: 'mine.ifs', mimeType: 'text/plain',
    buffer: Buffer.from('; two maps\nhalves { 0.5 0 0 0.5 0 0 0.5\n 0.5 0 0 0.5 0.5 0.5 0.5 }\nother { 0.3 0 0 0.3 0 0 1 }\n'),
  });
  await page.waitForFunction(() => /Imported 2 entries/.test(document.getElementById('ifs-message').textContent));
  assert.equal(await page.locator('.ifs-map-body').count(), 2);
  await page.getByLabel('Or paste .ifs text').fill('pasted { 0.5 0 0 0.5 0 0 1\n0.5 0 0 0.5 1 0 1\n0.5 0 0 0.5 0 1 1 }');
  await page.getByRole('button', { name: 'Load pasted text' }).click();
  await page.waitForFunction(() => /Imported 1 entry/.test(document.getElementById('ifs-message').textContent));
  assert.equal(await page.locator('.ifs-map-body').count(), 3);
  lab.expectNoErrors();
});

labTest('PNG export downloads a valid PNG of the chosen size; .ifs export round-trips', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await usePoints(page, 500000);
  await waitDone(page);
  await page.getByLabel('PNG width').selectOption('512');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export PNG' }).click()]);
  const buf = fs.readFileSync(await dl.path());
  assert.deepEqual([...buf.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
  assert.equal(buf.toString('latin1', 12, 16), 'IHDR');
  assert.equal(buf.readUInt32BE(16), 512, 'width');
  const h = buf.readUInt32BE(20);
  const canvas = await page.$eval('#ifs-canvas', (c) => c.height / c.width);
  assert.ok(Math.abs(h / 512 - canvas) < 0.01, `height ${h} keeps the view's aspect`);
  assert.ok(buf.length > 5000, `a real picture, ${buf.length} bytes`);
  assert.match(dl.suggestedFilename(), /^fern-512x\d+\.png$/);
  const [dl2] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export .ifs' }).click()]);
  const text = fs.readFileSync(await dl2.path(), 'utf8');
  assert.match(text, /^fern\s*\{/m);
  assert.match(text, /0\.85 0\.04 -0\.04 0\.85 0 1\.6 0\.85/);
  lab.expectNoErrors();
});

labTest('keyboard only: move a map with the arrow keys, undo, switch to the deterministic levels', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  const e0 = Number(await editorValue(page, 1, 'e'));
  let found = false;
  for (let i = 0; i < 40 && !found; i++) {
    await page.keyboard.press('Tab');
    found = await page.evaluate(() => document.activeElement?.classList.contains('ifs-map-body'));
  }
  assert.ok(found, 'Tab reaches the first map parallelogram');
  assert.match(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), /Map 1/);
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  const e1 = Number(await editorValue(page, 1, 'e'));
  assert.ok(e1 > e0, `arrow keys moved map 1: ${e0} -> ${e1}`);
  await page.keyboard.press('Control+z');
  const e2 = Number(await editorValue(page, 1, 'e'));
  assert.ok(e2 < e1 && e2 > e0, 'one undo step = one key press');
  // on to the algorithm radio group
  found = false;
  for (let i = 0; i < 40 && !found; i++) {
    await page.keyboard.press('Tab');
    found = await page.evaluate(() => document.activeElement?.name === 'ifs-algo');
  }
  assert.ok(found, 'Tab reaches the algorithm choice');
  await page.keyboard.press('ArrowDown');
  await page.waitForFunction(() => /Level 4: 81 pieces/.test(document.getElementById('ifs-status').textContent));
  const lv4 = await canvasPixels(page, '#ifs-canvas');
  await page.keyboard.press('Tab');
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => /Level 3: 27 pieces/.test(document.getElementById('ifs-status').textContent));
  assert.ok(pixelDiff(lv4, await canvasPixels(page, '#ifs-canvas')) > 0.01, 'level 3 differs from level 4');
  lab.expectNoErrors();
});

labTest('bad input gets messages, never a frozen tab: zero probabilities, absurd point counts, a map that expands', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 500000);
  await waitDone(page);
  const before = await canvasPixels(page, '#ifs-canvas');
  // p = 0 for maps 1 and 2 is still valid (only map 3 is chosen); then map 3 too: the sum is 0
  for (let i = 1; i <= 2; i++) await page.getByLabel(`map ${i} p`, { exact: true }).fill('0');
  await page.waitForFunction(() => document.querySelector('.ifs-used-p')?.textContent === '0.000');
  await waitDone(page);
  const lastGood = await canvasPixels(page, '#ifs-canvas');
  await page.getByLabel('map 3 p', { exact: true }).fill('0');
  const alert = page.locator('#ifs-message');
  await page.waitForFunction(() => /sum to 0/.test(document.getElementById('ifs-message').textContent));
  assert.match(await alert.textContent(), /last valid IFS/);
  assert.equal(pixelDiff(lastGood, await canvasPixels(page, '#ifs-canvas')), 0, 'the last good picture stays');
  for (let i = 1; i <= 3; i++) await page.getByLabel(`map ${i} p`, { exact: true }).fill('1');
  await waitDone(page);
  await page.getByLabel(`map 1 e`, { exact: true }).fill('zz');
  await page.waitForFunction(() => /Map 1, e: “zz” is not a number/.test(document.getElementById('ifs-message').textContent));
  await page.getByLabel(`map 1 e`, { exact: true }).fill('0');
  await page.getByLabel('Points (type any number)').fill('1e15');
  await page.getByLabel('Points (type any number)').press('Enter');
  assert.match(await alert.textContent(), /capped at 1,000,000,000/);
  assert.equal(await page.getByLabel('Points (type any number)').inputValue(), '1,000,000,000');
  // the page keeps answering while a billion points refine in the background
  const t0 = Date.now();
  assert.equal(await page.evaluate(() => 1 + 1), 2);
  assert.ok(Date.now() - t0 < 2000, 'the page still responds');
  await page.getByLabel('Points (type any number)').fill('-5');
  await page.getByLabel('Points (type any number)').press('Enter');
  assert.match(await alert.textContent(), /must be a positive number/);
  await page.getByLabel('Points (type any number)').fill('100000');
  await page.getByLabel('Points (type any number)').press('Enter');
  // map 1 expands (a = d = 1.5): a warning naming it; points that run away are dropped
  await page.getByLabel(`map 1 a`, { exact: true }).fill('1.5');
  await page.getByLabel(`map 1 d`, { exact: true }).fill('1.5');
  await page.waitForFunction(() => /does not contract/.test(document.getElementById('ifs-message').textContent));
  assert.match(await alert.textContent(), /map 1/i);
  assert.ok(await page.locator('.ifs-contraction.ifs-bad').count() >= 1);
  assert.notEqual(pixelDiff(before, await canvasPixels(page, '#ifs-canvas')), 1);
  lab.expectNoErrors();
});

labTest('tone mapping: ink on paper gives a light background, colour by map a dark one', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await usePoints(page, 500000);
  await waitDone(page);
  const dark = await canvasPixels(page, '#ifs-canvas');
  assert.ok(dark.data[0] < 40, 'colour by map on a dark background');
  await page.getByLabel('Colouring').selectOption('ink');
  await page.waitForTimeout(200);
  const ink = await canvasPixels(page, '#ifs-canvas');
  assert.ok(ink.data[0] > 240, 'ink on paper: white paper');
  assert.ok(pixelStats(ink).nonBackground > 0.03, 'ink visible');
  await page.getByLabel('Gamma').fill('4');
  await page.getByLabel('Probabilities').selectOption('equal');
  await page.waitForFunction(() => document.querySelector('.ifs-used-p')?.textContent === '0.250');
  lab.expectNoErrors();
});
