// bench.js — the in-browser benchmark (web/bench.html). Sets window.benchResult (all figures) and
// window.benchDone = true, and shows a table. Keys:
//   wasm_one_walker_mpts     core run_one_walker: one walker, double math (the baseline), this thread
//   wasm_engine_single_mpts  the lab's engine (IfsChaosJob: interleaved walkers, alias table, float) on this thread
//   wasm_engine_mpts         the lab's engine on `workers` module Web Workers, each into its own 1024² histogram,
//                            wall time including shipping the histograms back and merging them
//   engine_vs_one_walker     wasm_engine_mpts / wasm_one_walker_mpts
//   preview_fps, preview_points_per_frame, preview_frame_ms   live edit preview of the 2D lab (800×600 canvas,
//                            histogram at half resolution as while dragging; preview_fullres_* at full resolution)
//   cubes_count, cubes_triangles, cubes_build_ms               Menger level 4 as one mesh of its visible faces
//   cubes_fps, cubes_sent_triangles                            orbiting at the full level (800×600)
//   cubes_moving_fps, cubes_moving_sent_triangles              orbiting while the camera moves (level 3 mesh)
//   F_drag_fps               the 3D figure F (rotate3d, rodrigues, slerp, hierarchy, camera), mounted 1000 px wide, while
//                            dragged: frames per second with one input per frame (rotate3d: a pointer move on
//                            the object; rodrigues: on the axis handle; slerp: a t slider step; hierarchy: a
//                            left-shoulder slider step) — each: the core's numbers, the fields, the 3D view
//   F_drag_draws             the redraws the figure made meanwhile (one per frame: nothing is drawn twice)
//   F_step_ms                one such step alone (a key on the view or handle, or a slider step), median
//   F_orbit_fps              (not rotate3d) the view turned by dragging its background, one move per frame
//   F_canvas                 the canvas' drawing-buffer size
import { loadCore } from './wasm.js';
import { loadLibrary, findEntry } from './ifs-library.js';
import { fromCore } from './core-json.js';

const N = 16e6;            // points per timed run on this thread (the native bench uses 40e6; Mpts/s do not depend on it beyond warm-up)
const N_WORKERS = 64e6;    // points per timed run over all workers: about as long as a one-walker run, so a 20 ms hiccup
                           // of one worker (the run waits for both) moves the figure by a few per cent, not by half
const REPS = 5;
const SIZE = 1024;
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
const state = document.getElementById('bench-state');
const nextFrame = () => new Promise((r) => requestAnimationFrame(r));
const pause = (ms) => new Promise((r) => setTimeout(r, ms));

function startWorker() {
  const w = new Worker(new URL('./ifs-worker.js', import.meta.url), { type: 'module' });
  const waiters = [];
  w.onmessage = (ev) => { const f = waiters.shift(); if (f) f(ev.data); };
  return { w, ask: (msg) => new Promise((res) => { waiters.push(res); w.postMessage(msg); }) };
}

// The 3D figures of the bench: what is dragged in each (the main interaction of the figure).
//   rotate3d   the object (arcball on the canvas)          rodrigues  the tip of the axis k (a handle)
//   slerp      the t slider                                 hierarchy  the left shoulder's slider
//   camera     the eye (a handle in the world view: V, P·V, the camera's picture, the morph and the NDC view follow)
const FIG3D_BENCH = [
  { key: 'rotate3d', name: 'Rotations in 3D', module: './rotate3d.js', params: 'e=30,20,10', canvas: '.rot3-panel canvas', drag: 'canvas',
    key1: { sel: '.rot3-panel canvas', key: 'ArrowRight' } },
  { key: 'rodrigues', name: 'Rodrigues', module: './rodrigues.js', params: '', canvas: '.f3-slot canvas', drag: 'handle',
    handle: '.f3-handle', key1: { sel: '.f3-handle', key: 'ArrowRight' } },
  { key: 'slerp', name: 'Interpolating rotations', module: './slerp.js', params: '', canvas: '.f3-slot canvas', drag: 'range', range: '#sl-t-range' },
  { key: 'hierarchy', name: 'Hierarchy', module: './hierarchy.js', params: '', canvas: '.f3-slot canvas', drag: 'range', range: '#hi-j-shoulder_l' },
  { key: 'camera', name: 'Camera', module: './camera.js', params: '', canvas: '.cam-world canvas', drag: 'handle', handle: '.cam-h-eye',
    key1: { sel: '.cam-h-eye', key: 'ArrowRight' } },
];
const DRAG_FRAMES = 60;
const drawsOf = (canvas) => Number(canvas.parentElement.dataset.frames || 0);
const pointer = (x, y) => ({ clientX: x, clientY: y, pointerId: 7, pointerType: 'mouse', isPrimary: true, bubbles: true, buttons: 1 });

