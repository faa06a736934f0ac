// hostile-ifs.spec.mjs — the IFS labs (#fig=ifs, #fig=ifs3d) under hostile input: a 13 MB paste and
// over-size files are refused with both sizes before the core sees them, and the page keeps answering;
// imports the core refuses (10,000 maps, all-zero probabilities) say so, and the entry selector, the
// maps table and the picture keep showing the same IFS; a map that sends every point to infinity gets
// a message, not a frozen tab; Menger level 4 is built on a worker behind a busy bar whose Cancel keeps
// level 3 on screen, and without Cancel the level-4 mesh arrives.
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelDiff } from './harness.mjs';
import { waitDone, usePoints } from './ifs-util.mjs';

const MB = 1024 * 1024;
const message = (page, id = 'ifs-message') => page.locator('#' + id).textContent();
const waitMessage = (page, pattern, id = 'ifs-message', timeout = 30000) => page.waitForFunction(
  ([id, src]) => new RegExp(src).test(document.getElementById(id)?.textContent || ''), [id, pattern.source], { timeout });

// Arm a listener on the control labelled `label`; clickDelay() then gives the ms from `since` (a
// performance.now() stamp in the page) to the moment the click was handled.
async function armClick(page, selector) {
  await page.evaluate((sel) => {
    window.__clickAt = 0;
    document.querySelector(sel).addEventListener('click', () => { window.__clickAt = performance.now(); }, { once: true });
  }, selector);
}
const clickDelay = (page) => page.evaluate(() => window.__clickAt - window.__since);

// What the 2D lab shows: maps table rows, parallelograms, the selector's value.
const shown2d = (page) => page.evaluate(() => ({
  rows: document.querySelectorAll('#ifs-editor tbody tr').length,
  overlay: Number(document.getElementById('ifs-overlay').dataset.maps),
  entry: document.getElementById('ifs-entry').value,
}));

labTest('2D: a 13 MB paste is refused with both sizes before the core reads it, and the page keeps answering', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 300000);
  await waitDone(page);
  const before = await shown2d(page);
  await armClick(page, '#ifs-handles');
  // a paste onto the page (not into a field) imports .ifs text: 13 MB of it
  await page.evaluate((n) => {
    const big = 'big {\n' + '0.5 0 0 0.5 0 0 1\n'.repeat(n) + '}\n';
    window.__since = performance.now();
    const dt = new DataTransfer();
    dt.setData('text/plain', big);
    document.body.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
  }, Math.ceil((13 * MB) / 18));
  await page.getByLabel('Show maps and handles').click();
  const delay = await clickDelay(page);
  console.log(`a click after the 13 MB paste was handled ${delay.toFixed(0)} ms after the paste`);
  assert.ok(delay > 0 && delay < 3000, `the page answered a click ${delay} ms after the paste`);
  const text = await message(page);
  assert.match(text, /“pasted text” is 13\.0 MB \(13,\d{3},\d{3} bytes\)/);
  assert.match(text, /4\.0 MB \(4,194,304 bytes\)/);
  assert.match(text, /previous IFS is kept/);
  assert.deepEqual(await shown2d(page), before, 'nothing was imported');
  await page.getByLabel('Show maps and handles').check();
  // a paste into the text box over the cap never lands there
  const landed = await page.evaluate((n) => {
    const box = document.getElementById('ifs-paste');
    const dt = new DataTransfer();
    dt.setData('text/plain', 'x'.repeat(n));
    const ev = new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true });
    box.dispatchEvent(ev);
    return { prevented: ev.defaultPrevented, value: box.value.length };
  }, 5 * MB);
  assert.deepEqual(landed, { prevented: true, value: 0 });
  assert.match(await message(page), /“pasted text” is 5\.0 MB \(5,242,880 bytes\)/);
  // text put into the box another way (typed, a script, an extension) past the cap: said at once, Load
  // disabled until it fits again
  await page.getByLabel('Or paste .ifs text').evaluate((box, n) => {
    box.value = 'y'.repeat(n);
    box.dispatchEvent(new Event('input', { bubbles: true }));
  }, 5 * MB + 7);
  assert.match(await message(page), /“pasted text” is 5\.0 MB \(5,242,887 bytes\)/);
  assert.ok(await page.getByRole('button', { name: 'Load pasted text' }).isDisabled(), 'Load waits until the text fits');
  await page.getByLabel('Or paste .ifs text').fill('tri { 0.5 0 0 0.5 0 0 0.34 }');
  assert.ok(await page.getByRole('button', { name: 'Load pasted text' }).isEnabled(), 'Load is back once the text fits');
  assert.doesNotMatch(await message(page), /5\.0 MB/, 'the size message went away');
  await page.getByLabel('Or paste .ifs text').fill('');
  // the file picker and a dropped file: the same cap, checked before the file is read
  await page.getByLabel('Import .ifs file').setInputFiles({ name: 'large.ifs', mimeType: 'text/plain', buffer: Buffer.alloc(5 * MB, 0x20) });
  await waitMessage(page, /“large\.ifs” is 5\.0 MB/);
  await page.evaluate((n) => {
    const dt = new DataTransfer();
    dt.items.add(new File([' '.repeat(n)], 'dropped.ifs', { type: 'text/plain' }));
    document.getElementById('ifs-stage').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, 6 * MB);
  await waitMessage(page, /“dropped\.ifs” is 6\.0 MB \(6,291,456 bytes\): more than the 4\.0 MB/);
  assert.deepEqual(await shown2d(page), before);
  lab.expectNoErrors();
});

