// ifs.spec.mjs — the 2D IFS lab (#fig=ifs) driven like a person: pick the fern and see it, drag a
// map's parallelogram or its corner/rotate handles and see the attractor change (and undo it); deep links.
// Import/export, keyboard-only use and bad input are in ifs-io.spec.mjs.
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelStats, pixelDiff } from './harness.mjs';
import { editorValue, waitDone, usePoints, bigDiff } from './ifs-util.mjs';

labTest('choosing the fern draws a non-blank attractor with one parallelogram per map', '#fig=ifs', async ({ page, lab }) => {
  await page.getByLabel('Library entry').selectOption({ label: 'Fern' });
  await usePoints(page, 2000000);
  await waitDone(page);
  const stats = pixelStats(await canvasPixels(page, '#ifs-canvas'));
  assert.ok(stats.nonBackground > 0.05, `fern covers ${stats.nonBackground}`);
  assert.ok(stats.colours > 20, `colours ${stats.colours}`);
  assert.equal(await page.locator('.ifs-map-body').count(), 4);
  assert.match(await page.locator('#ifs-status').textContent(), /Points so far: 2,000,000 of 2,000,000/);
  assert.match(await page.locator('#ifs-info').textContent(), /4 maps/);
  assert.match(page.url(), /entry=fern/);
  lab.expectNoErrors();
});

labTest('a deep link opens the entry, an unknown entry lists the known ones', '#fig=ifs&entry=nosuchfractal', async ({ page, lab }) => {
  const alert = page.locator('#ifs-message');
  await alert.waitFor();
  const text = await alert.textContent();
  assert.match(text, /no IFS entry called “nosuchfractal”/);
  for (const name of ['sierpinski', 'fern', 'dragon', 'koch']) assert.match(text, new RegExp(name));
  await lab.gotoHash('#fig=ifs&entry=dragon');
  await page.waitForFunction(() => document.getElementById('ifs-status')?.textContent.includes('Points so far'));
  assert.equal(await page.locator('.ifs-map-body').count(), 2);
  assert.match(await page.locator('#ifs-info').textContent(), /dimension s ≈ 2\.0000/);
  lab.expectNoErrors();
});

labTest('dragging a map changes the attractor live, Ctrl+Z undoes it', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 1000000);
  await waitDone(page);
  const before = await canvasPixels(page, '#ifs-canvas');
  const e0 = await editorValue(page, 1, 'e');
  const box = await page.locator('.ifs-map-body').first().boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 40; i++) await page.mouse.move(x + i * 2, y - i);   // 80 px right, 40 px up
  const during = await page.evaluate(() => ({ ...window.ifsLabStats, status: document.getElementById('ifs-status').textContent }));
  await page.mouse.up();
  console.log(`live preview while dragging: ${during.fps.toFixed(1)} frames/s, ${during.previewPoints} points per frame, ${during.lastFrameMs.toFixed(1)} ms per frame`);
  assert.ok(during.previewPoints >= 200000);
  await waitDone(page);
  const after = await canvasPixels(page, '#ifs-canvas');
  const diff = bigDiff(before, after);
  assert.ok(diff > 0.02, `the attractor changed on ${diff} of the pixels`);
  const e1 = await editorValue(page, 1, 'e');
  assert.ok(Number(e1) > Number(e0) + 0.05, `map 1 e moved right: ${e0} -> ${e1}`);
  // undo by keyboard shortcut restores the map and (after refinement) the picture
  await page.keyboard.press('Control+z');
  assert.equal(await editorValue(page, 1, 'e'), e0);
  await waitDone(page);
  const undone = await canvasPixels(page, '#ifs-canvas');
  const back = bigDiff(before, undone);
  assert.ok(back < diff / 4, `undo restored the picture (${back} vs ${diff})`);
  await page.getByRole('button', { name: 'Redo' }).click();
  assert.equal(await editorValue(page, 1, 'e'), e1);
  lab.expectNoErrors();
});

