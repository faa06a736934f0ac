// ifs-parity.spec.mjs — the same seed gives the same chaos-game points natively and in wasm: the first N
// points of the double-precision reference game (chaos_points) and of the lab's float engine
// (ChaosEngine::sample, 8 walkers) are compared bit for bit (fingerprints and values) with the native
// `transformlab points` command, for 2D and 3D library entries. Also: the live-preview tone mapping
// (bindings_ifs.cpp fast_tonemap) agrees with the core's tonemap() within one grey level.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { labTest } from './harness.mjs';

const BIN = process.env.TL_BINARY;
const SRC = process.env.TL_SOURCE_DIR;
if (!BIN || !SRC) throw new Error('TL_BINARY and TL_SOURCE_DIR must be set (ctest sets them)');
const native = (file, entry, n, seed, engine) => JSON.parse(execFileSync(BIN,
  ['points', path.join(SRC, 'worksheets/ifs', file), '--entry', entry, '--n', String(n), '--seed', String(seed), ...(engine ? ['--engine'] : [])],
  { encoding: 'utf8', maxBuffer: 64 << 20 }));

labTest('same seed, same first points natively and in wasm (reference game and lab engine)', '#fig=ifs', async ({ page, lab }) => {
  const cases = [['classic.ifs', 'fern', 2, 7], ['classic.ifs', 'sierpinski', 2, 1], ['classic.ifs', 'dragon', 2, 12345],
    ['classic3d.ifs', 'menger', 3, 3], ['classic3d.ifs', 'fern3d', 3, 99]];
  const N = 2000;
  for (const [file, entry, dim, seed] of cases) {
    const w = await page.evaluate(async ({ file, entry, dim, seed, N }) => {
      const core = await (await import('./js/wasm.js')).loadCore();
      const parsed = JSON.parse(core.ifsParse(await (await fetch(`worksheets/ifs/${file}`)).text()));
      const e = parsed.entries.find((x) => x.name === entry);
      return JSON.parse(core.ifsChaosPoints(e.rows, dim, seed, N, 20));   // the core's JSON, as the CLI prints
    }, { file, entry, dim, seed, N });
    assert.ok(w.ok, w.error);
    const ref = native(file, entry, N, seed, false);
    assert.equal(w.points.length, N * dim);
    assert.equal(w.fingerprint, ref.fingerprint, `${entry}: reference fingerprint`);
    for (let i = 0; i < w.points.length; i++) {
      if (!Object.is(w.points[i], ref.points[i])) assert.fail(`${entry} point ${Math.floor(i / dim)}: wasm ${w.points[i]} vs native ${ref.points[i]}`);
    }
    const eng = native(file, entry, N, seed, true);
    assert.equal(w.engine_fingerprint, eng.fingerprint, `${entry}: engine fingerprint`);
    console.log(`${entry} seed ${seed}: ${N} points identical (reference ${w.fingerprint}, engine ${w.engine_fingerprint})`);
  }
  lab.expectNoErrors();
});

labTest('the engine\'s histograms (SIMD lanes, 16-bit accumulation) are identical natively and in wasm', '#fig=ifs', async ({ page, lab }) => {
  // 300,000 points into 1024² accumulate straight into 32 bits; 600,000 and more go through the 16-bit
  // buffer (the carry past 65,536 is a native unit test); the dragon has 2 maps, the fern 4, Sierpinski 3.
  for (const [entry, n, seed] of [['fern', 300000, 5], ['fern', 2000000, 5], ['dragon', 2000000, 77], ['sierpinski', 600000, 2]]) {
    const ref = JSON.parse(execFileSync(BIN, ['points', path.join(SRC, 'worksheets/ifs/classic.ifs'), '--entry', entry,
      '--engine', '--n', String(n), '--seed', String(seed), '--histogram', '1024'], { encoding: 'utf8' }));
    const w = await page.evaluate(async ({ entry, n, seed, view }) => {
      const core = await (await import('./js/wasm.js')).loadCore();
      const parsed = JSON.parse(core.ifsParse(await (await fetch('worksheets/ifs/classic.ifs')).text()));
      const e = parsed.entries.find((x) => x.name === entry);
      const job = new core.IfsChaosJob();
      const r = JSON.parse(job.setup(e.rows, 2, 'given', view[0], view[1], view[2], view[3], 1024, 1024, 0, seed));
      if (!r.ok) return { error: r.error };
      job.run(n);
      const out = { fingerprint: job.fingerprint(), plotted: job.plotted(), outside: job.outside(), runaway: job.runaway() };
      job.delete();
      return out;
    }, { entry, n, seed, view: ref.view });
    assert.equal(w.error, undefined, w.error);
    assert.equal(w.plotted + w.outside + w.runaway, n, `${entry}: every point accounted for`);
    assert.deepEqual(w, { fingerprint: ref.fingerprint, plotted: ref.plotted, outside: ref.outside, runaway: ref.runaway },
      `${entry}, ${n} points`);
    console.log(`${entry} ${n} points seed ${seed}: histogram ${w.fingerprint} identical`);
  }
  lab.expectNoErrors();
});

labTest('the preview tone mapping matches the core tonemap within one level', '#fig=ifs&entry=fern', async ({ page, lab }) => {
  await page.getByLabel('Points (type any number)').fill('300000');
  await page.getByLabel('Points (type any number)').press('Enter');
  const worst = await page.evaluate(async () => {
    const core = await (await import('./js/wasm.js')).loadCore();
    const parsed = JSON.parse(core.ifsParse(await (await fetch('worksheets/ifs/classic.ifs')).text()));
    const c = document.createElement('canvas');
    c.id = 'tone-check';
    c.style.cssText = 'width:300px;height:200px';
    document.body.append(c);
    const lab2 = new core.IfsLab2D('#tone-check');
    const out = [];
    for (const name of ['fern', 'sierpinski', 'maple']) {
      lab2.setIfs(parsed.entries.find((x) => x.name === name).rows, 'given');
      lab2.frame(true);
      lab2.run(200000);
      for (const [mode, g, b] of [['color', 2.2, 1], ['density', 1, 1.5], ['ink', 3, 0.7]]) {
        lab2.setTone(mode, g, b);
        out.push(lab2.toneCheck());
      }
    }
    lab2.delete();
    return out;
  });
  assert.equal(worst.length, 9);
  for (const d of worst) assert.ok(d <= 1, `max channel difference ${d}`);
  lab.expectNoErrors();
});
