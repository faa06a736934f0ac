// ifs-util.mjs — helpers shared by the 2D IFS lab browser tests (ifs.spec.mjs, ifs-io.spec.mjs): read a
// map editor's cell, wait for the progressive render, set the point count, compare two renders.
//
//   editorValue(page, map, k)   the value of the cell labelled "map <map> <k>" (e.g. map 2 a)
//   waitDone(page)              wait until the progressive render has all its points
//   usePoints(page, n)          type `n` into the point-count control and press Enter
//   bigDiff(a, b, thr)          fraction of pixels where some channel differs by more than `thr`

export const editorValue = (page, map, k) => page.getByLabel(`map ${map} ${k}`, { exact: true }).inputValue();
// Wait until the progressive render has all its points (the status carries data-done).
export const waitDone = (page) => page.waitForFunction(() => document.getElementById('ifs-status')?.dataset.done === 'true', null, { timeout: 60000 });
// Type a point count into the iterations control (as a person would) — fewer points, faster tests.
export async function usePoints(page, n) {
  await page.getByLabel('Points (type any number)').fill(String(n));
  await page.getByLabel('Points (type any number)').press('Enter');
}
// Fraction of pixels where some channel differs by more than `thr` (progressive renders on several
// workers differ in the last grey level from run to run; a moved map changes whole regions).
export function bigDiff(a, b, thr = 60) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > thr || Math.abs(a.data[i + 1] - b.data[i + 1]) > thr || Math.abs(a.data[i + 2] - b.data[i + 2]) > thr) n++;
  }
  return n / (a.data.length / 4);
}
