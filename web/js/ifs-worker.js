// ifs-worker.js — a module Web Worker that runs the core's chaos-game engine (IfsChaosJob, the same
// C++ as the page) into its own histogram and sends the histogram back as a transferred delta.
// Started by ifs-pool.js as new Worker(new URL('./ifs-worker.js', import.meta.url), { type: 'module' }).
//
// Protocol (every message carries `gen`; the page drops replies of an older generation):
//   → { type: 'setup', gen, rows, dim, mode, view: {xmin,xmax,ymin,ymax}, width, height, planes, seed }
//   ← { type: 'ready', gen, ok, error }
//   → { type: 'run', gen, points, ms }  plot up to `points` more points (walkers continue), stopping early
//                                        once `ms` milliseconds have passed (sub-chunks of 4M: a chunk of at
//                                        least half the pixels is accumulated in 16 bits, then added once),
//                                        then reply
//   ← { type: 'delta', gen, points (done), plotted, outside, runaway, ms, counts: Uint32Array, mapCounts: Uint32Array }
//                                        the histogram of THIS run only (cleared before the run)
//   ← { type: 'error', gen, error }      on any failure
import createTransformlab from '../transformlab.mjs';
import { fromCore } from './core-json.js';

const corePromise = createTransformlab();
let job = null;
let gen = -1;

async function handle(m) {
  const core = await corePromise;
  if (m.type === 'setup') {
    if (job) job.delete();
    job = new core.IfsChaosJob();
    const v = m.view;
    const r = fromCore(job.setup(m.rows, m.dim, m.mode, v.xmin, v.xmax, v.ymin, v.ymax, m.width, m.height, m.planes, m.seed));
    gen = m.gen;
    if (!r.ok) { job.delete(); job = null; }
    self.postMessage({ type: 'ready', gen, ok: r.ok, error: r.ok ? '' : r.error });
  } else if (m.type === 'run') {
    if (m.gen !== gen || !job) return;                     // superseded: the page has moved on
    job.clear();
    const t0 = performance.now();
    let done = 0;
    while (done < m.points) {
      const n = Math.min(4000000, m.points - done);
      job.run(n);
      done += n;
      if (performance.now() - t0 > (m.ms || 250)) break;
    }
    const ms = performance.now() - t0;
    const counts = job.counts().slice();                   // copies out of wasm memory
    const mapCounts = job.mapCounts().slice();
    self.postMessage({ type: 'delta', gen, points: done, plotted: job.plotted(), outside: job.outside(),
      runaway: job.runaway(), ms, counts, mapCounts }, [counts.buffer, mapCounts.buffer]);
  }
}

self.onmessage = (ev) => {
  handle(ev.data).catch((e) => self.postMessage({ type: 'error', gen: ev.data && ev.data.gen, error: String(e && e.message || e) }));
};