labTest('dragging a corner handle shears the map; the rotate knob rotates it', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 200000);
  await waitDone(page);
  const a0 = Number(await editorValue(page, 2, 'a'));
  const c0 = Number(await editorValue(page, 2, 'c'));
  const handle = page.locator('.ifs-map-handles[data-i="1"] .ifs-hit[data-handle="c10"]');  // f(1,0); the focused map's handles are drawn last, so by data-i
  const hb = await handle.boundingBox();
  await page.mouse.move(hb.x + hb.width / 2, hb.y + hb.height / 2);
  await page.mouse.down();
  await page.mouse.move(hb.x + hb.width / 2 + 10, hb.y + hb.height / 2 - 30, { steps: 8 });
  await page.mouse.up();
  assert.ok(Number(await editorValue(page, 2, 'c')) > c0 + 0.02, 'dragging f(1,0) upward gives the first column a y component');
  const knob = page.locator('.ifs-map-handles[data-i="0"] .ifs-handle-rotate');
  const kb = await knob.boundingBox();
  const b0 = Number(await editorValue(page, 1, 'b'));
  await page.mouse.move(kb.x + kb.width / 2, kb.y + kb.height / 2);
  await page.mouse.down();
  await page.mouse.move(kb.x + kb.width / 2 + 60, kb.y + kb.height / 2 + 20, { steps: 8 });
  await page.mouse.up();
  assert.ok(Math.abs(Number(await editorValue(page, 1, 'b')) - b0) > 0.05, 'the rotate knob rotated map 1');
  assert.ok(Math.abs(Number(await editorValue(page, 2, 'a')) - a0) < 0.2, 'a changed only a little: the drag was small');
  lab.expectNoErrors();
});


// Covered pixels (any channel clearly above the dark background) of a canvas read-back.
function coverage(p) {
  const on = new Uint8Array(p.width * p.height);
  for (let i = 0; i < on.length; i++) on[i] = Math.max(p.data[4 * i], p.data[4 * i + 1], p.data[4 * i + 2]) > 60 ? 1 : 0;
  return on;
}
function iou(a, b) {
  let inter = 0, union = 0;
  for (let i = 0; i < a.length; i++) { inter += a[i] & b[i]; union += a[i] | b[i]; }
  return union ? inter / union : 1;
}

labTest('the adaptive deterministic algorithm draws the fern the chaos game draws; a size the cap cannot reach is drawn coarser, with a note', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await usePoints(page, 20000000);
  await waitDone(page);
  const chaos = await canvasPixels(page, '#ifs-canvas');
  await page.getByLabel('Deterministic until every piece is pixel-sized (adaptive)').check();
  await page.waitForFunction(() => /^Adaptive: [\d,]+ images of the attractor's bounding box/.test(document.getElementById('ifs-status').textContent));
  const status = await page.locator('#ifs-status').textContent();
  const pieces = Number(/Adaptive: ([\d,]+)/.exec(status)[1].replace(/,/g, ''));
  assert.ok(pieces > 100000, status);
  assert.match(status, /levels \d+ to \d+: deep where a map shrinks slowly/);
  assert.ok(await page.getByLabel('Largest piece').isVisible());
  assert.ok(!(await page.getByLabel('Start shape').isVisible()), 'the adaptive algorithm starts from the bounding box');
  const det = await canvasPixels(page, '#ifs-canvas');
  const j = iou(coverage(chaos), coverage(det));
  console.log(`fern: adaptive (${pieces} pieces) vs 20M chaos-game points, IoU of covered pixels ${j.toFixed(3)}`);
  assert.ok(j >= 0.85, `IoU ${j}`);
  // the maple's overlapping maps need more than the cap at 1 px: drawn with larger pieces, and said so
  await page.getByLabel('Library entry').selectOption({ label: 'Maple' });
  await page.waitForFunction(() => /would need more than 3,000,000/.test(document.getElementById('ifs-message').textContent));
  const note = await page.locator('#ifs-message').textContent();
  const used = Number(/drawn with pieces of at most (\d+) px/.exec(note)[1]);
  assert.ok(used >= 2 && used <= 32, note);
  assert.match(await page.locator('#ifs-status').textContent(), new RegExp(`at most ${used} px across`));
  const maple = await canvasPixels(page, '#ifs-canvas');
  assert.ok(pixelDiff(det, maple) > 0.02, 'the maple is drawn');
  assert.ok(pixelStats(maple).nonBackground > 0.05);
  // choosing that size itself: no note
  await page.getByLabel('Largest piece').selectOption(String(used));
  await page.waitForFunction(() => document.getElementById('ifs-message').hidden);
  lab.expectNoErrors();
});
