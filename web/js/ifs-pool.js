// ifs-pool.js — progressive refinement on every core: a pool of module Web Workers (ifs-worker.js),
// each running the C++ chaos-game engine into its own histogram; the page merges the deltas into its
// histogram (IfsLab2D.mergeScratch → core merge()) and redraws. The page is the scheduler: it hands out
// one chunk at a time, so a new edit (a new generation) takes effect after at most one chunk.
//
//   const pool = new ChaosPool();            // navigator.hardwareConcurrency workers (1..4)
//   pool.start({ rows, dim, mode, view, width, height, planes, seed, points }, onDelta, onDone)
//   pool.stop()                              // drop the current generation
//   IfsTask (below): one worker for one-off heavy jobs (parse, frame, 3D mesh), cancellable
export class ChaosPool {
  constructor(size = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2))) {
    this.gen = 0;
    this.workers = [];
    this.failed = false;
    for (let k = 0; k < size; k++) {
      let w;
      try {
        w = new Worker(new URL('./ifs-worker.js', import.meta.url), { type: 'module' });
      } catch (e) {
        this.failed = true;
        break;
      }
      const slot = { worker: w, asked: 0 };
      w.onmessage = (ev) => this._onMessage(slot, ev.data);
      w.onerror = () => { this.failed = true; };
      this.workers.push(slot);
    }
  }

  get size() { return this.workers.length; }

  // Start a generation: `points` more points in total, over all workers.
  start(job, onDelta, onDone) {
    this.gen += 1;
    this.job = job;
    this.remaining = Math.max(0, Math.floor(job.points));
    this.total = this.remaining;
    this.onDelta = onDelta;
    this.onDone = onDone;
    this.inflight = 0;
    if (this.remaining === 0 || this.workers.length === 0) { if (onDone) onDone(); return; }
    this.workers.forEach((slot, k) => {
      slot.worker.postMessage({ type: 'setup', gen: this.gen, rows: job.rows, dim: job.dim, mode: job.mode,
        view: job.view, width: job.width, height: job.height, planes: job.planes, seed: job.seed + 7919 * (k + 1) });
    });
  }

  stop() { this.gen += 1; this.remaining = 0; }

  terminate() { this.stop(); this.workers.forEach((s) => s.worker.terminate()); this.workers = []; }

  _dispatch(slot) {
    if (this.remaining <= 0) {
      if (this.inflight === 0 && this.onDone) { const d = this.onDone; this.onDone = null; d(); }
      return;
    }
    // each run is time-boxed (~250 ms): long enough that shipping the histogram costs little,
    // short enough that the picture updates a few times a second
    const n = Math.min(this.remaining, Math.ceil(this.total / this.workers.length));
    this.remaining -= n;
    slot.asked = n;
    this.inflight += 1;
    slot.worker.postMessage({ type: 'run', gen: this.gen, points: n, ms: 250 });
  }

  _onMessage(slot, m) {
    if (m.gen !== this.gen) return;                         // an older generation: ignore
    if (m.type === 'ready') {
      if (!m.ok) { this.remaining = 0; return; }
      this._dispatch(slot);
    } else if (m.type === 'delta') {
      this.inflight -= 1;
      this.remaining += Math.max(0, slot.asked - m.points);  // what this worker did not get to
      if (this.onDelta) this.onDelta(m);
      this._dispatch(slot);
    } else if (m.type === 'error') {
      this.inflight -= 1;
      this.failed = true;
    }
  }
}

// One Web Worker (ifs-worker.js) for one-off heavy jobs of the IFS labs — read a large .ifs import,
// frame a 2D IFS (its attractor's bounds), build a 3D cube mesh — so the page thread never waits on
// them. One job at a time: a new job or cancel() stops the running one at once (the worker is
// terminated and a fresh one started), and its promise resolves with { cancelled: true }.
//
//   const task = new IfsTask();
//   const reply = await task.run({ type: 'parse', text })     // the worker's reply, or { cancelled }
//   task.cancel(); task.available (false: no workers here, run the job on the page instead)
export class IfsTask {
  constructor() { this.seq = 0; this.current = null; this.failed = false; this.worker = null; this._spawn(); }

  get available() { return !!this.worker && !this.failed; }
  get busy() { return this.current !== null; }

  run(msg, transfer = []) {
    if (this.current) this._abort();
    if (!this.available) return Promise.resolve({ ok: false, unavailable: true });
    const id = ++this.seq;
    return new Promise((resolve) => {
      this.current = { id, resolve };
      this.worker.postMessage({ ...msg, gen: id }, transfer);
    });
  }

  cancel() { if (this.current) this._abort(); }

  terminate() { this.cancel(); if (this.worker) this.worker.terminate(); this.worker = null; }

  _abort() {
    const c = this.current;
    this.current = null;
    this.worker.terminate();
    this._spawn();
    c.resolve({ ok: false, cancelled: true });
  }

  _spawn() {
    try {
      const w = new Worker(new URL('./ifs-worker.js', import.meta.url), { type: 'module' });
      w.onmessage = (ev) => {
        const c = this.current;
        if (!c || ev.data.gen !== c.id) return;            // a job that was cancelled
        this.current = null;
        c.resolve(ev.data);
      };
      w.onerror = () => {
        this.failed = true;
        const c = this.current;
        this.current = null;
        if (c) c.resolve({ ok: false, unavailable: true });
      };
      this.worker = w;
    } catch (e) {
      this.failed = true;
      this.worker = null;
    }
  }
}
