// ifs-layout.spec.mjs — the 2D IFS lab's page fits its width: no sideways scroll on a phone (#fig=ifs at
// 390×844) or in the IFS worksheet at 1300×1000 (#ws=ifs, the lab inside a step), and the maps table's
// "used p", "contraction r" and Remove are on screen without scrolling — a table on a wide page, one card
// per map on a narrow one.
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';

// The page's and the table's widths, and where each row's last columns are.
const measure = (page) => page.evaluate(() => {
  const wrap = document.querySelector('.ifs-editor-wrap');
  const rows = [...document.querySelectorAll('#ifs-editor tbody tr')].map((tr) => {
    const r = (sel) => { const b = tr.querySelector(sel).getBoundingClientRect(); return { left: b.left, right: b.right, w: b.width }; };
    return { usedP: r('.ifs-used-p'), contraction: r('.ifs-contraction'), remove: r('.ifs-remove'), p: r('input[data-k="p"]') };
  });
  return {
    scrollWidth: document.documentElement.scrollWidth, innerWidth, wrapScroll: wrap.scrollWidth, wrapClient: wrap.clientWidth,
    wrapRight: wrap.getBoundingClientRect().right, stacked: getComputedStyle(document.querySelector('#ifs-editor tr')).display === 'grid',
    usedText: document.querySelector('.ifs-used-p').textContent, rows,
  };
});

function checkFits(m, what) {
  assert.ok(m.scrollWidth <= m.innerWidth, `${what}: the page is ${m.scrollWidth} px wide in a ${m.innerWidth} px window`);
  assert.ok(m.wrapScroll <= m.wrapClient + 1, `${what}: the table is ${m.wrapScroll} px in a ${m.wrapClient} px box`);
  assert.ok(m.rows.length >= 3);
  for (const [i, r] of m.rows.entries()) {
    for (const k of ['usedP', 'contraction', 'remove', 'p']) {
      assert.ok(r[k].left >= 0 && r[k].right <= Math.min(m.innerWidth, m.wrapRight) + 0.5 && r[k].w > 0, `${what}: map ${i + 1}'s ${k} at ${r[k].left}–${r[k].right}`);
    }
  }
  assert.match(m.usedText, /^\d\.\d{3}$/, 'used p shows a number');
}

const waitTable = (page) => page.waitForFunction(() => document.querySelectorAll('#ifs-editor tbody tr').length >= 3
  && /\d/.test(document.querySelector('.ifs-used-p')?.textContent || ''), null, { timeout: 30000 });

labTest('on a phone (390×844) the IFS lab does not scroll sideways: each map is a card with used p, r and Remove', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await waitTable(page);
  const m = await measure(page);
  checkFits(m, 'phone #fig=ifs');
  assert.ok(m.stacked, 'the rows stack into cards');
  // in a card each coefficient is named beside its field
  assert.ok(await page.locator('#ifs-editor tbody tr').first().locator('.ifs-cell-name', { hasText: /^a$/ }).isVisible());
  await page.getByLabel('map 1 a', { exact: true }).fill('0.1');
  await page.getByLabel('map 1 a', { exact: true }).press('Tab');
  assert.equal(await page.getByLabel('map 1 a', { exact: true }).inputValue(), '0.1');
  lab.expectNoErrors();
}, { viewport: { width: 390, height: 844 } });

labTest('in the IFS worksheet at 1300×1000 the lab fits its step: the whole maps table is visible', '#ws=ifs&step=1', async ({ page, lab }) => {
  await waitTable(page);
  const m = await measure(page);
  checkFits(m, 'worksheet 1300');
  assert.ok(!m.stacked, 'wide enough for the table');
  console.log(`worksheet at 1300 px: the maps table is ${m.wrapClient} px wide, Remove ends at ${m.rows[0].remove.right.toFixed(0)} px`);
  lab.expectNoErrors();
}, { viewport: { width: 1300, height: 1000 } });

labTest('the IFS worksheet on a phone and the lab at 1300 px do not scroll sideways either', '#ws=ifs&step=1', async ({ page, lab }) => {
  await waitTable(page);
  checkFits(await measure(page), 'worksheet phone');
  await page.setViewportSize({ width: 1300, height: 1000 });
  await lab.gotoHash('#fig=ifs&entry=sierpinski');
  await waitTable(page);
  checkFits(await measure(page), 'lab 1300');
  lab.expectNoErrors();
}, { viewport: { width: 390, height: 844 } });
