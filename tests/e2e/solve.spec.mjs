// solve.spec.mjs — the Solve figure (#fig=solve) driven as a person would: drag a target with the mouse,
// move points with the arrow keys, type coordinates, switch affine/projective by keyboard, read the
// solved matrix off the page (its MathML) and compare it with the native tool (`transformlab solve`);
// degenerate points named and marked on the figure with the last good matrix kept; the "solve it another
// way" step checked by the core. And the four-points worksheet's step 1, answered with this figure.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { labTest } from './harness.mjs';
import { waitText, press, feedback } from './worksheet-util.mjs';

const BIN = process.env.TL_BINARY;
if (!BIN) throw new Error('TL_BINARY must be set (ctest sets it)');
// The native solve of pairs [[x, y, u, v], …]: 9 numbers, rows first.
const nativeSolve = (pairs) => JSON.parse(execFileSync(BIN, ['solve', '--json', ...pairs.map(([x, y, u, v]) => `${x},${y}->${u},${v}`)],
  { encoding: 'utf8' })).matrix.flat();

const fig = (page) => page.locator('.figure-solve');
// the matrix as the page shows it: the <mn> entries of the MathML, rows first
async function shownMatrix(page) {
  const t = await fig(page).locator('.solve-math mtable mtd').allTextContents();
  return t.map((s) => Number(s.replace(/\s/g, '').replace('−', '-')));
}
function close(a, b, tol, what) {
  assert.equal(a.length, 9, `${what}: 9 entries shown, got ${JSON.stringify(a)}`);
  for (let i = 0; i < 9; i++) assert.ok(Math.abs(a[i] - b[i]) <= tol, `${what}: entry ${i} is ${a[i]}, expected ${b[i]} (${JSON.stringify(a)} vs ${JSON.stringify(b)})`);
}
const handle = (page, re) => fig(page).getByRole('button', { name: re });
async function centre(locator) {
  const b = await locator.boundingBox();
  return [b.x + b.width / 2, b.y + b.height / 2];
}
const field = (page, name) => fig(page).getByLabel(name, { exact: true });
async function typeInto(page, name, text) {
  await field(page, name).focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
}

labTest('solve: drag a target with the mouse, the matrix is solved live and matches the native solver', '#fig=solve', async ({ page, lab }) => {
  await page.waitForSelector('.figure-solve .plot[data-view]');
  // the default: the unit square onto the rectangle (1,2) (3,2) (3,5) (1,5): T(1,2) S(2,3)
  close(await shownMatrix(page), [2, 0, 1, 0, 3, 2, 0, 0, 1], 1e-9, 'default');
  // p3′ is at (3, 5) and p2′ at (3, 2): 3 units apart on screen give the scale
  const p3 = await centre(handle(page, /^Target point p3′/));
  const p2 = await centre(handle(page, /^Target point p2′/));
  const unit = (p2[1] - p3[1]) / 3;
  assert.ok(unit > 10, `a unit is ${unit} px`);
  await page.mouse.move(p3[0], p3[1]);
  await page.mouse.down();
  await page.mouse.move(p3[0] + unit * 0.5, p3[1] - unit * 0.5, { steps: 4 });
  await page.mouse.move(p3[0] + unit, p3[1] - unit, { steps: 4 });
  await page.mouse.up();
  assert.equal(await field(page, 'Target point 3, x').inputValue(), '4');
  assert.equal(await field(page, 'Target point 3, y').inputValue(), '6');
  const want = nativeSolve([[0, 0, 1, 2], [1, 0, 3, 2], [1, 1, 4, 6], [0, 1, 1, 5]]);
  close(await shownMatrix(page), want, 6e-5, 'after the drag');
  await waitText(fig(page).locator('.solve-why'), /M is projective/);
  assert.match(await handle(page, /^Target point p3′/).getAttribute('aria-label'), /\(4, 6\)/);
  lab.expectNoErrors();
});

