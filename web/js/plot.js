// plot.js — a JS wrapper around the C++ WebGL2 renderer (core.Plot2D, src/web/plot2d.cpp): one canvas,
// an HTML overlay for text labels, ResizeObserver-driven redraws, and automatic view fitting.
//
// API
//   import { createPlot, fitBounds, IDENTITY } from './plot.js';
//   const plot = createPlot(container, core, { label: 'accessible description', className });
//   plot.draw((p) => {                       // p is the Plot2D: p.addGrid(M, …), p.addPolygon(M, pts, …) …
//     …; return [{ x, y, text, className, anchor: 'ne' }]  // optional labels in world coordinates
//   }, { view: [xmin, xmax, ymin, ymax] });  // or fitBounds(points)
//   plot.redraw()                            // repeat the last draw (e.g. after a size change: automatic)
//   plot.worldToScreen(x, y) -> {x, y} CSS px relative to the canvas
//   plot.canvas, plot.overlay, plot.element, plot.gl (the Plot2D), plot.destroy()
// The first successful frame on the page sets performance.mark('tl-first-frame') (the load benchmark
// reads it). If WebGL2 is missing, the plot shows a message instead of a blank box.
import { applyPoint } from './core.js';

export const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];
let plotCount = 0;
let firstFrameMarked = false;

// A view window around `points` ([[x, y], …], non-finite or huge ones ignored), always showing the origin,
// padded by `pad` (fraction) and at least `minSize` wide/high.
export function fitBounds(points, { pad = 0.18, minSize = 3, limit = 60, includeOrigin = true } = {}) {
  let xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
  const take = (x, y) => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    x = Math.max(-limit, Math.min(limit, x));
    y = Math.max(-limit, Math.min(limit, y));
    xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y);
  };
  if (includeOrigin) take(0, 0);
  for (const [x, y] of points) take(x, y);
  if (!Number.isFinite(xmin)) { xmin = -1; xmax = 1; ymin = -1; ymax = 1; }
  let w = xmax - xmin, h = ymax - ymin;
  if (w < minSize) { xmin -= (minSize - w) / 2; xmax += (minSize - w) / 2; w = minSize; }
  if (h < minSize) { ymin -= (minSize - h) / 2; ymax += (minSize - h) / 2; h = minSize; }
  const px = w * pad, py = h * pad;
  return [xmin - px, xmax + px, ymin - py, ymax + py];
}

