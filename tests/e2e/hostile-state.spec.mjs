// hostile-state.spec.mjs — state in the page is never lost or wrong: hostile progress files and stored
// records (an answer over the caps, a full storage, unreadable data), an import while the worksheet is
// open, and deep links with bad parameters (each named in a message with what is used instead).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { labTest } from './harness.mjs';
import { TS, waitText, press, feedback } from './worksheet-util.mjs';

const KEY = 'transformlab.progress.composition';
const UNREADABLE_KEY = 'transformlab.unreadable.composition';
const EXPR_STEP = 5;    // composition: "Write it as an expression" (0-based)
const MATRIX_STEP = 1;  // composition: "Scale, then translate" (TS)
const HUGE_SUM = `${'1+'.repeat(9999)}1`;  // a 10,000-term sum

const record = (steps, step = 0) => ({ schema: 1, worksheet: 'composition', seed: 1, step, updated: '2026-01-01T00:00:00Z', steps });
const progressFile = (rec) => JSON.stringify({ format: 'transformlab-progress', schema: 1, exported: '2026-01-01T00:00:00Z', worksheets: { composition: rec } });
const tmpFile = (name, text) => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'tl-hostile-'));
  const file = path.join(dir, name);
  fs.writeFileSync(file, text);
  return file;
};
async function importFile(page, file) {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), press(page, 'button', 'Import progress…')]);
  await chooser.setFiles(file);
}
const stored = (page, key = KEY) => page.evaluate((k) => localStorage.getItem(k), key);
const stepTitle = (page) => page.locator('#ws-step-title');

labTest('an imported answer over the caps is left out with a note; the worksheet still opens on every load', '#ws=composition', async ({ page, lab }) => {
  const file = tmpFile('huge.json', progressFile(record({ [EXPR_STEP]: { answer: { form: 'expression', expression: HUGE_SUM }, attempts: 1, correct: true, completed: true, seed: 1 } }, EXPR_STEP)));
  await importFile(page, file);
  await waitText(page.locator('.ws-notice'), /Imported the progress of 1 worksheet.*step 6 was left out.*19999 characters.*at most 500/);
  await waitText(stepTitle(page), /Step 6 of 8/);
  assert.equal(await page.getByLabel('Your answer as a transform expression').inputValue(), '');
  const rec = JSON.parse(await stored(page));
  assert.equal(rec.steps[EXPR_STEP].answer?.expression ?? '', '', 'the huge answer was not stored');
  assert.equal(rec.steps[EXPR_STEP].correct, false);
  assert.equal(rec.steps[EXPR_STEP].completed, true, 'the rest of the record is kept');
  // every later load shows the step
  for (let k = 0; k < 2; k++) {
    await page.reload();
    await page.waitForFunction(() => window.transformlabReady === true);
    await waitText(stepTitle(page), /Step 6 of 8/);
  }
  lab.expectNoErrors();
});

labTest('a stored record with an answer over the caps, or steps past the end, shows the step without it and says why', '#ws=index', async ({ page, lab }) => {
  await page.evaluate(([k, v]) => localStorage.setItem(k, v), [KEY, JSON.stringify(record({
    [EXPR_STEP]: { answer: { form: 'expression', expression: HUGE_SUM }, attempts: 1, correct: true, completed: true, seed: 1 },
    150: { completed: true },
  }, EXPR_STEP))]);
  await lab.gotoHash('#ws=composition');
  await waitText(stepTitle(page), /Step 6 of 8/);
  const notice = await waitText(page.locator('.ws-notice'), /saved answer of step 6 was left out/);
  assert.match(notice, /names step 151, but this worksheet has 8 steps/);
  assert.equal(await page.getByLabel('Your answer as a transform expression').inputValue(), '');
  lab.expectNoErrors();
});

