// hierarchy.spec.mjs — the hierarchy figure (#fig=hierarchy) driven as a person would: Step / Back / Run
// through the skeleton's program with the keyboard, reading the highlighted line and the stack's depth;
// a joint slider turns a limb; "one transform per part" moves the upper arm alone; RPI's scene graph preset
// shows T(1, 0.5, 0)·S(2) equal to the stack's matrix. Pixels are checked to change.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CANVAS = '.figure-hierarchy canvas';
const squash = async (loc) => (await loc.innerText()).replace(/\s+/g, '');
const data = (page, key) => page.locator('.figure-hierarchy').getAttribute(`data-${key}`);

figTest('the whole skeleton: 14 parts drawn, the stack empty at the end', '#fig=hierarchy', async ({ page, lab }) => {
  await waitText(page.locator('.hi-where'), /^Statement (\d+) of \1 ran: pop$/);
  assert.equal(await data(page, 'drawn'), '14');
  assert.equal(await data(page, 'depth'), '0');
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.02, `drawn (${JSON.stringify(s)})`);
  lab.expectNoErrors();
});

figTest('Step / Back with the keyboard: the line is highlighted, push deepens the stack, draw adds a part', '#fig=hierarchy', async ({ page, lab }) => {
  await page.getByRole('button', { name: 'Start' }).click();
  await waitText(page.locator('.hi-where'), /Nothing has run yet/);
  assert.equal(await data(page, 'drawn'), '0');
  await snap(page, CANVAS, 'empty');
  const stepButton = page.getByRole('button', { name: 'Step' });
  await stepButton.focus();
  await page.keyboard.press('Enter');          // translate 0 10 0
  await waitText(page.locator('.hi-program li[aria-current="step"]'), /^translate 0 10 0$/);
  assert.ok((await squash(page.locator('.hi-stack li.hi-top'))).endsWith('[10000101000100001]'), await squash(page.locator('.hi-stack li.hi-top')));
  await page.keyboard.press('Enter');          // draw torso
  await waitText(page.locator('.hi-program li[aria-current="step"]'), /^draw torso$/);
  assert.equal(await data(page, 'drawn'), '1');
  assert.ok(await diff(page, CANVAS, 'empty') > 0.005, 'the torso appeared');
  await page.keyboard.press('Enter');          // push
  assert.equal(await data(page, 'depth'), '1');
  assert.equal(await page.locator('.hi-stack li').count(), 2);
  await page.getByRole('button', { name: 'Back' }).press('Enter');
  assert.equal(await data(page, 'depth'), '0');
  await page.getByRole('button', { name: 'Run' }).click();
  assert.equal(await data(page, 'drawn'), '14');
  lab.expectNoErrors();
});

figTest('a joint slider turns the limb; one transform per part: the shoulder moves the upper arm only', '#fig=hierarchy', async ({ page, lab }) => {
  await waitText(page.locator('.hi-where'), /ran: pop$/);
  await snap(page, CANVAS, 'rest');
  const shoulder = page.getByLabel(/^left shoulder/);
  await shoulder.focus();
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');
  assert.ok(await diff(page, CANVAS, 'rest') > 0.003, 'the arm turned');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /pose=shoulder_l:30/);
  await page.getByLabel(/one transform per part/).check();
  await snap(page, CANVAS, 'flat');
  await shoulder.focus();
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');
  await waitText(page.locator('.hi-note'), /This edit moved 1 part; in the hierarchy the same joint change moves 3\./);
  assert.equal(await data(page, 'moved'), '1');
  assert.equal(await data(page, 'moved-hierarchy'), '3');
  assert.ok(await diff(page, CANVAS, 'flat') > 0.002, 'the upper arm turned');
  lab.expectNoErrors();
});

figTest('RPI scene graph: T(1, 0.5, 0)·S(2) equals the sphere\'s matrix from the stack', '#fig=hierarchy', async ({ page, lab }) => {
  await page.getByLabel('Scene', { exact: true }).selectOption('rpi');
  await waitText(page.locator('.hi-equal'), /They are equal/);
  assert.ok((await squash(page.locator('.hi-rpi'))).includes('[20010200.500200001]'), await squash(page.locator('.hi-rpi')));
  assert.equal(await data(page, 'drawn'), '1');
  const s = await stats(page, CANVAS);
  assert.ok(s.nonBackground > 0.02, 'the sphere is drawn');
  lab.expectNoErrors();
});

figTest('the deep link: step=3 is inside the first push; a bad link is named', '#fig=hierarchy&step=3&pose=elbow_q:10', async ({ page, lab }) => {
  await waitText(page.locator('.hi-where'), /^Statement 3 of \d+ ran: push$/);
  assert.equal(await data(page, 'depth'), '1');
  await waitText(page.locator('.hi-problem'), /“elbow_q” is not a joint/);
  lab.expectNoErrors();
});
