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
// One-off jobs (IfsTask in ifs-pool.js; the page terminates the worker to cancel one):
//   → { type: 'parse', gen, text }        ← { type: 'parsed', gen, ok, …ifsParse's JSON }, the rows as Float64Array
//   → { type: 'frame', gen, rows, mode, width, height }   ← { type: 'framed', gen, ok, view } (ifsFrame)
//   → { type: 'mesh', gen, rows, mode, level }  ← { type: 'mesh', gen, ok, info (cube_mesh_json), parts: [[v, i, h, p], [v, i, h, p]] }
//   → { type: 'image', gen, rows, mode, algo ('level' | 'adaptive' | 'chaos'), view, width, height, points,
//       level, start, pixels, maxPixels, seed, tone? }   one 2D picture (IfsImageJob: a deterministic level,
//                                        the adaptive algorithm, a PNG export)
//   ← { type: 'image', gen, ok, error, code, info (picture_json), counts, mapCounts }   (the histogram), or
//     with `tone` ({ mode, gamma, brightness }) { …, rgba } (the tone-mapped pixels) instead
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
  } else if (m.type === 'parse') {
    const r = fromCore(core.ifsParse(m.text));
    const transfer = [];
    if (r.ok) for (const e of r.entries) { e.rows = Float64Array.from(e.rows); transfer.push(e.rows.buffer); }
    self.postMessage({ ...r, type: 'parsed', gen: m.gen }, transfer);
  } else if (m.type === 'frame') {
    const v = fromCore(core.ifsFrame(m.rows, m.mode, m.width, m.height));
    self.postMessage({ type: 'framed', gen: m.gen, ok: v.ok !== false, error: v.error, view: v });
  } else if (m.type === 'mesh') {
    const mj = new core.IfsMeshJob();
    const info = fromCore(mj.build(m.rows, m.mode, m.level));
    const parts = [], transfer = [];
    if (info.ok) {
      for (const slot of [0, 1]) {
        const arr = [0, 1, 2, 3].map((k) => mj.part(slot, k).slice());   // copies out of wasm memory
        arr.forEach((a) => transfer.push(a.buffer));
        parts.push(arr);
      }
    }
    mj.delete();
    self.postMessage({ type: 'mesh', gen: m.gen, ok: info.ok, error: info.error, info, parts }, transfer);
  } else if (m.type === 'image') {
    const ij = new core.IfsImageJob();
    const v = m.view;
    const info = fromCore(ij.build(m.rows, m.mode, m.algo, m.width, m.height, v.xmin, v.xmax, v.ymin, v.ymax,
      m.points || 0, m.level || 0, m.start || 'square', m.pixels || 0, m.maxPixels || 0, m.seed || 1));
    const reply = { type: 'image', gen: m.gen, ok: info.ok, error: info.error, code: info.code, info };
    const transfer = [];
    if (info.ok && m.tone) {
      ij.tonemap(m.tone.mode, m.tone.gamma, m.tone.brightness);
      reply.rgba = ij.rgba().slice();                      // copies out of wasm memory
      transfer.push(reply.rgba.buffer);
    } else if (info.ok) {
      reply.counts = ij.counts().slice();
      reply.mapCounts = ij.mapCounts().slice();
      transfer.push(reply.counts.buffer, reply.mapCounts.buffer);
    }
    ij.delete();
    self.postMessage(reply, transfer);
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
