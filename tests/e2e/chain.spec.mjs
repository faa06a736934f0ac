// chain.spec.mjs — Compose with more than two factors, driven as a student would: the lecture's order
// example as a preset; "Add a third factor" (keyboard), reorder and remove factors with their buttons,
// type a factor (a bad one keeps the last good matrix), drag the marked point and step it with the arrow
// keys; the running product P_k and the image after each factor are read from the page. The chain module
// is fetched only when asked for; chain= deep links and their bad cases.
import assert from 'node:assert/strict';
import { figTest as labTest, stats, plotProjector } from './figures_util.mjs';

const images = (page) => page.locator('.chain-image').allInnerTexts();
const fetched = (page) => page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.endsWith('compose-chain.js')).length);

labTest('the CS184 order example: R(45)·T(1,0) against T(1,0)·R(45), as a preset', '#fig=compose', async ({ page, lab }) => {
  await page.getByRole('button', { name: 'R(45)·T(1,0) vs T(1,0)·R(45)' }).click();
  assert.equal(await page.getByRole('heading', { name: 'First T, then R' }).count(), 1);
  assert.equal(await page.getByRole('heading', { name: 'First R, then T' }).count(), 1);
  assert.match(await page.locator('.panel-a .product-math').textContent(), /^R·T=/);
  // R(45)·T(1,0): (1,1) -> (2,1) -> (0.71, 2.12); T(1,0)·R(45): (1,1) -> (0, 1.41) -> (1, 1.41)
  assert.match(await page.locator('.panel-a .mapping').innerText(), /\(1, 1\) ↦ \(0\.71, 2\.12\)/);
  assert.match(await page.locator('.panel-b .mapping').innerText(), /\(1, 1\) ↦ \(1, 1\.41\)/);
  assert.equal(await fetched(page), 0, 'the chain editor is not fetched for two factors');
  lab.expectNoErrors();
});

labTest('a third factor from the keyboard; reorder, remove, add and type factors; running product right to left', '#fig=compose', async ({ page, lab }) => {
  await page.getByRole('button', { name: 'Add a third factor…' }).focus();
  await page.keyboard.press('Enter');
  await page.locator('.compose-chain').waitFor();
  assert.equal(await fetched(page), 1);
  // S(2,2) acts first, then T(3,1), then the added R(90): (1,1) -> (2,2) -> (5,3) -> (-3,5)
  assert.deepEqual(await page.locator('.chain-expr').evaluateAll((xs) => xs.map((x) => x.value)), ['S(2,2)', 'T(3,1)', 'R(90)']);
  assert.deepEqual(await images(page), ['after F1: p ↦ (2, 2)', 'after F2: p ↦ (5, 3)', 'after F3: p ↦ (-3, 5)']);
  assert.match(await page.locator('.chain-product').innerText(), /^M = F3·F2·F1 = R\(90\) · T\(3,1\) · S\(2,2\)/);
  const math = await page.locator('.chain-running li').nth(2).locator('math').textContent();
  assert.match(math, /^P3=F3·F2·F1/);
  assert.ok((await stats(page, '.plot-chain canvas')).nonBackground > 0.05);

  // R(90) acts earlier (before T): (2,2) -> (-2,2) -> (1,3)
  await page.getByRole('button', { name: 'Act earlier: Factor 3 (acts 3rd)' }).focus();
  await page.keyboard.press('Enter');
  assert.deepEqual(await images(page), ['after F1: p ↦ (2, 2)', 'after F2: p ↦ (-2, 2)', 'after F3: p ↦ (1, 3)']);
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Act earlier: Factor 2 (acts 2nd)', 'the focus follows the moved factor');

  // remove S(2,2): R(90) then T(3,1): (1,1) -> (-1,1) -> (2,2)
  await page.getByRole('button', { name: 'Remove: Factor 1 (acts 1st)' }).click();
  assert.deepEqual(await images(page), ['after F1: p ↦ (-1, 1)', 'after F2: p ↦ (2, 2)']);

  // add a factor (the identity, focused) and type S(2): (2,2) -> (4,4)
  await page.getByRole('button', { name: 'Add a factor' }).click();
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Factor 3 (acts 3rd)');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('S(2)');
  assert.deepEqual((await images(page)).slice(-1), ['after F3: p ↦ (4, 4)']);
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /chain=S\(2\)%3BT\(3%2C1\)%3BR\(90\)/);

  // a bad factor says why and keeps its last good matrix
  await page.getByLabel('Factor 3 (acts 3rd)', { exact: true }).fill('S(2) Q(1)');
  assert.notEqual(await page.locator('.chain-error').nth(2).innerText(), '');
  assert.equal(await page.getByLabel('Factor 3 (acts 3rd)', { exact: true }).getAttribute('aria-invalid'), 'true');
  assert.deepEqual((await images(page)).slice(-1), ['after F3: p ↦ (4, 4)']);
  assert.doesNotMatch(await page.locator('.compose-chain').innerText(), /NaN|Infinity/);

  // back to two factors: the two editors again, the chain gone
  await page.getByRole('button', { name: 'Back to two factors' }).click();
  assert.equal(await page.locator('.compose-chain').count(), 0);
  assert.equal(await page.locator('.compose-layout').isVisible(), true);
  lab.expectNoErrors();
});

