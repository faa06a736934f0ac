// decompose.spec.mjs — Classify's decompositions figure, driven as a student would: open the panel
// (keyboard), step the SVD with the step slider's arrow keys, move the marked point with its field's
// arrow keys and by dragging in the picture, switch to polar and eigen with the radio buttons; the
// numbers on the page are checked against the factors it states (computed here independently).
// The lecture's R(45)·S(1,2)·R(−45) reads as a scale along a diagonal; the inverse through the SVD;
// decomp= deep links and their bad case; the module is fetched only when asked for.
import assert from 'node:assert/strict';
import { figTest as labTest, stats, plotProjector } from './figures_util.mjs';
import { waitText, feedback, press } from './worksheet-util.mjs';

const num = (s) => Number(s.replace('−', '-'));
// the last "(x, y)" of a line ("after diag(2, 1): (1.73, 0.5)" -> [1.73, 0.5])
const pt = (text) => { const m = [...text.matchAll(/\((-?[\d.]+), (-?[\d.]+)\)/g)].pop(); return m ? [num(m[1]), num(m[2])] : null; };
const near = (a, b, what) => assert.ok(Math.abs(a[0] - b[0]) <= 0.011 && Math.abs(a[1] - b[1]) <= 0.011, `${what}: ${a} vs ${b}`);
const rot = (deg, [x, y]) => { const t = (deg * Math.PI) / 180; return [Math.cos(t) * x - Math.sin(t) * y, Math.sin(t) * x + Math.cos(t) * y]; };
const items = (page) => page.locator('.dc-images li').allInnerTexts();
const fetched = (page) => page.evaluate(() => performance.getEntriesByType('resource').filter((e) => e.name.endsWith('decompose-figure.js')).length);
// "A = R(α°) · diag(σ1, σ2) · R(β°)" -> [α, σ1, σ2, β]
async function svdFactors(page) {
  const t = await page.locator('.dc-formula').innerText();
  const m = /R\((-?[\d.]+)°\) · diag\((-?[\d.]+), (-?[\d.]+)\) · R\((-?[\d.]+)°\)/.exec(t.replace(/−/g, '-'));
  assert.ok(m, t);
  return m.slice(1).map(Number);
}

