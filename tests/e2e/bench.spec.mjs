// bench.spec.mjs — web/bench.html runs to the end and reports positive, finite figures in
// window.benchResult and in a table; the four 3D figures' drag rates are printed side by side (with the
// load average), and each redrew once per dragged frame. Not a timed test: the figures are printed (next to the native
// `transformlab bench --json`, run right after, so they are measured side by side), never asserted.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import { labTest } from './harness.mjs';

const FIG3D = ['rotate3d', 'rodrigues', 'slerp', 'hierarchy', 'camera'];

labTest('bench.html reports chaos-game throughput, preview fps, cube fps and the rotations figure while dragged', '', async ({ page, lab }) => {
  // wait for the end, but stop at once on a page error (a broken module never sets benchDone)
  const t0 = Date.now();
  while (!(await page.evaluate(() => window.benchDone === true))) {
    const fatal = lab.errors.filter((e) => e.startsWith('pageerror'));
    if (fatal.length) throw new Error(`bench.html failed:\n${fatal.join('\n')}`);
    if (Date.now() - t0 > 280000) throw new Error('bench.html did not finish within 280 s');
    await page.waitForTimeout(500);
  }
  const r = await page.evaluate(() => window.benchResult);
  assert.equal(r.error, undefined, `the benchmark failed: ${r.error}`);
  for (const k of ['wasm_one_walker_mpts', 'wasm_engine_mpts', 'wasm_engine_single_mpts', 'preview_fps', 'preview_frame_ms',
    'cubes_fps', 'engine_vs_one_walker', ...FIG3D.flatMap((f) => [`${f}_drag_fps`, `${f}_step_ms`])]) {
    assert.equal(typeof r[k], 'number', k);
    assert.ok(Number.isFinite(r[k]) && r[k] > 0, `${k} = ${r[k]}`);
  }
  // each 3D figure redrew once per dragged frame (at least every frame but the first; never twice a frame)
  for (const f of FIG3D) assert.ok(r[`${f}_drag_draws`] >= 59 && r[`${f}_drag_draws`] <= 62, `${f}: ${r[`${f}_drag_draws`]} redraws for 60 moves`);
  for (const f of FIG3D.slice(1)) assert.ok(Number.isFinite(r[`${f}_orbit_fps`]) && r[`${f}_orbit_fps`] > 0, `${f}_orbit_fps`);
  assert.equal(r.cubes_count, 160000);
  assert.ok(r.preview_points_per_frame >= 200000);
  const rows = await page.locator('#bench-table tbody tr').count();
  assert.ok(rows >= 10, `table rows: ${rows}`);
  assert.match(await page.locator('#bench-table').textContent(), /wasm_engine_mpts/);
  console.log('window.benchResult = ' + JSON.stringify(r, null, 1));
  const load = os.loadavg().map((x) => x.toFixed(2)).join(' ');
  console.log(`3D figures while dragged, side by side (fps; load average ${load}): `
    + FIG3D.map((f) => `${f} ${r[`${f}_drag_fps`].toFixed(1)}${r[`${f}_orbit_fps`] ? ` (view turned ${r[`${f}_orbit_fps`].toFixed(1)})` : ''}, step ${r[`${f}_step_ms`].toFixed(2)} ms`).join('; '));
  if (process.env.TL_BINARY) {
    const native = JSON.parse(execFileSync(process.env.TL_BINARY, ['bench', '--json', '--reps', '3'], { encoding: 'utf8' }));
    console.log('native: ' + JSON.stringify(native));
    console.log(`side by side: wasm engine ${r.wasm_engine_mpts.toFixed(1)} Mpts/s = ${r.engine_vs_one_walker.toFixed(2)}x the wasm one walker ` +
      `(${r.wasm_one_walker_mpts.toFixed(1)}) and ${(r.wasm_engine_mpts / native.native_one_walker_mpts).toFixed(2)}x the native one walker ` +
      `(${native.native_one_walker_mpts.toFixed(1)})`);
  }
  lab.expectNoErrors();
}, { pagePath: 'bench.html', waitReady: false });
