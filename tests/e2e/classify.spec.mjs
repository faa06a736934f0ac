// classify.spec.mjs — the Classify figure: the class readout, the preserved properties and the
// nested-classes picture highlighting where the typed matrix falls.
import assert from 'node:assert/strict';
import { figTest as labTest, stats, snap, diff } from './figures_util.mjs';

const falls = (page) => page.$$eval('svg.nested [data-region].falls', (gs) => gs.map((g) => g.dataset.region));
const contains = (page) => page.$$eval('svg.nested [data-region].contains', (gs) => gs.map((g) => g.dataset.region).sort());
const prop = (page, name) => page.locator('.props li', { hasText: new RegExp(`^${name}$`) }).getAttribute('class');

labTest('default R(30) S(2,1) is linear: affine highlighted, the linear band on, properties listed', '#fig=classify', async ({ page, lab }) => {
  assert.match(await page.locator('.class-name').innerText(), /^Linear/);
  assert.deepEqual(await falls(page), ['affine']);
  assert.deepEqual(await contains(page), ['projective']);
  assert.equal(await page.$eval('svg.nested .band', (b) => b.classList.contains('on')), true);
  assert.equal(await prop(page, 'parallel lines'), 'yes');
  assert.equal(await prop(page, 'angles'), 'no');
  assert.equal(await prop(page, 'the origin'), 'yes');
  const s = await stats(page, '.plot-classify canvas');
  assert.ok(s.colours > 20 && s.nonBackground > 0.05);
  lab.expectNoErrors();
});

labTest('choosing "rigid" highlights rigid; lengths preserved; the figure changes', '#fig=classify', async ({ page, lab }) => {
  await snap(page, '.plot-classify canvas', 'before');
  await page.getByRole('button', { name: 'rigid', exact: true }).click();
  assert.match(await page.locator('.class-name').innerText(), /^Rigid/);
  assert.deepEqual(await falls(page), ['rigid']);
  assert.deepEqual(await contains(page), ['affine', 'projective', 'similarity']);
  assert.equal(await page.$eval('svg.nested .band', (b) => b.classList.contains('on')), false);  // T(2,1) moves the origin
  assert.equal(await prop(page, 'lengths'), 'yes');
  assert.ok(await diff(page, '.plot-classify canvas', 'before') > 0.002);
  lab.expectNoErrors();
});

labTest('a typed projective matrix falls in projective only: parallel lines not kept', '#fig=classify', async ({ page, lab }) => {
  await page.getByLabel('M, row 3, column 1', { exact: true }).fill('1/4');
  assert.match(await page.locator('.class-name').innerText(), /^Projective/);
  assert.deepEqual(await falls(page), ['projective']);
  assert.equal(await prop(page, 'parallel lines'), 'no');
  assert.equal(await prop(page, 'straight lines'), 'yes');
  assert.ok((await stats(page, '.plot-classify canvas')).nonBackground > 0.05);
  lab.expectNoErrors();
});

labTest('a reflection is flagged and orientation is not preserved', '#fig=classify&m=Rey', async ({ page, lab }) => {
  assert.match(await page.locator('.class-name').innerText(), /^Rigid, with a reflection/);
  assert.equal(await prop(page, 'orientation'), 'no');
  lab.expectNoErrors();
});

labTest('a singular matrix is in none of the groups and says so', '#fig=classify&m=S(0,1)', async ({ page, lab }) => {
  assert.match(await page.locator('.class-name').innerText(), /not invertible/);
  assert.deepEqual(await falls(page), []);
  assert.match(await page.locator('svg.nested desc').textContent(), /not invertible/);
  lab.expectNoErrors();
});
