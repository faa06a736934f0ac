// worksheet-viewing.spec.mjs — the viewing worksheets' step figures (projection3d, camera3d: step-figure3d.js, the
// numbers from the core's wsFigure3d) in the page: every step of projection (7), camera (8) and picking (4) shows
// its figure drawn by the 3D module with a caption and no NaN; on the picking sheet a pixel unprojected with y
// read as a canvas row is named (y_down) and drawn apart from the target, an edit clears the drawn answer
// ("stale") until the next Check, the right near point and ray direction match; and "Print for pair work" puts
// every step's 3D figure on paper as a picture (no "could not be drawn"). Variant 1 numbers: eye (3, 1, 4),
// target (0, 1, 0), fovy 90, aspect 2, near 2, far 10, the pixel (600, 450) of 800 x 600 -> NDC (0.5, 0.5);
// worked by hand: near point eye + 2u + v − 2w = (3.4, 2, 1.2), ray u + v/2 − w = (0.2, 0.5, −1.4).
import assert from 'node:assert/strict';
import { labTest, canvasPixels, pixelDiff } from './harness.mjs';
import { waitText, press, feedback, openStep } from './worksheet-util.mjs';

const SHEETS = { projection: 7, camera: 8, picking: 4 };
const FIG = '.ws-figure .ws3-fig';
const drawn = (page) => page.waitForFunction((sel) => Number(document.querySelector(`${sel} .plot3d`)?.dataset.frames || 0) > 0, FIG, { timeout: 15000 })
  .catch(async () => assert.fail(`no drawn step figure: ${await page.locator('.ws-figure').first().textContent().catch(() => '(none)')}`));
// the share of the canvas that is not background, and its colours (every 4th pixel), computed in the page
const figureStats = (page) => page.$eval(`${FIG} canvas`, (c) => {
  const cv = document.createElement('canvas');
  cv.width = c.width; cv.height = c.height;
  const g = cv.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  const bg = `${d[0]},${d[1]},${d[2]},${d[3]}`;
  const colours = new Set();
  let differ = 0;
  for (let i = 0; i < d.length; i += 16) { const k = `${d[i]},${d[i + 1]},${d[i + 2]},${d[i + 3]}`; colours.add(k); if (k !== bg) differ++; }
  return { colours: colours.size, nonBackground: differ / (d.length / 16) };
});
const answerState = (page, want) => page.waitForFunction(([sel, w]) => document.querySelector(sel)?.dataset.answer === w, [FIG, want], { timeout: 8000 })
  .catch(async () => assert.fail(`the figure's answer is not "${want}": "${await page.locator(FIG).getAttribute('data-answer')}"`));
async function typePoint(page, values) {
  const names = ['x′', 'y′', 'z′', 'w′'].slice(0, values.length);
  for (let k = 0; k < values.length; k++) {
    const cell = page.getByRole('textbox', { name: names[k], exact: true });
    await cell.focus();
    await page.keyboard.press('Control+A');
    await page.keyboard.type(String(values[k]));
  }
}
const check = async (page) => { await press(page, 'button', 'Check'); await waitText(feedback(page), /Correct|Not yet/, 15000); };

labTest('every step of the projection, camera and picking sheets shows its viewing figure, drawn by the 3D module', '#ws=projection&step=1&seed=1', async ({ page, lab }) => {
  const seen = new Set();
  for (const [id, n] of Object.entries(SHEETS)) {
    if (id !== 'projection') await lab.gotoHash(`#ws=${id}&step=1&seed=1`);
    for (let k = 1; k <= n; k++) {
      await page.getByRole('heading', { name: new RegExp(`^Step ${k} of ${n}`) }).waitFor({ timeout: 20000 });
      await drawn(page);
      const name = await page.locator(FIG).getAttribute('data-figure');
      assert.ok(['projection3d', 'camera3d'].includes(name), `${id} step ${k}: a viewing figure (${name})`);
      seen.add(name);
      const st = await figureStats(page);
      assert.ok(st.nonBackground > 0.004 && st.colours > 20, `${id} step ${k}: the canvas is drawn (${JSON.stringify(st)})`);
      const caption = (await page.locator(`${FIG} figcaption`).textContent()) || '';
      assert.ok(caption.length > 40, `${id} step ${k}: a caption (${caption})`);
      assert.doesNotMatch(await page.locator(FIG).textContent(), /NaN|Infinity|undefined|could not be drawn/, `${id} step ${k}`);
      if (k < n) await press(page, 'button', 'Next step →');
    }
  }
  assert.deepEqual([...seen].sort(), ['camera3d', 'projection3d']);
  lab.expectNoErrors();
});