labTest('solve: arrow keys move a focused point, typed fields take arithmetic, a bad field keeps the last good matrix', '#fig=solve', async ({ page, lab }) => {
  await page.waitForSelector('.figure-solve .plot[data-view]');
  // keyboard: p1′ (1, 2) four steps right (0.25 each) → (2, 2)
  await handle(page, /^Target point p1′/).focus();
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  assert.equal(await field(page, 'Target point 1, x').inputValue(), '2');
  close(await shownMatrix(page), nativeSolve([[0, 0, 2, 2], [1, 0, 3, 2], [1, 1, 3, 5], [0, 1, 1, 5]]), 6e-5, 'after the keys');
  // Shift+arrow: the fine step
  await page.keyboard.press('Shift+ArrowUp');
  assert.equal(await field(page, 'Target point 1, y').inputValue(), '2.05');
  await page.keyboard.press('Shift+ArrowDown');
  // typed: target 3 x = 7/2
  await typeInto(page, 'Target point 3, x', '7/2');
  const typedWant = nativeSolve([[0, 0, 2, 2], [1, 0, 3, 2], [1, 1, 3.5, 5], [0, 1, 1, 5]]);
  close(await shownMatrix(page), typedWant, 6e-5, 'after typing 7/2');
  // a bad value: named, marked invalid, the matrix stays
  await typeInto(page, 'Target point 3, y', '5+');
  assert.equal(await field(page, 'Target point 3, y').getAttribute('aria-invalid'), 'true');
  await waitText(fig(page).locator('.solve-field-error'), /Target point 3, y “5\+”/);
  close(await shownMatrix(page), typedWant, 6e-5, 'after a bad field');
  // typed key by key: 5, 50 and 500 solve as they come; 5000 is beyond the limit and is refused
  await typeInto(page, 'Target point 3, y', '5000');
  await waitText(fig(page).locator('.solve-field-error'), /Target point 3, y: 5000 is outside the plane/);
  close(await shownMatrix(page), nativeSolve([[0, 0, 2, 2], [1, 0, 3, 2], [1, 1, 3.5, 500], [0, 1, 1, 5]]), 6e-5, 'after a value beyond the limit');
  const text = await fig(page).innerText();
  assert.doesNotMatch(text, /NaN|Infinity/);
  lab.expectNoErrors();
});