labTest('a bad field in a stored record is named; the record is kept until the student downloads or discards it', '#ws=index', async ({ page, lab }) => {
  const bad = JSON.stringify(record({ 1: { attempts: 'many' } }));
  await page.evaluate(([k, v]) => localStorage.setItem(k, v), [KEY, bad]);
  await lab.gotoHash('#ws=composition');
  await waitText(page.locator('.ws-notice'), /“steps\.1\.attempts” must be a whole number.*kept until you download or discard it/);
  assert.equal(await stored(page, UNREADABLE_KEY), bad, 'a copy of the unreadable record is kept');
  const [download] = await Promise.all([page.waitForEvent('download'), press(page, 'button', 'Download the unreadable data')]);
  assert.equal(download.suggestedFilename(), 'transformlab-unreadable-composition.json');
  assert.equal(fs.readFileSync(await download.path(), 'utf8'), bad, 'the download is the data as it was');
  await page.reload();
  await page.waitForFunction(() => window.transformlabReady === true);
  assert.equal(await stored(page, UNREADABLE_KEY), bad, 'still kept after a reload');
  await page.getByRole('button', { name: 'Discard it' }).waitFor();
  await press(page, 'button', 'Discard it');
  await waitText(page.locator('.ws-notice'), /discarded/);
  assert.equal(await stored(page, UNREADABLE_KEY), null);
  assert.equal(JSON.parse(await stored(page)).worksheet, 'composition', 'progress is saved again');
  lab.expectNoErrors();
});

labTest('not-JSON stored progress is kept as it was, not overwritten on load', '#ws=index', async ({ page, lab }) => {
  await page.evaluate((k) => localStorage.setItem(k, '{"schema": 1, broken'), KEY);
  await lab.gotoHash('#ws=composition');
  await waitText(page.locator('.ws-notice'), /damaged \(not JSON\).*kept until you download or discard it/);
  assert.equal(await stored(page, UNREADABLE_KEY), '{"schema": 1, broken');
  assert.equal(await page.getByRole('button', { name: 'Download the unreadable data' }).count(), 1);
  lab.expectNoErrors();
});

labTest('importing while a step is open: the imported answer wins over the one on screen', `#ws=composition&step=${MATRIX_STEP + 1}`, async ({ page, lab }) => {
  await waitText(stepTitle(page), /Step 2 of 8/);
  // something typed but not checked (the save is scheduled)
  await page.getByLabel('Answer, row 1, column 1').fill('7');
  const cells = TS.map((row) => row.map(String));
  const file = tmpFile('good.json', progressFile(record({ [MATRIX_STEP]: { answer: { form: 'matrix', cells }, attempts: 1, correct: true, completed: true, seed: 1 } }, MATRIX_STEP)));
  await importFile(page, file);
  await waitText(page.locator('.ws-notice'), /Imported the progress of 1 worksheet/);
  await waitText(feedback(page), /Correct|Right|solved|✓/i);
  assert.equal(await page.getByLabel('Answer, row 1, column 1').inputValue(), '2');
  await page.waitForTimeout(600);  // past the save delay: nothing on screen overwrites it
  const s = JSON.parse(await stored(page)).steps[MATRIX_STEP];
  assert.deepEqual(s.answer.cells, cells);
  assert.equal(s.correct, true, 'the core agreed with the imported answer');
  lab.expectNoErrors();
});

labTest('an imported `correct` the core does not agree with is cleared', `#ws=composition&step=${MATRIX_STEP + 1}`, async ({ page, lab }) => {
  await waitText(stepTitle(page), /Step 2 of 8/);
  const wrong = [['1', '0', '0'], ['0', '1', '0'], ['0', '0', '1']];
  const file = tmpFile('lie.json', progressFile(record({ [MATRIX_STEP]: { answer: { form: 'matrix', cells: wrong }, attempts: 1, correct: true, completed: false, seed: 1 } }, MATRIX_STEP)));
  await importFile(page, file);
  await waitText(feedback(page), /Not yet/);
  const s = JSON.parse(await stored(page)).steps[MATRIX_STEP];
  assert.equal(s.correct, false);
  lab.expectNoErrors();
});