labTest('picking: y as a canvas row is named and drawn apart, an edit clears the drawn answer, the right near point and ray match; print draws the 3D figures', '#ws=picking&step=2&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 2 of 4/ }).waitFor({ timeout: 20000 });
  await drawn(page);
  const before = await canvasPixels(page, `${FIG} canvas`);
  await typePoint(page, ['3.4', '0', '1.2']);   // 450 read as a row from the top: y_ndc = -0.5
  await check(page);
  assert.equal(await feedback(page).getAttribute('data-mistake'), 'y_down');
  await answerState(page, 'differs');
  await waitText(page.locator(`${FIG} .ws3-diff`), /2 away from the target/);
  const wrong = await canvasPixels(page, `${FIG} canvas`);
  assert.ok(pixelDiff(before, wrong) > 0.0005, `the answer and the target are drawn (${pixelDiff(before, wrong)})`);
  // an edit: the drawn answer goes, and the figure says why
  await page.getByRole('textbox', { name: 'y′', exact: true }).focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('2');
  await answerState(page, 'stale');
  await waitText(page.locator(`${FIG} .ws3-diff`), /changed your answer after Check/);
  const cleared = await canvasPixels(page, `${FIG} canvas`);
  assert.ok(pixelDiff(before, cleared) < 0.001, `the picture is the step's again (${pixelDiff(before, cleared)})`);
  await check(page);
  await waitText(feedback(page), /Correct/);
  await answerState(page, 'match');

  await openStep(page, /ray through the pixel/i);
  await drawn(page);
  await typePoint(page, ['2', '5', '-14', '0']);   // 10 d: any positive multiple
  await check(page);
  await waitText(feedback(page), /Correct/);
  await answerState(page, 'match');

  // the paper version: every step's 3D figure as a picture, no error text
  await page.evaluate(() => { window.print = () => { window.__printed = true; }; });
  await press(page, 'button', 'Print for pair work');
  await page.waitForFunction(() => window.__printed === true, null, { timeout: 30000 });
  await page.emulateMedia({ media: 'print' });
  const paper = page.getByRole('region', { name: 'Printable worksheet' });
  const imgs = paper.locator('img.wsp-figure-img');
  assert.equal(await imgs.count(), 4, 'the four figures are on paper');
  // each picture is the drawn figure, not a blank WebGL buffer: a share of its pixels is not the background
  const drawnShare = await imgs.evaluateAll((list) => Promise.all(list.map(async (img) => {
    await img.decode();
    const cv = document.createElement('canvas');
    cv.width = img.naturalWidth; cv.height = img.naturalHeight;
    const g = cv.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, cv.width, cv.height).data;
    let differ = 0;
    for (let i = 0; i < d.length; i += 16) if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2] || d[i + 3] !== d[3]) differ++;
    return differ / (d.length / 16);
  })));
  for (const [k, share] of drawnShare.entries()) assert.ok(share > 0.004, `step ${k + 1}'s printed figure is drawn (${share})`);
  assert.doesNotMatch(await paper.textContent(), /could not be drawn|use “Print for pair work”/);
  await page.emulateMedia({ media: 'screen' });
  lab.expectNoErrors();
});