labTest('solve: degenerate points are named and marked on the figure, the last good matrix stays', '#fig=solve', async ({ page, lab }) => {
  await page.waitForSelector('.figure-solve .plot[data-view]');
  const status = fig(page).locator('.solve-status');
  // three of four sources on a line: p3 to (2, 0), with p1 (0, 0) and p2 (1, 0); (2, 1) still solves
  await typeInto(page, 'Source point 3, x', '2');
  await waitText(status, /maps the 4 source points/);
  const good = await shownMatrix(page);
  close(good, nativeSolve([[0, 0, 1, 2], [1, 0, 3, 2], [2, 1, 3, 5], [0, 1, 1, 5]]), 6e-5, 'p3 at (2, 1)');
  await typeInto(page, 'Source point 3, y', '0');
  await waitText(status, /Three of the four source points, p1, p2 and p3, lie on one line/);
  assert.equal(await fig(page).getAttribute('data-degenerate'), 'source:collinear:1,2,3');
  assert.equal(await fig(page).getAttribute('data-solved'), 'no');
  close(await shownMatrix(page), good, 1e-9, 'kept while degenerate');
  await waitText(fig(page).locator('.solve-why'), /keeps the last matrix/);
  // two sources at one place
  await typeInto(page, 'Source point 3, x', '1');
  await typeInto(page, 'Source point 3, y', '1');
  await waitText(status, /maps the 4 source points/);
  await typeInto(page, 'Source point 2, x', '0');
  await waitText(status, /Source points p1 and p2 are at the same place/);
  await typeInto(page, 'Source point 2, x', '1');
  // three targets on a line (their sources are not): p3′ to (5, 2), on the line of p1′ (1, 2), p2′ (3, 2)
  await typeInto(page, 'Target point 3, y', '2');
  await typeInto(page, 'Target point 3, x', '5');
  await waitText(status, /Target points p1′, p2′ and p3′ lie on one line/);
  // affine mode (keyboard): three collinear sources
  await typeInto(page, 'Target point 3, x', '3');
  await typeInto(page, 'Target point 3, y', '5');
  const affine = fig(page).getByRole('radio', { name: /^Affine/ });
  await affine.focus();
  await page.keyboard.press('Space');
  await waitText(status, /maps the 3 source points/);
  assert.equal(await fig(page).getByRole('radio', { name: /^Projective/ }).isChecked(), false, 'one mode at a time');
  assert.equal(await field(page, 'Target point 4, x').isDisabled(), true, 'the fourth target is computed in affine mode');
  await typeInto(page, 'Source point 3, x', '2');
  await typeInto(page, 'Source point 3, y', '2');
  await typeInto(page, 'Source point 2, y', '1');
  await waitText(status, /The three source points p1, p2 and p3 lie on one line/);
  assert.doesNotMatch(await fig(page).innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

labTest('solve: the second step checks the other technique (T, R, S factors) with the core', '#fig=solve', async ({ page, lab }) => {
  await page.waitForSelector('.figure-solve .plot[data-view]');
  const input = fig(page).getByRole('textbox', { name: 'The same map, built the other way' });
  const verdict = fig(page).locator('.solve-other-verdict');
  await input.focus();
  await page.keyboard.type('S(2,3) T(1,2)');
  await page.keyboard.press('Enter');
  await waitText(verdict, /Not yet/);
  assert.equal(await verdict.getAttribute('data-status'), 'bad');
  await input.fill('');
  await input.focus();
  await page.keyboard.type('T(1,2) S(2,3)');
  await press(fig(page), 'button', 'Check the other way');
  await waitText(verdict, /Same map: both techniques give M/);
  // a typed matrix is the other technique too
  await input.fill('[2 0 1; 0 3 2; 0 0 1]');
  await press(fig(page), 'button', 'Check the other way');
  await waitText(verdict, /Same map/);
  lab.expectNoErrors();
});

labTest('four-points step 1: the figure has handles; moving only p3′ onto the goal (keyboard) is checked correct', '#ws=four-points&step=1&seed=1', async ({ page, lab }) => {
  await page.waitForSelector('.ws-step .figure-solve .plot[data-view]');
  const step = page.locator('.ws-step');
  // the lecture's variant: the goal is (sx, sy) = (2, 3); every target starts on its source
  assert.match(await step.innerText(), /goal \(2, 3\)/);
  await press(step, 'button', 'Check');
  await waitText(feedback(page), /Not yet/);
  await handle(page, /^Target point p3′/).focus();
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');   // 1 → 2
  for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowUp');      // 1 → 3
  await press(step, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  close(await shownMatrix(page), nativeSolve([[0, 0, 0, 0], [1, 0, 1, 0], [1, 1, 2, 3], [0, 1, 0, 1]]), 6e-5, 'step 1');
  lab.expectNoErrors();
});

labTest('four-points step 1: dragging p3′ onto the goal with the mouse is checked correct', '#ws=four-points&step=1&seed=1', async ({ page, lab }) => {
  await page.waitForSelector('.ws-step .figure-solve .plot[data-view]');
  await page.locator('.ws-step .figure-solve .plot').scrollIntoViewIfNeeded();
  const from = await centre(handle(page, /^Target point p3′/));
  const p2 = await centre(handle(page, /^Target point p2′/));
  const unit = p2[1] - from[1];   // p3′ (1, 1) above p2′ (1, 0)
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(from[0] + unit, from[1] - 2 * unit, { steps: 6 });
  await page.mouse.up();
  await press(page.locator('.ws-step'), 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
