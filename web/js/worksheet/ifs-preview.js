// ifs-preview.js — the picture of an IFS step's answer: the target attractor (orange) under the
// attractor of the student's maps (blue), drawn by the core's seeded chaos-game engine (IfsChaosJob,
// src/web/bindings_ifs.cpp) into a histogram per IFS. A fixed seed: the same maps give the same
// picture every time (and the same picture as the last time the page was open).
//
// Section index
//   1. Maps -> Fractint rows (the engine's input)
//   2. The view: framed around the target's attractor (the core's seeded one-walker points)
//   3. drawIfsPreview(core, canvas, target, mine) -> { drawn, error }
import { fromCore } from '../core-json.js';
export const PREVIEW_SEED = 1;
const POINTS = 200000;
const TARGET = [208, 97, 42];   // orange
const MINE = [36, 87, 197];     // blue

// ---- 1. Rows -------------------------------------------------------------------------------------------
// A map is a flat 3x3 matrix, rows first ([a b e; c d f; 0 0 1]); Fractint's row is a b c d e f p.
// The engine draws affine maps only: a map whose bottom row is not 0 0 1 is left out (`skipped`).
export function ifsRows(maps) {
  const rows = [];
  const skipped = [];
  maps.forEach((m, k) => {
    if (!m || m.length !== 9 || !m.every(Number.isFinite) || m[6] !== 0 || m[7] !== 0 || m[8] !== 1) { skipped.push(k); return; }
    rows.push(m[0], m[1], m[3], m[4], m[2], m[5], 1);
  });
  return { rows, skipped };
}

// ---- 2. The view ---------------------------------------------------------------------------------------
function viewAround(core, rows, width, height) {
  const pts = fromCore(core.ifsChaosPoints(rows, 2, PREVIEW_SEED, 4000, 20));
  if (!pts.ok) return { error: pts.error };
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  const p = pts.points;
  for (let i = 0; i + 1 < p.length; i += 2) {
    const x = p[i], y = p[i + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y) || Math.abs(x) > 1e6 || Math.abs(y) > 1e6) continue;
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  if (!(x1 >= x0 && y1 >= y0)) return { error: 'the attractor has no finite points' };
  return { view: fromCore(core.ifsFrameView(x0, x1, y0, y1, width, height, 0.12)) };
}

// ---- 3. Drawing ------------------------------------------------------------------------------------------
// One IFS into a width x height histogram over `view`: the counts (row 0 at the top), or { error }.
function histogram(core, rows, view, width, height) {
  const job = new core.IfsChaosJob();
  try {
    const r = fromCore(job.setup(rows, 2, 'det', view.xmin, view.xmax, view.ymin, view.ymax, width, height, 0, PREVIEW_SEED));
    if (!r.ok) return { error: r.error };
    job.run(POINTS);
    return { counts: job.counts().slice() };
  } finally {
    job.delete();
  }
}

// target, mine: lists of flat 3x3 matrices. Returns { drawn: number of the student's maps drawn,
// skipped: indices left out (not affine), error: the core's message when the student's maps cannot be drawn }.
export function drawIfsPreview(core, canvas, target, mine) {
  const W = canvas.width, H = canvas.height;
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, W, H);
  const t = ifsRows(target), m = ifsRows(mine);
  const frameRows = t.rows.length ? t.rows : m.rows;
  if (!frameRows.length) return { drawn: 0, skipped: m.skipped, error: '' };
  const framed = viewAround(core, frameRows, W, H);
  if (framed.error) return { drawn: 0, skipped: m.skipped, error: framed.error };
  const img = g.getImageData(0, 0, W, H);
  const paint = (counts, [r, gr, b], alpha) => {
    for (let i = 0; i < counts.length; i++) {
      if (!counts[i]) continue;
      const a = Math.min(1, alpha * (0.5 + Math.log1p(counts[i]) / 4));
      const k = i * 4;
      img.data[k] = img.data[k] * (1 - a) + r * a;
      img.data[k + 1] = img.data[k + 1] * (1 - a) + gr * a;
      img.data[k + 2] = img.data[k + 2] * (1 - a) + b * a;
    }
  };
  if (t.rows.length) {
    const ht = histogram(core, t.rows, framed.view, W, H);
    if (ht.counts) paint(ht.counts, TARGET, 0.45);
  }
  let error = '';
  if (m.rows.length) {
    const hm = histogram(core, m.rows, framed.view, W, H);
    if (hm.counts) paint(hm.counts, MINE, 0.8); else error = hm.error;
  }
  g.putImageData(img, 0, 0);
  return { drawn: error ? 0 : m.rows.length / 7, skipped: m.skipped, error };
}