labTest('a full storage: the import says that nothing was saved', '#ws=composition', async ({ page, lab }) => {
  await waitText(stepTitle(page), /Step 1 of 8/);
  // fill the origin's storage to the last few hundred characters
  const filled = await page.evaluate(() => {
    let n = 0;
    for (let size = 1 << 20; size >= 256; size >>= 1) {
      for (;;) {
        try { localStorage.setItem(`junk.${n}`, 'x'.repeat(size)); n++; } catch (e) { break; }
      }
    }
    return n;
  });
  assert.ok(filled > 0);
  const steps = {};
  for (let i = 0; i < 8; i++) steps[i] = { answer: { form: 'expression', expression: 'T(3,1) S(2,2)'.padEnd(400, ' ') }, attempts: 3, correct: false, completed: true, seed: 1 };
  await importFile(page, tmpFile('big.json', progressFile(record(steps))));
  const status = await waitText(page.locator('.ws-notice'), /could not be saved: this browser's storage for the lab is full/);
  assert.doesNotMatch(status, /Imported the progress of 1 worksheet/);
  await waitText(page.getByRole('navigation', { name: 'Steps' }), /8 of 8 steps completed/);  // shown for this session
  lab.expectNoErrors();
});

// ---- deep links ---------------------------------------------------------------------------------------
const routeMessage = (page) => page.locator('#route-message');

labTest('compose: point=1e308,-1e308 and point=NaN are named, and (1, 1) is used', '#fig=compose&point=1e308,-1e308', async ({ page, lab }) => {
  await waitText(routeMessage(page), /point=1e308,-1e308 is outside the plane.*between −1000 and 1000; the point \(1, 1\) is used instead/);
  await waitText(page.locator('.panel-a .mapping'), /^\(1, 1\) ↦/);
  await lab.gotoHash('#fig=compose&point=NaN');
  await waitText(routeMessage(page), /point=NaN is not a point.*\(1, 1\) is used instead/);
  await lab.gotoHash('#fig=compose&point=2,-0.5');
  assert.equal(await routeMessage(page).isHidden(), true);
  await waitText(page.locator('.panel-a .mapping'), /^\(2, -0\.5\) ↦/);
  lab.expectNoErrors();
});

labTest('every view: unknown, repeated and too long parameters are named; the view still shows', '#fig=invert&mm=R(30)', async ({ page, lab }) => {
  await waitText(routeMessage(page), /“mm” is not a setting of this figure \(it reads fig, m\); it was ignored/);
  await page.locator('.figure-invert').waitFor();
  await lab.gotoHash(`#fig=classify&m=${'1+'.repeat(600)}1`);
  await waitText(routeMessage(page), /m= is 1201 characters long; this lab reads at most 1000/);
  await page.locator('.figure-classify').waitFor();
  await lab.gotoHash('#fig=compose&first=R(30)&first=S(2,2)');
  await waitText(routeMessage(page), /gives “first” more than once: the first, first=R\(30\), is used/);
  await lab.gotoHash('#ws=composition&step=2&color=red');
  await waitText(routeMessage(page), /“color” is not a setting of this worksheet/);
  await waitText(stepTitle(page), /Step 2 of 8/);
  await lab.gotoHash('#ws=composition&step=1e308');
  await waitText(page.locator('.ws-notice'), /no step “1e308”.*steps 1 to 8/);
  await lab.gotoHash('#ws=composition&seed=NaN');
  await waitText(page.locator('.ws-notice'), /“NaN” is not a variant number/);
  await lab.gotoHash('#fig=__proto__');
  await waitText(routeMessage(page), /no figure called “__proto__”/);
  await lab.gotoHash('#fig=ifs&entry=nope&zoom=3');
  await waitText(routeMessage(page), /“zoom” is not a setting of this figure/);
  await waitText(page.locator('#view'), /no IFS entry called “nope”/);
  await lab.gotoHash('#fig=ifs3d&entry=nope');
  await waitText(page.locator('#view'), /no 3D IFS entry called “nope”/);
  lab.expectNoErrors();
});
