// vectors.spec.mjs — the Points and vectors figure (#fig=vectors) driven as a person would: choose point
// or vector and the operation with the keyboard, move a and b by arrow keys and by dragging, type k; the
// w of the result and what it is are read from the page. The points-vectors worksheet's typed point step
// and its choices check.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff, worldToPage } from './figures_util.mjs';
import { waitText, press, feedback } from './worksheet-util.mjs';

const CANVAS = '.vec-panel canvas';
const result = (page) => page.locator('.vec-result');
const kind = (page) => page.locator('.figure-vectors').getAttribute('data-result-kind');
const radio = (page, group, name) => page.getByRole('group', { name: group }).getByLabel(name);

figTest('default: point (7, 1) + vector (−2, 1.5) = the point (5, 2.5, 1); 2·a ≡ a', '#fig=vectors', async ({ page, lab }) => {
  assert.match(await result(page).innerText(), /^a \+ b = \(5, 2\.5, 1\): a point$/);
  assert.match(await page.locator('.vec-rule').innerText(), /point \+ vector = point: w = 1/);
  assert.equal(await kind(page), 'point');
  // the lecture's (7, 1, 1) ≡ (14, 2, 2)
  assert.match(await page.locator('.vec-same').innerText(), /2·a = \(14, 2, 2\) ≡ \(7, 1, 1\): divide by w = 2 to get the point \(7, 1\)/);
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.02, 'drawn');
  lab.expectNoErrors();
});

figTest('point + point has w = 2: not a valid operation, nothing drawn for it; point − point is a vector', '#fig=vectors', async ({ page, lab }) => {
  await snap(page, CANVAS, 'p+v');
  const b = radio(page, 'b is a', 'point (w = 1)');
  await b.focus();
  await page.keyboard.press('Space');
  await waitText(result(page), /a \+ b = \(5, 2\.5, 2\): w = 2, neither a point nor a vector/);
  assert.match(await page.locator('.vec-rule').innerText(), /point \+ point is not a valid operation: its w is 2/);
  assert.equal(await kind(page), 'undefined');
  assert.ok(await diff(page, CANVAS, 'p+v') > 0.001, 'the drawing changed');
  await radio(page, 'Operation', 'a − b').check();
  await waitText(result(page), /a − b = \(9, -0\.5, 0\): a vector/);
  assert.match(await page.locator('.vec-rule').innerText(), /point − point = vector: w = 0/);
  // vector − point: w = −1
  await radio(page, 'a is a', 'vector (w = 0)').check();
  await waitText(result(page), /w = -1, neither/);
  // vector + vector
  await radio(page, 'b is a', 'vector (w = 0)').check();
  await radio(page, 'Operation', 'a + b').check();
  await waitText(result(page), /a \+ b = \(5, 2\.5, 0\): a vector/);
  lab.expectNoErrors();
});

figTest('a and b move by arrow keys and by dragging; the sum follows', '#fig=vectors', async ({ page, lab }) => {
  const a = page.getByRole('button', { name: /^a at \(7, 1\)/ });
  await a.focus();
  await page.keyboard.press('Shift+ArrowLeft');   // a = (6, 1)
  await waitText(result(page), /a \+ b = \(4, 2\.5, 1\)/);
  const b = page.getByRole('button', { name: /^b at/ });
  const box = await b.boundingBox();
  const to = await worldToPage(page, CANVAS, -1.02, 2.01);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  assert.equal(await page.getByLabel('b (x, y)').inputValue(), '-1, 2');
  await waitText(result(page), /a \+ b = \(5, 3, 1\): a point/);
  lab.expectNoErrors();
});

figTest('k: the same point with any non-zero w; 0 and bad input are refused with a message', '#fig=vectors', async ({ page, lab }) => {
  const k = page.getByLabel('k (the same point with w = k)');
  await k.fill('-1');
  await k.press('Enter');
  await waitText(page.locator('.vec-same'), /-1·a = \(-7, -1, -1\) ≡ \(7, 1, 1\)/);
  await k.fill('0');
  await k.press('Enter');
  await waitText(page.locator('#vec-k-msg'), /k: 0 is not allowed.*keeps k = -1/);
  await k.fill('2*');
  await k.press('Enter');
  await waitText(page.locator('#vec-k-msg'), /^k: /);
  assert.match(await page.locator('.vec-same').innerText(), /-1·a/);
  assert.doesNotMatch(await page.locator('.figure-vectors').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

figTest('worksheet: point + vector typed as (x, y, w); point + point is the invalid one', '#ws=points-vectors&step=4', async ({ page, lab }) => {
  // variant 1: p = (7, 1), v = (−2, 1): p + v = (5, 2, 1); p − v = (9, 0, 1) is named
  await page.getByLabel('x′').fill('9');
  await page.getByLabel('y′').fill('0');
  await page.getByLabel('w′').fill('1');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /That is p − v/);
  await page.getByLabel('x′').fill('5');
  await page.getByLabel('y′').fill('2');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  await press(page, 'button', 'Next step →');
  await page.getByRole('heading', { name: /^Step 5 of/ }).waitFor();
  const group = page.getByRole('group', { name: /Choose one answer/ });
  await group.getByLabel('(11, 6, 1), a point').check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /1 \+ 1 = 2/);
  await group.getByLabel(/\(11, 6, 2\): w = 2/).check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