// fps = frames with one input each / seconds; draws = the redraws the figure made meanwhile
async function dragFigure(host, f) {
  const canvas = host.querySelector(f.canvas);
  const box = canvas.getBoundingClientRect();
  const canvasSize = `${canvas.width}x${canvas.height}`;
  let move, end = () => {};
  if (f.drag === 'canvas' || f.drag === 'handle') {
    const target = f.drag === 'canvas' ? canvas : host.querySelector(f.handle);
    const b = target.getBoundingClientRect();
    let px = b.left + b.width / 2, py = b.top + b.height / 2;
    const cx = box.left + box.width / 2, cy = box.top + box.height / 2;
    target.dispatchEvent(new PointerEvent('pointerdown', pointer(px, py)));
    move = (k) => {
      if (f.drag === 'canvas') { px += 3; py += k % 20 < 10 ? 1 : -1; } else {
        const a = (k / DRAG_FRAMES) * 2 * Math.PI, r = Math.min(box.width, box.height) * 0.2;
        px = cx + r * Math.cos(a); py = cy + r * Math.sin(a);
      }
      target.dispatchEvent(new PointerEvent('pointermove', pointer(px, py)));
    };
    end = () => target.dispatchEvent(new PointerEvent('pointerup', pointer(px, py)));
  } else {
    const range = host.querySelector(f.range);
    const rb = range.getBoundingClientRect();
    range.dispatchEvent(new PointerEvent('pointerdown', pointer(rb.left + rb.width / 2, rb.top + rb.height / 2)));   // the pointer holds the slider
    end = () => range.dispatchEvent(new PointerEvent('pointerup', pointer(rb.left + rb.width / 2, rb.top + rb.height / 2)));
    const lo = Number(range.min), hi = Number(range.max), st = Number(range.step) || 1;
    let v = Number(range.value), dir = 1;
    move = () => {
      if (v + dir * st > hi || v + dir * st < lo) dir = -dir;
      v += dir * st;
      range.value = String(v);
      range.dispatchEvent(new Event('input', { bubbles: true }));
    };
  }
  await nextFrame();
  const d0 = drawsOf(canvas), t0 = performance.now();
  for (let k = 0; k < DRAG_FRAMES; k++) {
    move(k);
    await nextFrame();
  }
  await nextFrame();
  const fps = (DRAG_FRAMES + 1) / ((performance.now() - t0) / 1000);
  const draws = drawsOf(canvas) - d0;
  end();
  // one step alone, synchronously: a key on the view or handle, or one slider step
  const steps = [];
  for (let k = 0; k < 30; k++) {
    const t1 = performance.now();
    if (f.key1) host.querySelector(f.key1.sel).dispatchEvent(new KeyboardEvent('keydown', { key: f.key1.key, bubbles: true }));
    else move(k);
    steps.push(performance.now() - t1);
    if (k % 5 === 4) await nextFrame();
  }
  return { fps, draws, stepMs: median(steps), canvas: canvasSize };
}