labTest('SVD step by step: the unit circle through R(β), diag(σ1, σ2), R(α); the point x followed by keyboard and drag', '#fig=classify&m=R(30) S(2,1)', async ({ page, lab }) => {
  assert.equal(await fetched(page), 0, 'the decompositions are not fetched until asked for');
  await page.getByRole('button', { name: 'Show the decompositions step by step' }).focus();
  await page.keyboard.press('Enter');
  await page.locator('.decomp-figure').waitFor();
  assert.equal(await fetched(page), 1);
  const [alpha, s1, s2, beta] = await svdFactors(page);
  assert.deepEqual([s1, s2], [2, 1]);
  // the step slider: Home = the unit circle, then one factor per arrow key, right to left
  const step = page.getByRole('slider', { name: 'Step of the decomposition' });
  await step.focus();
  await page.keyboard.press('Home');
  assert.equal(await page.locator('.dc-step-out').innerText(), 'the unit circle');
  const circle = await stats(page, '.plot-decomp canvas');
  await page.keyboard.press('ArrowRight');
  assert.match(await page.locator('.dc-step-out').innerText(), /^after R\(/);
  await page.keyboard.press('ArrowRight');
  assert.match(await page.locator('.dc-step-out').innerText(), /^after diag\(2, 1\)/);
  await page.keyboard.press('ArrowRight');
  assert.match(await page.locator('.dc-step-out').innerText(), /= A$/);
  assert.ok((await stats(page, '.plot-decomp canvas')).nonBackground > circle.nonBackground, 'the ellipse is drawn over the circle');

  // the point x after each factor agrees with the stated factors, and the last is A·x
  const check = async (deg) => {
    const x = [Math.cos((deg * Math.PI) / 180), Math.sin((deg * Math.PI) / 180)];
    const a = rot(beta, x), b = [s1 * a[0], s2 * a[1]], c = rot(alpha, b);
    const t = await items(page);
    near(pt(t[0]), x, 'x');
    near(pt(t[1]), a, 'after R(β)');
    near(pt(t[2]), b, 'after diag');
    near(pt(t[3]), c, 'after R(α)');
    near(c, rot(30, [2 * x[0], x[1]]), 'A·x = R(30)·S(2,1)·x');
  };
  await check(30);
  const angle = page.getByLabel('Angle of the marked point x on the unit circle, in degrees');
  await angle.focus();
  await page.keyboard.press('ArrowUp');
  assert.equal(await angle.inputValue(), '35');
  await check(35);
  // drag in the picture: x follows the pointer's direction from the origin (straight up: 90°)
  const toPage = await plotProjector(page, '.plot-decomp');
  const [px, py] = toPage([1, 0]), [qx, qy] = toPage([0, 1.5]);
  await page.mouse.move(px, py);
  await page.mouse.down();
  await page.mouse.move(qx, qy, { steps: 5 });
  await page.mouse.up();
  assert.equal(await angle.inputValue(), '90');
  await check(90);
  // a typed angle beyond double precision, or beyond ±3600°, keeps the last good one
  for (const bad of ['1e999', '1e99', '-3605']) {
    await angle.fill(bad);
    assert.equal(await angle.getAttribute('aria-invalid'), 'true', bad);
    await check(90);
  }
  await angle.fill('-3600');   // the limit itself is taken (the same point as 0°)
  assert.equal(await angle.getAttribute('aria-invalid'), null);
  await check(0);
  assert.doesNotMatch(await page.locator('.decomp-figure').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

labTest('the lecture\'s R(45) S(1,2) R(−45) reads as a scale along a diagonal; inverse through the SVD; polar and eigen', '#fig=classify&m=R(45) S(1,2) R(-45)&decomp=svd', async ({ page, lab }) => {
  await page.locator('.decomp-figure').waitFor();
  // [3/2 −1/2; −1/2 3/2]: (−1, 1) is doubled, (1, 1) kept
  assert.equal(await page.locator('.dc-words').innerText(),
    'A is symmetric: a scale by 2 along the 135° direction and by 1 along the 45° direction.');
  const [alpha, s1, s2, beta] = await svdFactors(page);
  assert.deepEqual([s1, s2], [2, 1]);
  const inv = await page.locator('.dc-inverse').innerText();
  const m = /A⁻¹ = R\((-?[\d.]+)°\) · diag\(([\d.]+), ([\d.]+)\) · R\((-?[\d.]+)°\)/.exec(inv.replace(/−/g, '-'));
  assert.ok(m, inv);
  assert.deepEqual(m.slice(1).map(Number), [-beta, 0.5, 1, -alpha]);
  // the inverse's factors undo A: A⁻¹·A·(1, 0) = (1, 0)
  const Ax = rot(alpha, ((v) => [s1 * v[0], s2 * v[1]])(rot(beta, [1, 0])));
  near(rot(-beta, ((v) => [v[0] / s1, v[1] / s2])(rot(-alpha, Ax))), [1, 0], 'A⁻¹·A·e1');

  // polar (arrow keys in the radio group): no rotation, P = A
  await page.getByRole('radio', { name: 'SVD' }).focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.getByRole('radio', { name: 'Polar' }).isChecked(), true);
  assert.match(await page.locator('.dc-formula').innerText(), /^A = Q · P: first the symmetric stretch P, then the rotation Q by 0°/);
  assert.equal(await page.getByRole('slider', { name: 'Step of the decomposition' }).getAttribute('max'), '2');
  const t = await items(page);
  near(pt(t[1]), pt(t[2]), 'Q = I: after Q the point stays where P put it');
  // eigen: λ = 2 along ±(−1, 1)/√2 and 1 along ±(1, 1)/√2
  await page.keyboard.press('ArrowRight');
  const f = await page.locator('.dc-formula').innerText();
  assert.match(f.replace(/−/g, '-'), /λ[₁₂] = 2 along \((-0\.71, 0\.71|0\.71, -0\.71)\)/);
  assert.match(f.replace(/−/g, '-'), /λ[₁₂] = 1 along \((0\.71, 0\.71|-0\.71, -0\.71)\)/);
  assert.equal(await page.locator('.decomp-figure .plot-label', { hasText: '= 2·v' }).count(), 1);
  lab.expectNoErrors();
});

labTest('a rotation has no real eigenvector; a singular M has no inverse through the SVD (σ2 = 0)', '#fig=classify&m=R(30)&decomp=eigen', async ({ page, lab }) => {
  await page.locator('.decomp-figure').waitFor();
  assert.match(await page.locator('.dc-formula').innerText(), /complex: A turns every direction, so no real eigenvector is drawn/);
  assert.equal(await page.locator('.decomp-figure .plot-label', { hasText: '·v' }).count(), 0);
  await page.getByLabel('M from an expression').fill('S(0,1)');
  assert.match(await page.locator('.dc-inverse').innerText(), /σ2 = 0: it flattens the plane onto a line, so it has no inverse/);
  await page.getByRole('radio', { name: 'SVD' }).check();
  assert.match(await page.locator('.dc-formula').innerText(), /diag\(1, 0\)/);
  assert.doesNotMatch(await page.locator('.figure-classify').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

labTest('a bad decomp= is named and ignored: Classify shows with the panel closed', '#fig=classify&decomp=lu', async ({ page, lab }) => {
  assert.match(await page.locator('#route-message').innerText(), /decomp=lu is not one of svd,polar,eigen/);
  assert.equal(await page.locator('.decomp-figure').count(), 0);
  assert.equal(await page.getByRole('button', { name: 'Show the decompositions step by step' }).isVisible(), true);
  lab.expectNoErrors();
});

// The worksheet's steps (worksheets/decompositions.json, variant 1: the lecture's R(45)·S(1,2)·R(−45)).
async function typeExpression(page, text) {
  const box = page.getByLabel('Your answer as a transform expression');
  await box.focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
}

labTest('worksheet: inverting through the SVD refuses inv(), names the left-to-right mistake, takes R(45) S(1,1/2) R(-45)', '#ws=decompositions&step=6', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /Step 6 of 6/ }).waitFor();
  await typeExpression(page, 'inv(R(45) S(1,2) R(-45))');
  await waitText(feedback(page), /inverse yourself/);
  await typeExpression(page, 'R(-45) S(1,1/2) R(45)');   // the factors reversed but the order of reading wrong
  await waitText(feedback(page), /order|first/i);
  await typeExpression(page, 'R(45) S(1,1/2) R(-45)');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});

labTest('worksheet: the lecture\'s matrix reads as a scale by 2 along the 135° direction; (−1, 1) goes to (−2, 2)', '#ws=decompositions&step=3', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /Step 3 of 6/ }).waitFor();
  await page.getByLabel('x′', { exact: true }).fill('-1');
  await page.getByLabel('y′', { exact: true }).fill('1');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /left to right|R\(−45\)/);
  await page.getByLabel('x′', { exact: true }).fill('-2');
  await page.getByLabel('y′', { exact: true }).fill('2');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  // the reading in words
  await press(page, 'button', /Next step/);
  await page.getByRole('heading', { name: /Step 4 of 6/ }).waitFor();
  await press(page, 'radio', /a scale by 2 along the 45° direction$/, 'Space');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /keeps its length/);
  await press(page, 'radio', /a scale by 2 along the 135° direction, and by 1 along the 45° direction/, 'Space');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
