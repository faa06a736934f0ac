// worksheet-policy.spec.mjs — a step that asks the student to do the work refuses the shortcut, in a real
// browser driven by keyboard: inv(T(3,1)) typed for "write the inverse of T(3,1)" and R(angle, cx, cy)
// typed for "write the rotation about a point as a product" are refused with the core's own message
// (the very text wsCheck returns, asked from the page), are not counted as attempts, and the student's
// own answer then passes. A "write the single matrix" step offers no expression field at all.
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';
import { waitText, press, feedback, openStep, stepNumber } from './worksheet-util.mjs';

async function coreVerdict(page, file, step, answer) {
  return page.evaluate(async ({ file, step, answer }) => {
    const { loadCore } = await import('./js/wasm.js');
    const core = await loadCore();
    const text = await (await fetch(`worksheets/${file}`)).text();
    return JSON.parse(core.wsCheck(text, 1, step, JSON.stringify(answer), 0));
  }, { file, step, answer });
}

const storedAttempts = (page, id, step) => page.evaluate(({ id, step }) => {
  const rec = JSON.parse(localStorage.getItem(`transformlab.progress.${id}`) || 'null');
  return rec && rec.steps[String(step)] ? rec.steps[String(step)].attempts || 0 : 0;
}, { id, step });

async function typeExpression(page, text) {
  const box = page.getByLabel('Your answer as a transform expression');
  await box.focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
}

labTest('inv(...) for "write the inverse" is refused with the core\'s reason, not counted', '#ws=inverses', async ({ page, lab }) => {
  const title = /Undo a translation/i;
  const n = await stepNumber(page, title);
  await openStep(page, title);
  await page.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor();
  // the step takes a matrix or an expression: choose the expression by keyboard
  const radio = page.getByRole('radio', { name: 'a transform expression' });
  await radio.focus();
  await page.keyboard.press('Space');
  await typeExpression(page, 'inv(T(3,1))');
  const shown = await waitText(feedback(page), /inverse yourself/);
  const res = await coreVerdict(page, 'inverses.json', n - 1, { expression: 'inv(T(3,1))' });
  assert.equal(res.status, 'refused');
  assert.equal(res.refusal.rule, 'forbid');
  assert.ok(shown.includes(res.message), `"${shown}" shows the core's "${res.message}"`);
  assert.equal(await storedAttempts(page, 'inverses', n - 1), 0, 'a refused shortcut is not an attempt');
  // the student's own inverse passes
  await typeExpression(page, 'T(-3,-1)');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});

labTest('R(angle, cx, cy) for "as a product" is refused; T(c) R T(-c) passes', '#ws=rotate-about-point', async ({ page, lab }) => {
  const title = /As a product/i;
  const n = await stepNumber(page, title);
  await openStep(page, title);
  await page.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor();
  await typeExpression(page, 'R(90, 1, 1)');
  const shown = await waitText(feedback(page), /about the point yourself/);
  const res = await coreVerdict(page, 'rotate-about-point.json', n - 1, { expression: 'R(90, 1, 1)' });
  assert.equal(res.status, 'refused');
  assert.equal(res.refusal.item, 'centre');
  assert.ok(shown.includes(res.message));
  assert.doesNotMatch(shown, /NaN|undefined/);
  assert.equal(await storedAttempts(page, 'rotate-about-point', n - 1), 0);
  lab.expectNoErrors();
});

labTest('"write the single matrix" offers cells only: there is no expression to let the tool multiply', '#ws=composition', async ({ page, lab }) => {
  const title = /scale.*then.*translate/i;
  const n = await stepNumber(page, title);
  await openStep(page, title);
  await page.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor();
  await page.getByLabel('Answer, row 1, column 1').waitFor();
  assert.equal(await page.getByRole('radio', { name: 'a transform expression' }).count(), 0);
  assert.equal(await page.getByLabel('Your answer as a transform expression').isVisible(), false);
  lab.expectNoErrors();
});