// the view turned by dragging the background (the orbit of fig3d-util's views)
async function orbitFigure(host, f) {
  const canvas = host.querySelector(f.canvas);
  const b = canvas.getBoundingClientRect();
  let px = b.left + 20, py = b.top + 20;
  canvas.dispatchEvent(new PointerEvent('pointerdown', pointer(px, py)));
  await nextFrame();
  const t0 = performance.now();
  for (let k = 0; k < DRAG_FRAMES; k++) {
    px += 2;
    canvas.dispatchEvent(new PointerEvent('pointermove', pointer(px, py)));
    await nextFrame();
  }
  await nextFrame();
  const fps = (DRAG_FRAMES + 1) / ((performance.now() - t0) / 1000);
  canvas.dispatchEvent(new PointerEvent('pointerup', pointer(px, py)));
  return { fps };
}

async function run() {
  const core = await loadCore();
  await loadLibrary(core);
  const fern = findEntry('fern', 2);
  const rows = fern.rows;
  const view = fromCore(core.ifsFrameView(-2.182, 2.6558, 0, 9.9983, SIZE, SIZE, 0.02));   // as `transformlab bench`
  const res = { points_per_run: N, points_per_workers_run: N_WORKERS, histogram: `${SIZE}x${SIZE}`, entry: fern.name };

  // ---- this thread: one walker vs the engine, alternated, after a warm-up
  const job = new core.IfsChaosJob();
  job.setup(rows, 2, 'given', view.xmin, view.xmax, view.ymin, view.ymax, SIZE, SIZE, 0, 1);
  core.ifsBenchOneWalker(rows, 2, N / 4, view.xmin, view.xmax, view.ymin, view.ymax, SIZE, SIZE, 99);
  job.run(N / 4);
  const one = [], single = [];
  for (let r = 0; r < REPS; r++) {
    state.textContent = `Running… one walker and engine on this thread, run ${r + 1} of ${REPS}`;
    await pause(0);
    let t0 = performance.now();
    core.ifsBenchOneWalker(rows, 2, N, view.xmin, view.xmax, view.ymin, view.ymax, SIZE, SIZE, r + 1);
    one.push(N / ((performance.now() - t0) * 1e3));
    job.clear();
    t0 = performance.now();
    job.run(N);
    single.push(N / ((performance.now() - t0) * 1e3));
  }
  job.delete();
  res.wasm_one_walker_mpts = median(one);
  res.wasm_engine_single_mpts = median(single);

  // ---- every core: module workers, each its own histogram, merged here
  const nw = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2));
  const workers = Array.from({ length: nw }, startWorker);
  await Promise.all(workers.map((wk, k) => wk.ask({ type: 'setup', gen: 1, rows, dim: 2, mode: 'given', view,
    width: SIZE, height: SIZE, planes: 0, seed: 1 + 7919 * (k + 1) })));
  // warm-up: each worker compiles the module itself and starts in the baseline tier; two runs let the
  // optimizing tier take over before anything is timed
  for (let w = 0; w < 2; w++) await Promise.all(workers.map((wk) => wk.ask({ type: 'run', gen: 1, points: N / 2 / nw, ms: 1e9 })));
  const merged = new Uint32Array(SIZE * SIZE);
  const multi = [];
  for (let r = 0; r < REPS; r++) {
    state.textContent = `Running… engine on ${nw} workers, run ${r + 1} of ${REPS}`;
    await pause(0);
    merged.fill(0);
    const t0 = performance.now();
    const deltas = await Promise.all(workers.map((wk) => wk.ask({ type: 'run', gen: 1, points: N_WORKERS / nw, ms: 1e9 })));
    let total = 0;
    for (const d of deltas) {
      const c = d.counts;
      for (let i = 0; i < c.length; i++) merged[i] += c[i];
      total += d.points;
    }
    multi.push(total / ((performance.now() - t0) * 1e3));
  }
  workers.forEach((wk) => wk.w.terminate());
  res.workers = nw;
  res.wasm_engine_mpts = median(multi);
  res.engine_vs_one_walker = res.wasm_engine_mpts / res.wasm_one_walker_mpts;

  // ---- live edit preview: every frame a map changes and the picture is recomputed (as while dragging)
  state.textContent = 'Running… live-edit preview';
  const lab = new core.IfsLab2D('#bench-canvas');
  const PREVIEW = 300000;
  lab.setIfs(rows, 'given');
  lab.frame(true);
  const edited = [...rows];
  // scale 2 = what the lab does while a handle is dragged (histogram at half the canvas resolution,
  // drawn with linear filtering); scale 1 = full resolution, for comparison
  async function previewLoop(scale, frames) {
    lab.setScale(scale);
    let work = 0;
    await nextFrame();
    const t0 = performance.now();
    for (let f = 0; f < frames; f++) {
      edited[7 + 4] = rows[7 + 4] + 0.15 * Math.sin(f / 8);   // map 2, e: the fern sways
      const w0 = performance.now();
      lab.setIfs(edited, 'given');
      lab.clear();
      lab.run(PREVIEW);
      lab.render();
      work += performance.now() - w0;
      await nextFrame();
    }
    return { fps: frames / ((performance.now() - t0) / 1000), ms: work / frames, size: `${lab.width()}x${lab.height()}` };
  }
  const drag = await previewLoop(2, 60);
  const full = await previewLoop(1, 30);
  res.preview_fps = drag.fps;
  res.preview_points_per_frame = PREVIEW;
  res.preview_frame_ms = drag.ms;
  res.preview_histogram = drag.size;
  res.preview_fullres_fps = full.fps;
  res.preview_fullres_frame_ms = full.ms;
  res.preview_fullres_histogram = full.size;
  lab.delete();

  // ---- Menger sponge level 4: 160,000 cubes as one mesh of their visible faces, orbiting (full level, then the level-3 mesh drawn while the camera moves)
  state.textContent = 'Running… Menger sponge level 4 (cubes)';
  const menger = findEntry('menger', 3);
  const lab3 = new core.IfsLab3D('#bench-canvas3d');
  lab3.setIfs(menger.rows, 'given');
  const cubes = fromCore(lab3.setCubes(4));
  res.cubes_count = cubes.count;
  res.cubes_triangles = cubes.triangles;
  res.cubes_build_ms = cubes.build_ms;
  async function orbit(coarse, frames) {
    lab3.setCoarse(coarse);
    lab3.draw();
    await nextFrame();
    let sent = 0;
    const c0 = performance.now();
    for (let f = 0; f < frames; f++) {
      lab3.rotate(0.03, 0);
      lab3.draw();
      sent += lab3.sentTriangles();
      await nextFrame();
    }
    return { fps: frames / ((performance.now() - c0) / 1000), sent: Math.round(sent / frames) };
  }
  const still = await orbit(false, 10);
  const movingOrbit = await orbit(true, 30);
  res.cubes_fps = still.fps;
  res.cubes_sent_triangles = still.sent;
  res.cubes_moving_fps = movingOrbit.fps;
  res.cubes_moving_sent_triangles = movingOrbit.sent;
  lab3.delete();

  // ---- the four 3D figures, each mounted at 1000 px wide as on the page, dragged one pointer move (or one
  // slider step) per frame; then single steps (one key or slider step: core, fields, draw) timed alone
  for (const f of FIG3D_BENCH) {
    state.textContent = `Running… the ${f.name} figure, dragging`;
    const host = document.createElement('div');
    host.style.width = '1000px';
    host.className = 'bench-fig3d';
    document.querySelector('main').append(host);
    const fig = await (await import(f.module)).mount(host, { params: new URLSearchParams(f.params) });
    await nextFrame();
    await nextFrame();
    const r = await dragFigure(host, f);
    res[`${f.key}_drag_fps`] = r.fps;
    res[`${f.key}_drag_draws`] = r.draws;
    res[`${f.key}_step_ms`] = r.stepMs;
    if (f.canvas && f.key !== 'rotate3d') {
      const o = await orbitFigure(host, f);
      res[`${f.key}_orbit_fps`] = o.fps;
    }
    res[`${f.key}_canvas`] = r.canvas;
    fig.unmount();
    host.remove();
  }
  return res;
}

