// rodrigues.spec.mjs — the Rodrigues figure (#fig=rodrigues) driven as a person would: type k, α and v,
// turn the axis with the arrow keys on its tip, drag the tip of v, read the three terms (matrices and
// vectors) and the check that they add up to R, and see the 3D picture change.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CANVAS = '.figure-rodrigues canvas';
const squash = async (loc) => (await loc.innerText()).replace(/\s+/g, '');
const row = (page, id) => page.locator(`.rod-vectors tr[data-term="${id}"] td`);

async function typeVector(page, legend, values) {
  const box = page.getByRole('group', { name: legend });
  const inputs = box.getByRole('textbox');
  for (let i = 0; i < values.length; i++) {
    await inputs.nth(i).fill(String(values[i]));
    await inputs.nth(i).press('Enter');
  }
}

figTest('default: k = (1, 1, 1) normalized, α = 60°, the three terms add up to R, the picture is drawn', '#fig=rodrigues', async ({ page, lab }) => {
  await waitText(page.locator('.rod-k-unit'), /k normalized: \(0\.5774, 0\.5774, 0\.5774\)/);
  assert.equal(await page.locator('.rod-check').getAttribute('data-agree'), 'true');
  assert.match(await page.locator('.rod-check').innerText(), /add up to R\. det R = 1/);
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.015, `drawn (${JSON.stringify(s)})`);
  lab.expectNoErrors();
});

figTest('typed: a quarter turn about z acting on v = (1, 0, 1): each term as a vector and as a matrix', '#fig=rodrigues', async ({ page, lab }) => {
  await snap(page, CANVAS, 'before');
  await typeVector(page, 'Axis k', [0, 0, 2]);
  const a = page.getByLabel('α (degrees) typed');
  await a.fill('90');
  await a.press('Enter');
  await typeVector(page, 'Vector v', [1, 0, 1]);
  await waitText(page.locator('.rod-k-unit'), /k normalized: \(0, 0, 1\)/);
  await waitText(row(page, 'rv'), /^\(0, 1, 1\)$/);
  assert.equal(await row(page, 'cos').innerText(), '(0, 0, 0)');
  assert.equal(await row(page, 'par').innerText(), '(0, 0, 1)');    // the part along k stays
  assert.equal(await row(page, 'perp').innerText(), '(0, 1, 0)');   // k × v = y
  assert.equal(await row(page, 'sum').innerText(), '(0, 1, 1)');
  assert.ok((await squash(page.locator('.rod-t-cross'))).endsWith('[0−10100000]'), await squash(page.locator('.rod-t-cross')));
  assert.ok((await squash(page.locator('.rod-t-axis'))).endsWith('[000000001]'));
  assert.equal(await page.locator('.rod-check').getAttribute('data-agree'), 'true');
  assert.ok(await diff(page, CANVAS, 'before') > 0.005, 'the picture changed');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /k=0,0,2&a=90&v=1,0,1/);
  lab.expectNoErrors();
});

figTest('a zero axis is refused at the k field; the last good picture stays', '#fig=rodrigues', async ({ page, lab }) => {
  await typeVector(page, 'Axis k', [0, 0, 0]);
  await waitText(page.locator('#rod-k-msg'), /^Axis k: .*no direction.*keeps the last good axis/);
  // the fields were entered one by one: the last good axis is (0, 0, 1) (kx and ky were 0 already)
  assert.match(await page.locator('.rod-k-unit').innerText(), /k normalized: \(0, 0, 1\)/);
  await page.getByLabel('kx').fill('2*');
  await page.getByLabel('kx').press('Enter');
  await waitText(page.locator('#rod-k-msg'), /^Axis k, kx: /);
  const body = await page.locator('.figure-rodrigues').innerText();
  assert.doesNotMatch(body, /NaN|Infinity/);
  lab.expectNoErrors();
});

figTest('keys: the tip of k turns with the arrow keys, α with the slider; R v follows and the picture changes', '#fig=rodrigues&k=0,0,1&a=90&v=1,0,0', async ({ page, lab }) => {
  await waitText(row(page, 'rv'), /^\(0, 1, 0\)$/);
  await snap(page, CANVAS, 'start');
  const tip = page.getByRole('button', { name: /^tip of the axis k/ });
  await tip.focus();
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');   // 30° about y: k = (sin 30, 0, cos 30)
  await waitText(page.locator('.rod-k-unit'), /k normalized: \(0\.5, 0, 0\.866\)/);
  assert.notEqual(await row(page, 'rv').innerText(), '(0, 1, 0)');
  assert.equal(await page.getByLabel('kx').inputValue(), '0.5');
  const range = page.getByLabel('α (degrees)', { exact: true });
  await range.focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.getByLabel('α (degrees) typed').inputValue(), '91');
  assert.ok(await diff(page, CANVAS, 'start') > 0.005, 'the picture changed');
  lab.expectNoErrors();
});

figTest('drag: the tip of v follows the pointer; its typed fields and R v follow', '#fig=rodrigues&k=0,1,0&a=90&v=1,0,0', async ({ page, lab }) => {
  await waitText(row(page, 'rv'), /^\(0, 0, -1\)$/);
  await snap(page, CANVAS, 'start');
  const tip = page.getByRole('button', { name: /^tip of the vector v/ });
  const box = await tip.boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 20, y - 30, { steps: 4 });
  await page.mouse.move(x - 40, y - 60, { steps: 4 });
  await page.mouse.up();
  const vy = Number(await page.getByLabel('vy').inputValue());
  assert.ok(vy > 0.2, `v moved up (vy = ${vy})`);
  assert.notEqual(await row(page, 'rv').innerText(), '(0, 0, -1)');
  assert.equal(await page.locator('.rod-check').getAttribute('data-agree'), 'true');
  assert.ok(await diff(page, CANVAS, 'start') > 0.005, 'the picture changed');
  // the arrow keys on v: Page Up raises z
  await tip.focus();
  const z0 = Number(await page.getByLabel('vz').inputValue());
  await page.keyboard.press('PageUp');
  assert.ok(Math.abs(Number(await page.getByLabel('vz').inputValue()) - (z0 + 0.1)) < 2e-4);
  lab.expectNoErrors();
});

figTest('the deep link: 120° about (1, 1, 1) takes x to y', '#fig=rodrigues&k=1,1,1&a=120&v=1,0,0', async ({ page, lab }) => {
  await waitText(row(page, 'rv'), /^\(0, 1, 0\)$/);
  assert.ok((await squash(page.locator('.rod-t-r'))).endsWith('[001100010]'), await squash(page.locator('.rod-t-r')));
  lab.expectNoErrors();
});

figTest('a bad deep link is named and the defaults are used', '#fig=rodrigues&k=0,0,0&a=9999', async ({ page, lab }) => {
  await waitText(page.locator('.rod-problem'), /k=0,0,0 is not an axis.*a=9999 is not an angle/);
  await waitText(page.locator('.rod-k-unit'), /0\.5774/);
  lab.expectNoErrors();
});