labTest('chain= deep link: the lecture order R(45)·T(1,0); drag the marked point, then step it with arrow keys', '#fig=compose&chain=R(45);T(1,0)', async ({ page, lab }) => {
  await page.locator('.compose-chain').waitFor();
  assert.deepEqual(await images(page), ['after F1: p ↦ (2, 1)', 'after F2: p ↦ (0.71, 2.12)']);
  const toPage = await plotProjector(page, '.plot-chain');
  const [x, y] = toPage([1, 1]);
  const [x2, y2] = toPage([0, 1]);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x2, y2, { steps: 6 });
  await page.mouse.up();
  assert.equal(await page.getByLabel('Marked point p, x', { exact: true }).inputValue(), '0');
  // p = (0, 1): T -> (1, 1), R(45) -> (0, 1.41)
  assert.deepEqual(await images(page), ['after F1: p ↦ (1, 1)', 'after F2: p ↦ (0, 1.41)']);
  const py = page.getByLabel('Marked point p, y', { exact: true });
  await py.focus();
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');   // y: 1 -> 0
  assert.deepEqual(await images(page), ['after F1: p ↦ (1, 0)', 'after F2: p ↦ (0.71, 0.71)']);
  lab.expectNoErrors();
});

for (const [bad, says] of [['R(45);;T(1,0)', /no factor at position 2/], ['R(45;T(1,0)', /unbalanced brackets/],
  ['I;I;I;I;I;I;I;I;I', /9 factors, more than 8/]]) {
  labTest(`a bad chain= (${bad}) is named and ignored: the two-factor figure shows`, `#fig=compose&chain=${encodeURIComponent(bad)}`, async ({ page, lab }) => {
    assert.match(await page.locator('#route-message').innerText(), says);
    assert.match(await page.locator('#route-message').innerText(), /chain=/);
    assert.equal(await page.locator('.compose-chain').count(), 0);
    assert.equal(await page.getByRole('heading', { name: 'First S, then T' }).count(), 1);
    lab.expectNoErrors();
  });
}

labTest('a chain= factor the core refuses is named in its row; the others still compose', '#fig=compose&chain=S(2);Q(1)', async ({ page, lab }) => {
  await page.locator('.compose-chain').waitFor();
  assert.notEqual(await page.locator('.chain-error').first().innerText(), '');
  assert.deepEqual(await images(page), ['after F1: p ↦ (1, 1)', 'after F2: p ↦ (2, 2)']);
  assert.equal(await page.getByRole('button', { name: 'Add a factor' }).isEnabled(), true);
  lab.expectNoErrors();
});

labTest('a double click on "Add a third factor…" opens one chain, not two', '#fig=compose', async ({ page, lab }) => {
  await page.getByRole('button', { name: 'Add a third factor…' }).dblclick();
  await page.locator('.compose-chain').first().waitFor();
  await page.waitForTimeout(300);
  assert.equal(await page.locator('.compose-chain').count(), 1);
  assert.equal(await page.locator('.plot-chain').count(), 1);
  lab.expectNoErrors();
});