labTest('2D: imports the core refuses say so, and the selector, the maps table and the picture stay together', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 300000);
  await waitDone(page);
  const before = await shown2d(page);
  assert.deepEqual(before, { rows: 3, overlay: 3, entry: 'library|sierpinski' });
  const pic = await canvasPixels(page, '#ifs-canvas');
  // 10,000 maps: the engine draws at most 255 (or the reader refuses the entry)
  const rows = [];
  for (let i = 0; i < 10000; i++) rows.push(`0.01 0 0 0.01 ${(i % 100) / 100} ${Math.floor(i / 100) / 100} 1`);
  await page.getByLabel('Import .ifs file').setInputFiles({ name: 'many.ifs', mimeType: 'text/plain', buffer: Buffer.from(`many {\n${rows.join('\n')}\n}\n`) });
  await waitMessage(page, /many\.ifs/);
  let text = await message(page);
  assert.doesNotMatch(text, /Drawing “many”/);
  assert.match(text, /not replaced|previous IFS is kept/, text);
  assert.match(text, /sierpinski/);
  assert.deepEqual(await shown2d(page), before, 'selector, table and overlay still show the Sierpinski triangle');
  assert.ok(pixelDiff(pic, await canvasPixels(page, '#ifs-canvas')) < 0.01, 'and so does the picture');
  // all probabilities zero: refused with the core's message
  await page.getByLabel('Import .ifs file').setInputFiles({ name: 'zero.ifs', mimeType: 'text/plain', buffer: Buffer.from('zero {\n0.5 0 0 0.5 0 0 0\n0.5 0 0 0.5 0.5 0 0\n}\n') });
  await waitMessage(page, /zero\.ifs/);
  text = await message(page);
  assert.match(text, /Imported 1 entry from “zero\.ifs”: zero; but “zero” cannot be drawn: .*sum to 0/);
  assert.match(text, /Still showing “sierpinski”: the picture was not replaced/);
  assert.equal(await page.locator('#ifs-message').getAttribute('data-kind'), 'error');
  assert.deepEqual(await shown2d(page), before);
  assert.ok(pixelDiff(pic, await canvasPixels(page, '#ifs-canvas')) < 0.01);
  // picking the refused entry from the selector: the same message, the selector goes back
  await page.getByLabel('Library entry').selectOption('zero.ifs|zero');
  await waitMessage(page, /“zero” cannot be drawn.*Still showing “sierpinski”/);
  assert.deepEqual(await shown2d(page), before);
  // an entry with a warning is drawn, and the message says both
  await page.getByLabel('Import .ifs file').setInputFiles({ name: 'warn.ifs', mimeType: 'text/plain', buffer: Buffer.from('warn {\n0.5 0 0 0.5 0 0 -0.5\n0.5 0 0 0.5 0.5 0 1\n}\n') });
  await waitMessage(page, /Drawing “warn”, with warnings: .*negative probability/);
  assert.equal(await page.locator('#ifs-message').getAttribute('data-kind'), 'warning');
  assert.deepEqual(await shown2d(page), { rows: 2, overlay: 2, entry: 'warn.ifs|warn' });
  await waitDone(page);
  assert.ok(pixelDiff(pic, await canvasPixels(page, '#ifs-canvas')) > 0.05, 'the picture is the imported IFS');
  // a library pick after all that
  await page.getByLabel('Library entry').selectOption({ label: 'Fern' });
  await page.waitForFunction(() => document.querySelectorAll('#ifs-editor tbody tr').length === 4);
  assert.deepEqual(await shown2d(page), { rows: 4, overlay: 4, entry: 'library|fern' });
  lab.expectNoErrors();
});