const LABELS = {
  wasm_one_walker_mpts: ['one walker (baseline), this thread', 'Mpts/s'],
  wasm_engine_single_mpts: ['lab engine, this thread', 'Mpts/s'],
  wasm_engine_mpts: ['lab engine, all workers, merged', 'Mpts/s'],
  engine_vs_one_walker: ['engine ÷ one walker', '×'],
  workers: ['workers', ''],
  preview_fps: ['live-edit preview', 'frames/s'],
  preview_points_per_frame: ['preview points per frame', ''],
  preview_frame_ms: ['preview compute + draw per frame', 'ms'],
  preview_histogram: ['preview histogram (half resolution, as while dragging)', 'px'],
  preview_fullres_fps: ['live-edit preview at full resolution', 'frames/s'],
  preview_fullres_frame_ms: ['full-resolution compute + draw per frame', 'ms'],
  preview_fullres_histogram: ['full-resolution histogram', 'px'],
  cubes_count: ['Menger level 4 cubes', ''],
  cubes_triangles: ['Menger level 4 mesh (visible faces, merged)', 'triangles'],
  cubes_build_ms: ['building the level 4 and level 3 meshes', 'ms'],
  cubes_fps: ['Menger level 4 orbiting, full level', 'frames/s'],
  cubes_sent_triangles: ['triangles sent per frame (faces towards the eye)', ''],
  cubes_moving_fps: ['Menger level 4 while the camera moves (level 3 mesh)', 'frames/s'],
  cubes_moving_sent_triangles: ['triangles sent per frame while moving', ''],
  rotate3d_drag_fps: ['Rotations in 3D: dragging the object', 'frames/s'],
  rotate3d_step_ms: ['Rotations in 3D: one turn step (core, fields, draw)', 'ms'],
  rodrigues_drag_fps: ['Rodrigues: dragging the tip of the axis k', 'frames/s'],
  rodrigues_step_ms: ['Rodrigues: one arrow key on the axis handle (core, fields, draw)', 'ms'],
  rodrigues_orbit_fps: ['Rodrigues: turning the view', 'frames/s'],
  slerp_drag_fps: ['Interpolating rotations: dragging the t slider', 'frames/s'],
  slerp_step_ms: ['Interpolating rotations: one t step (core, fields, draw)', 'ms'],
  slerp_orbit_fps: ['Interpolating rotations: turning the view', 'frames/s'],
  hierarchy_drag_fps: ['Hierarchy: dragging the left shoulder slider', 'frames/s'],
  hierarchy_step_ms: ['Hierarchy: one shoulder step (core, program, stack, draw)', 'ms'],
  hierarchy_orbit_fps: ['Hierarchy: turning the view', 'frames/s'],
  camera_drag_fps: ['Camera: dragging the eye (three views and the matrices follow)', 'frames/s'],
  camera_step_ms: ['Camera: one eye step (core, matrices, three views)', 'ms'],
  camera_orbit_fps: ['Camera: turning the world view', 'frames/s'],
  points_per_run: ['points per timed run on this thread', ''],
  points_per_workers_run: ['points per timed run over all workers', ''],
  histogram: ['histogram', ''],
};

run().then((res) => {
  window.benchResult = res;
  const tbody = document.querySelector('#bench-table tbody');
  for (const [k, v] of Object.entries(res)) {
    const [label, unit] = LABELS[k] || [k, ''];
    const tr = document.createElement('tr');
    const shown = typeof v === 'number' ? (Number.isInteger(v) ? v.toLocaleString('en-US') : v.toFixed(2)) : String(v);
    tr.innerHTML = `<th scope="row"></th><td class="num"></td><td><code></code></td>`;
    tr.children[0].textContent = label;
    tr.children[1].textContent = `${shown} ${unit}`.trim();
    tr.children[2].firstChild.textContent = k;
    tbody.append(tr);
  }
  document.getElementById('bench-table').hidden = false;
  state.textContent = 'Done.';
  window.benchDone = true;
}).catch((e) => {
  console.error(e);
  state.textContent = `The benchmark failed: ${e && e.message ? e.message : e}`;
  window.benchResult = { error: String(e && e.message ? e.message : e) };
  window.benchDone = true;
});