export function createPlot(container, core, { label = 'plot', className = '' } = {}) {
  const id = `tl-plot-${++plotCount}`;
  const element = document.createElement('div');
  element.className = `plot ${className}`.trim();
  const canvas = document.createElement('canvas');
  canvas.id = id;
  canvas.className = 'plot-canvas';
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', label);
  const overlay = document.createElement('div');
  overlay.className = 'plot-overlay';
  overlay.setAttribute('aria-hidden', 'true');
  element.append(canvas, overlay);
  container.appendChild(element);

  let gl = null;
  try {
    gl = new core.Plot2D(`#${id}`);
    if (!gl.ok()) {
      const msg = gl.error();
      gl.delete();
      gl = null;
      throw new Error(msg);
    }
  } catch (err) {
    const m = document.createElement('p');
    m.className = 'plot-error';
    m.textContent = `This figure needs WebGL2, which this browser did not provide (${err.message || err}).`;
    element.appendChild(m);
  }

  let lastScene = null, lastOpts = {};
  let labels = [];

  function placeLabels() {
    overlay.replaceChildren();
    const w = canvas.clientWidth, h = canvas.clientHeight;
    const placed = [];
    for (const l of labels) {
      if (!Number.isFinite(l.x) || !Number.isFinite(l.y)) continue;
      const s = gl.worldToScreen(l.x, l.y);
      if (s.x < -2 || s.y < -2 || s.x > w + 2 || s.y > h + 2) continue;
      const div = document.createElement('div');
      div.className = `plot-label ${l.className || ''} anchor-${l.anchor || 'ne'}`;
      div.textContent = l.text;
      div.style.left = `${s.x}px`;
      div.style.top = `${s.y}px`;
      if (l.color) div.style.color = l.color;
      overlay.appendChild(div);
      // keep the label inside the plot and off the labels already placed: try the preferred anchor, then
      // the other three corners around the point; keep the first that fits (else the preferred one)
      const box = overlay.getBoundingClientRect();
      const first = l.anchor || 'ne';
      const order = [first, ...['ne', 'se', 'nw', 'sw'].filter((x) => x !== first)];
      let chosen = null;
      for (const a of order) {
        div.className = `plot-label ${l.className || ''} anchor-${a}`;
        const r = div.getBoundingClientRect();
        const inside = r.left >= box.left + 1 && r.right <= box.right - 1 && r.top >= box.top + 1 && r.bottom <= box.bottom - 1;
        const free = placed.every((q) => r.right <= q.left || r.left >= q.right || r.bottom <= q.top || r.top >= q.bottom);
        if (inside && free) { chosen = r; break; }
      }
      if (!chosen) { div.className = `plot-label ${l.className || ''} anchor-${first}`; chosen = div.getBoundingClientRect(); }
      placed.push(chosen);
    }
  }

  function redraw() {
    if (!gl || !lastScene) return false;
    if (canvas.clientWidth === 0 || canvas.clientHeight === 0) return false;
    gl.clear();
    if (lastOpts.view) gl.setView(...lastOpts.view);
    labels = lastScene(gl) || [];
    const ok = gl.render();
    if (ok && !firstFrameMarked) {
      firstFrameMarked = true;
      performance.mark('tl-first-frame');
    }
    element.dataset.frames = String(Number(element.dataset.frames || 0) + 1);
    placeLabels();
    return ok;
  }

  let pending = false;
  const observer = new ResizeObserver(() => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; redraw(); });
  });
  observer.observe(canvas);

  return {
    element, canvas, overlay,
    get gl() { return gl; },
    draw(scene, opts = {}) { lastScene = scene; lastOpts = opts; return redraw(); },
    redraw,
    worldToScreen: (x, y) => (gl ? gl.worldToScreen(x, y) : { x: NaN, y: NaN }),
    destroy() {
      observer.disconnect();
      if (gl) { gl.destroy(); gl.delete(); gl = null; }
      element.remove();
    },
  };
}

// ---- shared figure helpers (used by compose.js, invert.js, classify.js and reusable elsewhere) --------
// The unit square, counter-clockwise from the origin; its corner (1, 1) is the marked one.
export const UNIT_SQUARE = [0, 0, 1, 0, 1, 1, 0, 1];
// The letter F inside the unit square as three convex pieces (shows orientation and reflections).
export const LETTER_F = [
  [0.2, 0.1, 0.38, 0.1, 0.38, 0.9, 0.2, 0.9],
  [0.38, 0.72, 0.8, 0.72, 0.8, 0.9, 0.38, 0.9],
  [0.38, 0.42, 0.66, 0.42, 0.66, 0.58, 0.38, 0.58],
];
// A circle of radius r about (cx, cy) as a polygon with n corners.
export function circlePoints(cx = 0.5, cy = 0.5, r = 0.5, n = 64) {
  const pts = [];
  for (let i = 0; i < n; i++) { const t = (2 * Math.PI * i) / n; pts.push(cx + r * Math.cos(t), cy + r * Math.sin(t)); }
  return pts;
}
// Image of (x, y) under M via the core: { x, y, atInfinity, dx, dy }.
export function mapPoint(core, M, x, y) { return applyPoint(core, M, x, y); }
// Images of a flat point list as [[x, y], …] (points at infinity dropped) — for fitBounds.
export function mapPoints(core, M, flat) {
  const out = [];
  for (let i = 0; i < flat.length; i += 2) {
    const r = applyPoint(core, M, flat[i], flat[i + 1]);
    if (r.ok && !r.atInfinity) out.push([r.x, r.y]);
  }
  return out;
}
// Labels' numbers come from display.js (the old names stay for the figures that import them here):
// fmt(x, digits = 2) a coordinate, up to 2 decimals; fmtPoint(p) "(x, y)" or "∞ (direction dx, dy)".
export { formatCoordinate as fmt, formatPoint as fmtPoint } from './display.js';
