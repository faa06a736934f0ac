// worksheet-feedback.spec.mjs — the player shows what the core's verdict says, unchanged: a wrong
// answer typed by keyboard shows the very message (and diagnosis) that the wasm module's wsCheck returns
// for the same answer, asked from the page; an answer the core cannot read shows its message and is not
// counted as an attempt; the IFS preview is drawn by the seeded engine, so the same maps give the same
// picture after a reload (and other maps another picture).
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelStats, pixelDiff } from './harness.mjs';
import { ST, waitText, typeMatrix, press, feedback, openStep, stepNumber } from './worksheet-util.mjs';

const FIRST_MATRIX = /scale.*then.*translate/i;

// wsCheck called from the page context on the worksheet file the page serves (0-based step).
async function coreVerdict(page, file, step, answer, wrongBefore = 0) {
  return page.evaluate(async ({ file, step, answer, wrongBefore }) => {
    const { loadCore } = await import('./js/wasm.js');
    const core = await loadCore();
    const text = await (await fetch(`worksheets/${file}`)).text();
    return JSON.parse(core.wsCheck(text, 1, step, JSON.stringify(answer), wrongBefore));
  }, { file, step, answer, wrongBefore });
}

const storedStep = (page, id, step) => page.evaluate(({ id, step }) => {
  const rec = JSON.parse(localStorage.getItem(`transformlab.progress.${id}`) || 'null');
  return rec && rec.steps[String(step)] ? rec.steps[String(step)] : null;
}, { id, step });

labTest('a wrong answer shows the core\'s message and diagnosis unchanged', '#ws=composition', async ({ page, lab }) => {
  const n = await stepNumber(page, FIRST_MATRIX);
  await openStep(page, FIRST_MATRIX);
  await page.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor();
  await typeMatrix(page, ST);
  await page.keyboard.press('Control+Enter');   // checks from the grid
  const shown = await waitText(feedback(page), /\S/);

  const res = await coreVerdict(page, 'composition.json', n - 1, { cells: ST.map((r) => r.map(String)) });
  assert.equal(res.ok, true);
  assert.equal(res.correct, false);
  assert.ok(res.message, 'the core says something');
  const verdict = await feedback(page).locator('.ws-verdict').textContent();
  assert.equal(verdict, res.message, 'the verdict line is the core\'s message, character for character');
  assert.ok(res.diagnosis && res.diagnosis.message, 'the reversed order is diagnosed by the core');
  assert.equal(await feedback(page).locator('.ws-diagnosis').textContent(), res.diagnosis.message);
  assert.ok(shown.includes(res.message) && shown.includes(res.diagnosis.message));
  const rec = await storedStep(page, 'composition', n - 1);
  assert.equal(rec.attempts, 1, 'a wrong answer is an attempt');
  lab.expectNoErrors();
});

labTest('an unreadable answer shows the core\'s message and is not counted as an attempt', '#ws=composition', async ({ page, lab }) => {
  const n = await stepNumber(page, FIRST_MATRIX);
  await openStep(page, FIRST_MATRIX);
  const cells = [['2', '0', '3'], ['0', '2', '1'], ['0', '0', '1+']];
  await typeMatrix(page, cells);
  await press(page, 'button', 'Check');
  const shown = await waitText(feedback(page), /did not count/);
  const res = await coreVerdict(page, 'composition.json', n - 1, { cells });
  assert.equal(res.correct, false);
  assert.ok(res.message);
  assert.ok(shown.includes(res.message), `"${shown}" shows "${res.message}"`);
  assert.doesNotMatch(shown, /NaN|undefined/);
  assert.match(await page.getByLabel('Answer, row 3, column 3').getAttribute('aria-label'), /marked wrong|cannot be read/);
  const rec = await storedStep(page, 'composition', n - 1);
  assert.ok(!rec || !rec.attempts, 'no attempt was counted');
  lab.expectNoErrors();
});

async function typeMaps(page, maps) {
  for (let k = 0; k < maps.length; k++) {
    const box = page.getByRole('textbox', { name: `Map ${k + 1}`, exact: true });
    await box.focus();
    await page.keyboard.press('Control+A');
    await page.keyboard.type(maps[k]);
  }
}

labTest('the IFS preview is the same picture for the same maps (seeded), another for other maps', '#ws=ifs', async ({ page, lab }) => {
  const n = await stepNumber(page, /Build the Sierpinski/i);
  await openStep(page, /Build the Sierpinski/i);
  await page.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor();
  const preview = page.getByRole('img', { name: /preview: the target attractor/ });
  const caption = page.locator('.ws-ifs-preview-box .ws-help');
  await typeMaps(page, ['S(0.5)', 'T(0.5,0) S(0.5)', 'T(0.25,0.5) S(0.4)']);
  await waitText(caption, /attractor of your 3 maps/);
  await page.waitForTimeout(500);   // the answer is saved 300 ms after the last key
  const first = await canvasPixels(page, '.ws-ifs-preview');
  const stats = pixelStats(first);
  assert.ok(stats.nonBackground > 0.02, `something is drawn (${stats.nonBackground})`);
  assert.ok(stats.colours > 20, 'target and maps in their colours');

  await page.reload();
  await page.waitForFunction(() => window.transformlabReady === true);
  await waitText(caption, /attractor of your 3 maps/);
  assert.equal(await page.getByRole('textbox', { name: 'Map 3', exact: true }).inputValue(), 'T(0.25,0.5) S(0.4)');
  const again = await canvasPixels(page, '.ws-ifs-preview');
  assert.equal(pixelDiff(first, again), 0, 'the same maps draw the same picture');

  await typeMaps(page, ['S(0.5)', 'T(0.5,0) S(0.5)', 'T(0.25,0.5) S(0.5)']);
  await page.waitForTimeout(400);
  const other = await canvasPixels(page, '.ws-ifs-preview');
  assert.ok(pixelDiff(first, other) > 0.005, 'other maps draw another picture');
  assert.equal(await preview.count(), 1);
  lab.expectNoErrors();
});
