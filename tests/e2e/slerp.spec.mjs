// slerp.spec.mjs — the interpolation figure (#fig=slerp) driven as a person would: presets, typed Euler
// angles and quaternions, the t slider and its typed twin, play/pause, the q vs −q toggle; the numbers
// shown (det and column lengths of the matrix lerp, the arcs) are read and the picture is checked to change.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CANVAS = '.figure-slerp canvas';
const squash = async (loc) => (await loc.innerText()).replace(/\s+/g, '');

figTest('default (two angles move): the matrix lerp is not a rotation, the picture is drawn', '#fig=slerp', async ({ page, lab }) => {
  await waitText(page.locator('.sl-isrot'), /not a rotation/);
  const det = Number((await page.locator('.sl-det').innerText()).replace('det = ', ''));
  assert.ok(det > 0 && det < 0.99, `det ${det}`);
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.015, `drawn (${JSON.stringify(s)})`);
  lab.expectNoErrors();
});

figTest('preset quarter turn at t = 0.5: slerp is Rz(45), the matrix lerp has det 0.5 and columns 0.7071', '#fig=slerp', async ({ page, lab }) => {
  await snap(page, CANVAS, 'two');
  await page.getByLabel('Preset').selectOption({ label: 'A quarter turn about z' });
  await waitText(page.locator('.sl-det'), /^det = 0\.5$/);
  assert.equal(await page.locator('.sl-cols').innerText(), '|columns| = 0.7071, 0.7071, 1');
  assert.ok((await squash(page.locator('.sl-slerp .sl-body'))).includes('[0.707−0.70700.7070.7070001]'), await squash(page.locator('.sl-slerp .sl-body')));
  assert.match(await page.locator('.sl-quat').innerText(), /between them is 90°/);
  assert.ok(await diff(page, CANVAS, 'two') > 0.005, 'the picture changed');
  lab.expectNoErrors();
});

figTest('q vs −q: with −q₂ the sign-keeping path goes the long way, 270°', '#fig=slerp&from=0,0,0&to=0,0,90', async ({ page, lab }) => {
  await waitText(page.locator('.sl-quat'), /same short way/);
  await snap(page, CANVAS, 'short');
  await page.getByLabel(/use −q₂/).check();
  await waitText(page.locator('.sl-quat'), /goes the long way: 270°/);
  assert.equal(await page.locator('.sl-quat').getAttribute('data-arc'), '270');
  // halfway the long way round from 0 to 90 is −135: Rz(−135)
  assert.ok((await squash(page.locator('.sl-slerp .sl-body'))).includes('[−0.7070.7070−0.707−0.7070001]'), await squash(page.locator('.sl-slerp .sl-body')));
  assert.ok(await diff(page, CANVAS, 'short') > 0.002, 'the picture changed');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /flip=1/);
  lab.expectNoErrors();
});

figTest('t: typed, by the slider keys, and by Play / Pause; at t = 1 every method is the end orientation', '#fig=slerp&from=0,0,0&to=0,0,90', async ({ page, lab }) => {
  const typed = page.getByLabel('t typed');
  await typed.fill('1');
  await typed.press('Enter');
  await waitText(page.locator('.sl-isrot'), /a rotation here/);
  assert.equal(await page.locator('.sl-det').innerText(), 'det = 1');
  const range = page.getByLabel('t', { exact: true });
  await range.focus();
  await page.keyboard.press('ArrowLeft');
  assert.equal(await typed.inputValue(), '0.99');
  await snap(page, CANVAS, 'paused');
  const play = page.getByRole('button', { name: 'Play' });
  await play.click();
  await page.waitForTimeout(700);
  await page.getByRole('button', { name: 'Pause' }).click();
  const t = Number(await typed.inputValue());
  assert.ok(t < 0.97, `t moved while playing (${t})`);
  assert.ok(await diff(page, CANVAS, 'paused') > 0.002, 'the picture changed');
  lab.expectNoErrors();
});

figTest('typed ends: a quaternion end works, bad ends are named and the last good ones stay', '#fig=slerp', async ({ page, lab }) => {
  const to = page.getByLabel('To', { exact: true });
  await to.fill('0, 0, 0.7071, 0.7071');
  await to.press('Enter');
  await waitText(page.locator('.sl-quat'), /q₂ = \(0, 0, 0\.7071, 0\.7071\)/);
  await to.fill('1, 2');
  await to.press('Enter');
  await waitText(page.locator('#sl-end-msg'), /^To: write three Euler angles/);
  await to.fill('0, 0, 0, 0');
  await to.press('Enter');
  await waitText(page.locator('#sl-end-msg'), /^To: .*not a rotation.*keeps the last good/);
  assert.match(await page.locator('.sl-quat').innerText(), /q₂ = \(0, 0, 0\.7071, 0\.7071\)/);
  assert.doesNotMatch(await page.locator('.figure-slerp').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});
