// interpret.spec.mjs — the Two readings figure (#fig=interpret): the lecture's M = T(−1,−1) S(0.5) R(45)
// T(1,1) played one factor at a time, right to left on the object and left to right on the frame; the
// partial products read from the page; buttons, the slider's keys and a mouse drag of the slider; both
// readings meet at M; the second line N and M⁻¹ and how they relate; the worksheet's blind pictures.
import assert from 'node:assert/strict';
import { figTest as labTest, stats, snap, diff } from './figures_util.mjs';
import { waitText, press, feedback } from './worksheet-util.mjs';

const numbers = (text) => (text.replace(/−\s*/g, '-').match(/-?\d+(\.\d+)?/g) || []).map(Number);
const OBJ = '.interpret-object', FRM = '.interpret-frame';
// the 2×3 top of the partial product shown in a panel (the last 9 numbers of its MathML)
async function partial(page, panel) { return numbers(await page.locator(`${panel} .interpret-math`).innerText()).slice(-9); }
const step = (page) => page.locator('.figure-interpret').getAttribute('data-step');

labTest('step by step: P = the last k factors (object), F = the first k (frame), shown at every step', '#fig=interpret', async ({ page, lab }) => {
  assert.equal(await step(page), '0');
  assert.deepEqual(await partial(page, OBJ), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  await snap(page, `${OBJ} canvas`, 's0');
  await press(page, 'button', 'Next ▶');
  assert.match(await page.locator(`${OBJ} .interpret-partial`).innerText(), /P = T\(1,1\) =/);
  assert.match(await page.locator(`${FRM} .interpret-partial`).innerText(), /F = T\(−1,−1\) =/);
  assert.deepEqual(await partial(page, OBJ), [1, 0, 1, 0, 1, 1, 0, 0, 1]);
  assert.deepEqual(await partial(page, FRM), [1, 0, -1, 0, 1, -1, 0, 0, 1]);
  await press(page, 'button', 'Next ▶');
  assert.equal(await step(page), '2');
  // R(45) T(1,1) on the object; T(−1,−1) S(0.5) for the frame
  assert.deepEqual(await partial(page, OBJ), [0.7071, -0.7071, 0, 0.7071, 0.7071, 1.4142, 0, 0, 1]);
  assert.deepEqual(await partial(page, FRM), [0.5, 0, -1, 0, 0.5, -1, 0, 0, 1]);
  assert.match(await page.locator(`${OBJ} .interpret-note`).innerText(), /moved by T\(1,1\), then R\(45\); its corner \(1, 1\) is at \(0, 2\.83\)/);
  assert.match(await page.locator(`${FRM} .interpret-note`).innerText(), /origin o = \(-1, -1\), axes u = \(0\.5, 0\), v = \(0, 0\.5\)/);
  // the applied factors are marked: the last two on the object side, the first two on the frame side
  assert.deepEqual(await page.locator(`${OBJ} .interpret-chip.is-on`).allTextContents(), ['R(45)', 'T(1,1)']);
  assert.deepEqual(await page.locator(`${FRM} .interpret-chip.is-on`).allTextContents(), ['T(−1,−1)', 'S(0.5)']);
  assert.ok(await diff(page, `${OBJ} canvas`, 's0') > 0.002, 'the object moved');
  await press(page, 'button', '◀ Back');
  assert.equal(await step(page), '1');
  lab.expectNoErrors();
});

labTest('keyboard on the slider: End plays all four factors; both readings show the same M·p', '#fig=interpret', async ({ page, lab }) => {
  const slider = page.getByRole('slider', { name: 'Factors applied' });
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await step(page), '1');
  await page.keyboard.press('End');
  assert.equal(await step(page), '4');
  const a = await partial(page, OBJ), b = await partial(page, FRM);
  assert.deepEqual(a, b, 'P = F = M after all factors');
  // M = T(−1,−1) S(0.5) R(45) T(1,1): M·(1,1) = (−1, −1 + √2)
  assert.deepEqual(a.slice(0, 6), [0.3536, -0.3536, -1, 0.3536, 0.3536, -0.2929]);
  assert.equal(await page.locator(OBJ).getAttribute('data-corner'), await page.locator(FRM).getAttribute('data-corner'));
  assert.match(await page.locator('.interpret-status').innerText(), /both readings show M·p, the same picture/);
  assert.equal(await page.getByRole('button', { name: 'Next ▶' }).isDisabled(), true);
  await page.keyboard.press('Home');
  assert.equal(await step(page), '0');
  lab.expectNoErrors();
});

labTest('dragging the slider with the mouse steps through the factors', '#fig=interpret', async ({ page, lab }) => {
  const slider = page.getByRole('slider', { name: 'Factors applied' });
  const box = await slider.boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 4, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.75, y, { steps: 6 });
  assert.equal(await step(page), '3');
  await page.mouse.move(box.x + box.width - 2, y, { steps: 4 });
  await page.mouse.up();
  assert.equal(await step(page), '4');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /seq=lecture&at=4/);
  lab.expectNoErrors();
});

labTest('the second line N and M⁻¹: the core says which products are the identity', '#fig=interpret&seq=second&at=1', async ({ page, lab }) => {
  assert.equal(await step(page), '1');
  assert.match(await page.locator(`${FRM} .interpret-partial`).innerText(), /F = T\(1,1\) =/);
  assert.equal(await page.locator('.rel-minv').getAttribute('data-identity'), 'true');
  assert.equal(await page.locator('.rel-nm').getAttribute('data-identity'), 'false');
  assert.equal(await page.locator('.rel-nw').getAttribute('data-identity'), 'true');
  assert.match(await page.locator('.rel-nm').innerText(), /not M⁻¹: N·M ≠ I/);
  // choosing M⁻¹ and playing it to the end: the letter's corner goes where M⁻¹ sends (1, 1)
  await page.getByLabel('Sequence').selectOption('inverse');
  assert.equal(await step(page), '0');
  await press(page, 'button', 'End ▶▶');
  const m = await partial(page, OBJ);
  assert.deepEqual(m.slice(0, 6), [1.4142, 1.4142, 1.8284, -1.4142, 1.4142, -1]);
  lab.expectNoErrors();
});

labTest('a bad link is said; blind pictures name no reading and differ', '#fig=interpret&seq=nope&at=9', async ({ page, lab }) => {
  const note = page.locator('.interpret-problems');
  await waitText(note, /seq=nope is not a sequence/);
  assert.match(await note.innerText(), /at=9 is not a step from 0 to 4/);
  for (const reading of ['object', 'frame']) {
    await page.goto(lab.url(`#fig=interpret&seq=lecture&reading=${reading}&at=2&blind=1`));
    await page.waitForFunction(() => window.transformlabReady === true);
    const text = await page.locator('.figure-interpret').innerText();
    assert.doesNotMatch(text, /Transform the (object|frame)|right to left|left to right/i, `${reading}: the reading is not named`);
    assert.equal(await page.getByRole('slider').count(), 0);
    assert.ok((await stats(page, '.interpret-only canvas')).colours > 10);
    if (reading === 'object') await snap(page, '.interpret-only canvas', 'object');
    else assert.ok(await diff(page, '.interpret-only canvas', 'object') > 0.002, 'the two readings look different at step 2');
  }
  lab.expectNoErrors();
});

labTest('worksheet frames step 5: the frame picture is the frame reading', '#ws=frames&step=5&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /Which reading is this/ }).waitFor();
  await page.getByLabel(/^transform the object/).check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Not yet/);
  await page.getByLabel(/^transform the frame/).check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
