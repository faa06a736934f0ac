// worksheet-manipulate.spec.mjs — the manipulate figure has the controls its prompts promise: a rotation
// knob (slider + degrees field) that turns the square about the image of (0,0), handles whose snapping to
// quarter units is visible and can be switched off, and a (0,0) handle that slides the whole square. With
// them a 30° variant of "Match the ghost" (rotate-about-point) can be matched within the 0.05 tolerance.
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';
import { waitText, press, feedback, openStep } from './worksheet-util.mjs';

const cellValue = async (page, r, c) => Number((await page.getByLabel(`M, row ${r}, column ${c}`).inputValue()).replace('−', '-'));

// world -> page coordinates of the step's plot (its data-view is x0,x1,y0,y1)
async function toPage(page) {
  const { view, box } = await page.$eval('.ws-step .plot', (p) => {
    const r = p.querySelector('canvas').getBoundingClientRect();
    return { view: p.dataset.view.split(',').map(Number), box: { left: r.left, top: r.top, w: r.width, h: r.height } };
  });
  const [x0, x1, y0, y1] = view;
  return ([x, y]) => [box.left + ((x - x0) / (x1 - x0)) * box.w, box.top + ((y1 - y) / (y1 - y0)) * box.h];
}

async function drag(page, from, to) {
  const map = await toPage(page);
  const [ax, ay] = map(from), [bx, by] = map(to);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move((ax + bx) / 2, (ay + by) / 2, { steps: 3 });
  await page.mouse.move(bx, by, { steps: 3 });
  await page.mouse.up();
}

// The variant of rotate-about-point whose angle is 30° (read from the prompt, so a change of the
// generator shows up as a clear failure, not as a silently easier test).
async function openThirtyDegrees(page, lab) {
  for (let seed = 2; seed <= 12; seed++) {
    await lab.gotoHash(`#ws=rotate-about-point&seed=${seed}`);
    await openStep(page, /match the ghost/i);
    const prompt = await waitText(page.locator('.ws-step'), /rotated by \d+°/);
    if (/rotated by 30°/.test(prompt)) return seed;
  }
  assert.fail('no variant of rotate-about-point with a 30° rotation among seeds 2..12');
}

labTest('manipulate: the rotation knob turns the square about the image of (0,0); its degrees field takes a typed angle', '#ws=rotate-about-point', async ({ page, lab }) => {
  await openStep(page, /match the ghost/i);
  const knob = page.getByRole('slider', { name: /Rotation knob/ });
  assert.equal(await knob.count(), 1, 'the figure has a rotation knob');
  await knob.focus();
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
  assert.ok(Math.abs(await cellValue(page, 1, 1) - Math.cos(Math.PI / 6)) < 1e-3, 'the arrow keys turned the square by 30°');
  assert.ok(Math.abs(await cellValue(page, 2, 1) - 0.5) < 1e-3);
  assert.equal(await cellValue(page, 1, 3), 0, 'the image of (0,0) stays at the origin');
  const field = page.getByLabel(/^Angle \(°\)/);
  await field.fill('90');
  await field.press('Enter');
  assert.ok(Math.abs(await cellValue(page, 1, 1)) < 1e-3 && Math.abs(await cellValue(page, 2, 1) - 1) < 1e-3, 'typed 90° turns to R(90)');
  assert.equal(await knob.inputValue(), '90', 'the knob follows the typed angle');
  await field.fill('ninety');
  await field.press('Enter');
  await waitText(page.locator('.wsf-knob-error'), /not a number of degrees/);
  assert.ok(Math.abs(await cellValue(page, 2, 1) - 1) < 1e-3, 'a bad angle keeps the last good turn');
  lab.expectNoErrors();
});

labTest('manipulate: a 30° ghost is matched with the knob and a free drag; with "Snap to ¼" the corner lands on quarter units and misses', '#ws=rotate-about-point', async ({ page, lab }) => {
  await openThirtyDegrees(page, lab);
  const snap = page.getByRole('checkbox', { name: /Snap to ¼/ });
  assert.equal(await snap.isChecked(), true, 'snapping is on, and says so');
  const field = page.getByLabel(/^Angle \(°\)/);
  await field.fill('30');
  await field.press('Enter');
  // the ghost: R(30) about the square's corner c = (1, 0); its (0,0) corner is c − R(30) c
  const c = Math.cos(Math.PI / 6), s = 0.5;
  const o = [1 - c, -s];   // (0.134, −0.5)
  await drag(page, [0, 0], o);
  assert.equal(await cellValue(page, 1, 3), 0.25, 'snapped to a quarter unit');
  assert.equal(await cellValue(page, 2, 3), -0.5);
  assert.ok(Math.abs(await cellValue(page, 1, 1) - c) < 1e-3, 'dragging the image of (0,0) slides the square: the turn stays');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Not yet/);
  await snap.uncheck();
  await drag(page, [0.25, -0.5], o);
  assert.ok(Math.abs(await cellValue(page, 1, 3) - o[0]) < 0.03, `free drag: ${await cellValue(page, 1, 3)} vs ${o[0]}`);
  assert.ok(Math.abs(await cellValue(page, 2, 3) - o[1]) < 0.03);
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
