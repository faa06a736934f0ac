// worksheet-kinds.spec.mjs — other step kinds and the paper version: a manipulate step checked from its
// figure, a choice step, and the print stylesheet (prompts, pictures, empty grids, no controls).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { labTest } from './harness.mjs';
import { TS, ST, waitText, typeMatrix, press, feedback, openStep, stepNumber } from './worksheet-util.mjs';

const FIRST_MATRIX = /scale.*then.*translate/i;   // the step asking for TS

labTest('print: the paper version has prompts, pictures and empty grids, and no controls', '#ws=composition', async ({ page, lab }) => {
  await openStep(page, FIRST_MATRIX);
  await page.emulateMedia({ media: 'print' });
  assert.equal(await page.getByRole('button', { name: 'Check' }).isVisible(), false, 'no Check button on paper');
  assert.equal(await page.getByRole('navigation', { name: 'Steps' }).isVisible(), false, 'no step list on paper');
  assert.equal(await page.getByRole('button', { name: 'Export progress' }).isVisible(), false);
  assert.equal(await page.locator('.site-chrome').isVisible(), false);
  const paper = page.getByRole('region', { name: 'Printable worksheet' });
  assert.equal(await paper.isVisible(), true);
  const steps = paper.locator('.wsp-step');
  assert.ok(await steps.count() >= 4, 'every step is on paper');
  assert.ok(await paper.locator('.wsp-grid').count() >= 1, 'empty matrices to fill in');
  const cellsText = (await paper.locator('.wsp-grid td').allTextContents()).join('');
  assert.equal(cellsText, '', 'the grids are empty');
  assert.match(await paper.textContent(), /scales by \(2, 2\)/);
  assert.match(await paper.textContent(), /Names:/);
  // the figure of the first step appears as a static picture once the print button prepared it
  await page.emulateMedia({ media: 'screen' });
  await page.evaluate(() => { window.print = () => { window.__printed = true; }; });
  await press(page, 'button', 'Print for pair work');
  await page.waitForFunction(() => window.__printed === true, null, { timeout: 20000 });
  await page.emulateMedia({ media: 'print' });
  const imgs = paper.locator('img.wsp-figure-img');
  assert.ok(await imgs.count() >= 1, 'at least one figure as a picture');
  assert.match(await imgs.first().getAttribute('src'), /^data:image\/png;base64,/);
  if (process.env.TL_SCREENSHOT_ALWAYS) await page.screenshot({ path: path.join(process.env.TL_ARTIFACTS || '.', 'worksheet_print.png'), fullPage: true });
  await page.emulateMedia({ media: 'screen' });
  assert.equal(await page.getByRole('button', { name: 'Check' }).isVisible(), true, 'controls are back on screen');
  lab.expectNoErrors();
});

labTest('a manipulate step is checked from the figure: the wrong turn is named, the right map completes it', '#ws=rotate-about-point', async ({ page, lab }) => {
  await openStep(page, /match the ghost/i);
  const expr = page.getByLabel('M from an expression');
  await expr.focus();
  await page.keyboard.type('T(1,0) R(-90) T(-1,0)');
  await press(page, 'button', 'Check');
  const wrong = await waitText(feedback(page), /Not yet/);
  assert.match(wrong, /direction|clockwise/i, 'the rotation direction is diagnosed');
  await expr.focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('T(1,0) R(90) T(-1,0)');
  assert.equal(await page.getByLabel('M, row 1, column 3').inputValue(), '1', 'the figure shows the typed map');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  assert.match(await page.getByRole('navigation', { name: 'Steps' }).textContent(), /1 of \d+ steps completed/);
  lab.expectNoErrors();
});

labTest('a choice step: options by label, the wrong one explained, the right one completes', '#ws=classes', async ({ page, lab }) => {
  await openStep(page, /./);  // step 1 (explore) — then go to the first choice step with Next
  await press(page, 'button', 'Next step →');
  await page.getByRole('heading', { name: /^Step 2 of/ }).waitFor();
  const options = page.getByRole('group', { name: /Choose/ }).getByRole('radio');
  const n = await options.count();
  assert.ok(n >= 2, 'radio options');
  // try each option with the keyboard until one is right; every wrong one says "Not yet"
  let solved = false;
  for (let k = 0; k < n && !solved; k++) {
    await options.nth(k).focus();
    await page.keyboard.press('Space');
    await press(page, 'button', 'Check');
    const t = await waitText(feedback(page), /Not yet|Correct/);
    solved = /Correct/.test(t);
  }
  assert.ok(solved, 'one option is right');
  assert.match(await page.getByRole('navigation', { name: 'Steps' }).getByRole('link').nth(1).textContent(), /completed/);
  lab.expectNoErrors();
});
