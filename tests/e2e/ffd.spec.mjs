// ffd.spec.mjs — #fig=ffd driven as a person would: drag a control point with the pointer and see the house change
// and the FFD's bend measure become > 0 while the affine and projective ones stay 0; move a corner point with the
// arrow keys (the homography follows); type one; a bad typed value refused; reset; a 4 x 4 lattice; a bad link
// named; the phone layout (the panels stacked, no horizontal scroll).
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CF = '.ff-ffd canvas', CA = '.ff-aff canvas', CP = '.ff-proj canvas';
const bendOf = async (page, cls) => {
  const t = await page.locator(`.ff-${cls}-bend`).innerText();
  const m = /straight line: (-?[\d.e-]+)/.exec(t);
  assert.ok(m, t);
  return Number(m[1]);
};
const cells = async (page, cls) => (await page.locator(`table.ff-m-${cls} td`).allInnerTexts()).map((t) => t.trim());

figTest('ffd: drag, keys and typing move control points, straight lines bend only under the FFD, reset, lattice size, phone', '#fig=ffd', async ({ page, lab }) => {
  await waitText(page.locator('.ff-f-bend'), /straight line: 0 /);
  for (const sel of [CF, CA, CP]) {
    const s = await stats(page, sel);
    assert.ok(s.colours > 5 && s.nonBackground > 0.01, `${sel} drawn (${JSON.stringify(s)})`);
  }
  assert.equal(await page.getByRole('button', { name: /^control point P/ }).count(), 9, 'a 3 x 3 lattice');
  await snap(page, CF, 'f0');

  // drag the middle control point P(1, 1) = (2, 2) with the pointer
  const h = page.getByRole('button', { name: 'control point P(1, 1)' });
  const b = await h.boundingBox();
  const x0 = b.x + b.width / 2, y0 = b.y + b.height / 2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x0 + 10 * k, y0 - 6 * k);
  await page.mouse.up();
  const bent = await bendOf(page, 'f');
  assert.ok(bent > 0.05, `the FFD bends straight lines after the drag: ${bent}`);
  assert.equal(await bendOf(page, 'a'), 0);
  assert.equal(await bendOf(page, 'p'), 0);
  assert.ok(await diff(page, CF, 'f0') > 0.01, 'the deformed house changed');
  assert.equal(await page.getByLabel('The selected control point').inputValue(), '4', 'the dragged point is selected');
  const px = Number(await page.locator('#ff-p-0').inputValue()), py = Number(await page.locator('#ff-p-1').inputValue());
  assert.ok(px > 2.1 && py > 2.05, `P(1, 1) moved right and up: (${px}, ${py})`);
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /#fig=ffd&n=3&p=1,1,/);

  // the keyboard: the top right corner P(2, 2) = (4, 4) three steps left; the homography follows, the affine map does not
  const affBefore = await cells(page, 'a'), projBefore = await cells(page, 'p');
  await snap(page, CP, 'p0');
  const corner = page.getByRole('button', { name: 'control point P(2, 2)' });
  await corner.focus();
  for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowLeft');
  assert.equal(await page.locator('#ff-p-0').inputValue(), '3.7');
  assert.equal(await page.locator('#ff-p-1').inputValue(), '4');
  assert.deepEqual(await cells(page, 'a'), affBefore, 'the affine map uses P(0, 0), P(2, 0), P(0, 2) only');
  assert.notDeepEqual(await cells(page, 'p'), projBefore, 'the homography follows the fourth corner');
  assert.ok(await diff(page, CP, 'p0') > 0.003, 'the projective picture changed');
  assert.equal(await bendOf(page, 'p'), 0, 'the homography still keeps lines straight');

  // typed: P(0, 0) to (0.5, -0.25); the affine map's translation is now (0.5, -0.25)
  await page.getByLabel('The selected control point').selectOption('0');
  const tx = page.getByRole('group', { name: 'The selected point' }).getByLabel('x', { exact: true });
  const ty = page.getByRole('group', { name: 'The selected point' }).getByLabel('y', { exact: true });
  await tx.fill('1/2'); await tx.press('Enter');
  await ty.fill('-0.25'); await ty.press('Enter');
  const aff = await cells(page, 'a');
  assert.equal(aff[2], '0.5');
  assert.equal(aff[5], '-0.25');
  // bad typed values: refused, named, the last good kept
  await tx.fill('abc'); await tx.press('Enter');
  await waitText(page.locator('#ff-p-msg'), /^The selected point, x: .*keeps \(0\.5, -0\.25\)/);
  await tx.fill('1e9'); await tx.press('Enter');
  await waitText(page.locator('#ff-p-msg'), /outside/);
  assert.equal((await cells(page, 'a'))[2], '0.5');
  assert.doesNotMatch(await page.locator('.figure-ffd').innerText(), /NaN|Infinity/);

  // reset: everything straight again
  await page.getByRole('button', { name: 'Reset the lattice' }).click();
  await waitText(page.locator('.ff-f-bend'), /straight line: 0 /);
  assert.ok(await diff(page, CF, 'f0') < 0.002, 'the reset lattice draws the undisturbed house');

  // a 4 x 4 lattice (degree 3): 16 handles
  await page.getByLabel('The lattice').selectOption('4');
  assert.equal(await page.getByRole('button', { name: /^control point P/ }).count(), 16);
  const inner = page.getByRole('button', { name: 'control point P(1, 2)' });
  await inner.focus();
  await page.keyboard.press('Shift+ArrowDown');
  assert.ok(await bendOf(page, 'f') > 0.01, 'a moved inner point of the 4 x 4 lattice bends lines');

  // a bad link, in the same page
  await page.evaluate(() => { location.hash = '#fig=ffd&n=7&p=1,1,3,3'; });
  await waitText(page.locator('.ff-problem'), /n=7 is not a lattice size/);
  assert.ok(await bendOf(page, 'f') > 0, 'p=1,1,3,3 is used on the default 3 x 3 lattice');

  // the phone: stacked panels, no horizontal scroll
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const m = await page.evaluate(() => ({ sw: document.documentElement.scrollWidth, iw: innerWidth,
    xs: [...document.querySelectorAll('.ff-panel')].map((e) => Math.round(e.getBoundingClientRect().x)) }));
  assert.ok(m.sw <= m.iw, `the page is ${m.sw} px wide in a ${m.iw} px window`);
  assert.equal(new Set(m.xs).size, 1, `the panels are stacked: ${m.xs}`);
  const s = await stats(page, CF);
  assert.ok(s.nonBackground > 0.01, `drawn on the phone (${JSON.stringify(s)})`);
  lab.expectNoErrors();
});
