// worksheet-notation.spec.mjs — what the lecture worksheets print: equations as a person writes them
// (x' = 2x + y + 1, not "1y" or "+ -3"), and "(the lecture's numbers)" only where variant 1 really is the
// slides' numbers (composition: Scale(2,2), Translate(3,1)), on screen and on paper.
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';
import { waitText } from './worksheet-util.mjs';

labTest('what-is-a-transformation prints x\' = 2x + y + 1, y\' = y + 2: no coefficient 1, no zero term', '#ws=what-is-a-transformation', async ({ page, lab }) => {
  const prompt = await waitText(page.locator('.ws-prompt'), /x' =/);
  assert.match(prompt, /x' = 2x \+ y \+ 1, y' = y \+ 2\./);
  assert.doesNotMatch(prompt, /\b1[xy]|\+ -|0x/);
  lab.expectNoErrors();
});

labTest('"the lecture\'s numbers" is said of composition\'s variant 1 only, on screen and in the print view', '#ws=composition', async ({ page, lab }) => {
  await waitText(page.locator('.ws-variant-label'), /Variant 1 \(the lecture’s numbers\)/);
  assert.match(await page.locator('.wsp-meta').textContent(), /Variant 1 \(the lecture’s numbers\)/);
  for (const id of ['homogeneous', 'rotate-about-point', 'what-is-a-transformation']) {
    await lab.gotoHash(`#ws=${id}`);
    const label = await waitText(page.locator('.ws-variant-label'), /Variant 1/);
    assert.doesNotMatch(label, /lecture/, `${id}: variant 1 is not the slides' numbers`);
    assert.doesNotMatch(await page.locator('.wsp-meta').textContent(), /lecture/, `${id} on paper`);
  }
  lab.expectNoErrors();
});