labTest('a map that sends every point to infinity gets a message, not a frozen tab (2D and 3D)', '#fig=ifs&entry=sierpinski', async ({ page, lab }) => {
  await usePoints(page, 300000);
  await waitDone(page);
  await page.getByLabel('Or paste .ifs text').fill('huge { 1e300 0 0 1e300 0 0 .5\n.5 0 0 .5 .5 0 .5 }');
  await armClick(page, '#ifs-handles');
  await page.evaluate(() => { window.__since = performance.now(); document.getElementById('ifs-paste-load').click(); });
  await page.getByLabel('Show maps and handles').click();
  const delay = await clickDelay(page);
  assert.ok(delay > 0 && delay < 3000, `the page answered a click ${delay} ms after the import`);
  await waitMessage(page, /“huge”|huge/, 'ifs-message', 30000);
  await page.waitForFunction(() => !window.ifsBusy.shown, null, { timeout: 30000 });
  const text = await message(page);
  console.log(`2D huge map: ${text}`);
  const s = await shown2d(page);
  // whatever the core decides, the three agree: either the imported IFS is drawn, or nothing changed
  if (/Drawing “huge”/.test(text)) assert.deepEqual(s, { rows: 2, overlay: 2, entry: 'pasted text|huge' });
  else assert.deepEqual(s, { rows: 3, overlay: 3, entry: 'library|sierpinski' }, text);
  assert.doesNotMatch(await page.locator('#ifs-editor').textContent(), /NaN|Infinity/);
  // 3D: the same entry (a 2D one) and a 3D entry with a huge map
  await lab.gotoHash('#fig=ifs3d&entry=tetrahedron');
  await page.waitForFunction(() => Number(document.getElementById('ifs3d-status').dataset.count) > 0);
  await page.getByLabel('Import .ifs file (3D entries)').setInputFiles({ name: 'huge.ifs', mimeType: 'text/plain', buffer: Buffer.from('huge { 1e300 0 0 1e300 0 0 .5\n.5 0 0 .5 .5 0 .5 }\n') });
  await waitMessage(page, /“huge\.ifs” has no 3D entries/, 'ifs3d-message');
  await page.getByLabel('Import .ifs file (3D entries)').setInputFiles({ name: 'huge3.ifs', mimeType: 'text/plain', buffer: Buffer.from('huge3 (3D) {\n1e300 0 0 0 1e300 0 0 0 1e300 0 0 0 .5\n.5 0 0 0 .5 0 0 0 .5 .5 0 0 .5\n}\n') });
  await waitMessage(page, /huge3/, 'ifs3d-message', 30000);
  const t3 = await message(page, 'ifs3d-message');
  console.log(`3D huge map: ${t3}`);
  const entry3 = await page.locator('#ifs3d-entry').inputValue();
  const status3 = await page.locator('#ifs3d-status').textContent();
  if (/Drawing “huge3”/.test(t3)) { assert.equal(entry3, 'huge3.ifs|huge3'); assert.match(status3, /^Huge3:/); } else { assert.equal(entry3, 'library|tetrahedron'); assert.match(status3, /^Tetrahedron:/); }
  assert.doesNotMatch(status3, /NaN|Infinity/);
  // the 3D file picker has the same size cap
  await page.getByLabel('Import .ifs file (3D entries)').setInputFiles({ name: 'large3d.ifs', mimeType: 'text/plain', buffer: Buffer.alloc(5 * MB, 0x20) });
  await waitMessage(page, /“large3d\.ifs” is 5\.0 MB \(5,242,880 bytes\): more than the 4\.0 MB \(4,194,304 bytes\)/, 'ifs3d-message');
  lab.expectNoErrors();
});

labTest('Menger level 4 is built behind a busy bar: Cancel keeps level 3, without Cancel level 4 arrives', '#fig=ifs3d&entry=menger', async ({ page, lab }) => {
  await page.getByLabel('Cubes (deterministic level k)').check();
  await page.waitForFunction(() => /level 3: 8,000 cubes/.test(document.getElementById('ifs3d-status').textContent));
  await page.waitForTimeout(300);
  const l3 = await canvasPixels(page, '#ifs3d-canvas');
  const level = page.getByLabel('Level k', { exact: true });
  await armClick(page, '#ifs3d-psize');
  await level.focus();
  await page.evaluate(() => { window.__since = performance.now(); });
  await page.keyboard.press('ArrowRight');
  await page.getByLabel('Point size').click();
  const delay = await clickDelay(page);
  assert.ok(delay > 0 && delay < 1500, `the page answered a click ${delay} ms into the level-4 build`);
  await page.waitForFunction(() => window.ifsBusy.shown, null, { timeout: 10000 });
  assert.match(await page.getByRole('status').filter({ hasText: 'Building' }).textContent(), /Building level 4: 160,000 cubes/);
  assert.ok(await page.getByRole('progressbar').isVisible(), 'a progress bar');
  await page.getByRole('button', { name: 'Cancel' }).click();
  await waitMessage(page, /Building level 4 was cancelled\. Still showing level 3 \(8,000 cubes\)/, 'ifs3d-message');
  assert.equal(await level.inputValue(), '3', 'the slider is back at the level on screen');
  assert.match(await page.locator('#ifs3d-status').textContent(), /level 3: 8,000 cubes/);
  assert.ok(!(await page.getByRole('button', { name: 'Cancel' }).isVisible()), 'the busy bar is gone');
  await page.waitForTimeout(200);
  assert.ok(pixelDiff(l3, await canvasPixels(page, '#ifs3d-canvas')) < 0.01, 'level 3 is still drawn');
  // again, without cancelling: the busy bar, then level 4
  await level.focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => /level 4: 160,000 cubes as one mesh of 382,656 visible triangles/.test(document.getElementById('ifs3d-status').textContent), null, { timeout: 60000 });
  assert.ok(!(await page.evaluate(() => window.ifsBusy.shown)), 'the busy bar is gone once the mesh is there');
  await page.waitForTimeout(400);
  assert.ok(pixelDiff(l3, await canvasPixels(page, '#ifs3d-canvas')) > 0.02, 'level 4 is drawn');
  lab.expectNoErrors();
});
