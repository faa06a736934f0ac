// plot.js — a JS wrapper around the C++ WebGL2 renderer (core.Plot2D, src/web/plot2d.cpp): one canvas,
// an HTML overlay for text labels, ResizeObserver-driven redraws, and automatic view fitting.
//
// API
//   import { createPlot, fitBounds, IDENTITY } from './plot.js';
//   const plot = createPlot(container, core, { label: 'accessible description', className });
//   plot.draw((p) => {                       // p is the Plot2D: p.addGrid(M, …), p.addPolygon(M, pts, …) …
//     …; return [{ x, y, text, className, anchor: 'ne' }]  // optional labels in world coordinates
//   }, { view: [xmin, xmax, ymin, ymax] });  // or fitBounds(points); also fit: true (height follows the
//                                            view), avoid: [flat world polygons labels must not cover],
//                                            listUnplaced: true (labels with no free place listed below)
//   plot.redraw()                            // repeat the last draw (e.g. after a size change: automatic)
//   plot.worldToScreen(x, y) -> {x, y} CSS px relative to the canvas
//   plot.canvas, plot.overlay, plot.element, plot.gl (the Plot2D), plot.destroy()
// The first successful frame on the page sets performance.mark('tl-first-frame') (the load benchmark
// reads it). If WebGL2 is missing, the plot shows a message instead of a blank box.
import { applyPoint } from './core.js';
import { formatCoordinate } from './display.js';

export const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];
let plotCount = 0;
// Label anchors tried around a point, in this order after the preferred one (CSS: .plot-label.anchor-*).
const ANCHORS = ['ne', 'nw', 'se', 'sw', 'n', 's', 'e', 'w'];
// Tick numbers at least this many CSS pixels apart along each axis.
const TICK_GAP = { x: 34, y: 22 };
// opts.fit: the plot's height in CSS px, and at most this share of the window's height.
const FRAME_HEIGHT = { min: 180, max: 520, viewport: 0.6 };

// The renderer's tick step (plot2d.cpp, Axes): 1, 2, 5, 10, 20, 50 … units, ticks >= 18 CSS px apart.
function tickStep(scale, dpr) {
  let step = 1;
  for (let e = 0; step * scale < 18 * dpr && e < 30; ++e) step *= (e % 3 === 1) ? 2.5 : 2;
  return step;
}
// The smallest of 1, 2, 5 × 10^k that is a whole multiple of `tick` and at least `gap` CSS px long.
function labelStep(tick, css, gap) {
  for (let e = 0; e < 40; e++) {
    const s = [1, 2, 5][e % 3] * 10 ** Math.floor(e / 3);
    const m = s / tick;
    if (s >= tick && Math.abs(m - Math.round(m)) < 1e-9 && s * css >= gap) return s;
  }
  return tick;
}
const rectsMeet = (a, b) => !(a.right <= b.left || a.left >= b.right || a.bottom <= b.top || a.top >= b.bottom);
// Does the rectangle (DOMRect) overlap the convex polygon [[x, y], …]? Separating axes: the rectangle's
// two and the polygon's edge normals.
function rectHitsPolygon(r, poly) {
  const corners = [[r.left, r.top], [r.right, r.top], [r.right, r.bottom], [r.left, r.bottom]];
  const axes = [[1, 0], [0, 1]];
  for (let i = 0; i < poly.length; i++) {
    const [x0, y0] = poly[i], [x1, y1] = poly[(i + 1) % poly.length];
    if (x1 !== x0 || y1 !== y0) axes.push([y0 - y1, x1 - x0]);
  }
  for (const [ax, ay] of axes) {
    let a0 = Infinity, a1 = -Infinity, b0 = Infinity, b1 = -Infinity;
    for (const [x, y] of corners) { const d = x * ax + y * ay; a0 = Math.min(a0, d); a1 = Math.max(a1, d); }
    for (const [x, y] of poly) { const d = x * ax + y * ay; b0 = Math.min(b0, d); b1 = Math.max(b1, d); }
    if (a1 <= b0 || b1 <= a0) return false;
  }
  return true;
}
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
  let axesDrawn = false;
  if (gl) {   // note whether the scene drew axes: those get numbers at their ticks (placeTicks)
    const addAxes = gl.addAxes;
    gl.addAxes = (...args) => { axesDrawn = true; return addAxes.apply(gl, args); };
  }
  // labels that find no free place beside their point (opts.listUnplaced) are listed under the plot
  const aside = document.createElement('ul');
  aside.className = 'plot-aside';
  aside.hidden = true;
  element.after(aside);

  // Screen boxes of everything labels must not cover: the opts.avoid polygons (world, flat lists).
  function obstacles() {
    return (lastOpts.avoid || []).map((flat) => {
      const pts = [];
      for (let i = 0; i + 1 < flat.length; i += 2) {
        const s = gl.worldToScreen(flat[i], flat[i + 1]);
        if (Number.isFinite(s.x) && Number.isFinite(s.y)) pts.push([s.x, s.y]);
      }
      return pts;
    }).filter((pts) => pts.length >= 3);
  }

  function placeLabels() {
    overlay.replaceChildren();
    aside.replaceChildren();
    const w = canvas.clientWidth, h = canvas.clientHeight;
    const box = overlay.getBoundingClientRect();
    const obs = obstacles().map((pts) => pts.map(([x, y]) => [x + box.left, y + box.top]));
    const strict = !!lastOpts.listUnplaced;   // else a label with no free place takes its preferred one
    const placed = [];
    const fits = (r) => r.left >= box.left + 1 && r.right <= box.right - 1 && r.top >= box.top + 1 && r.bottom <= box.bottom - 1
      && placed.every((q) => !rectsMeet(r, q)) && obs.every((poly) => !rectHitsPolygon(r, poly));
    const listed = [];
    // a label must sit nearer its own point than any other labelled point (else it names the wrong one)
    const spots = labels.filter((l) => Number.isFinite(l.x) && Number.isFinite(l.y))
      .map((l) => { const s = gl.worldToScreen(l.x, l.y); return [s.x + box.left, s.y + box.top]; });
    const dist = ([x, y], r) => Math.hypot(Math.max(r.left - x, 0, x - r.right), Math.max(r.top - y, 0, y - r.bottom));
    const own = (r, at) => spots.every((q) => (Math.abs(q[0] - at[0]) < 0.5 && Math.abs(q[1] - at[1]) < 0.5) || dist(q, r) > dist(at, r));
    for (const l of labels) {
      if (!Number.isFinite(l.x) || !Number.isFinite(l.y)) continue;
      const s = gl.worldToScreen(l.x, l.y);
      if (s.x < -2 || s.y < -2 || s.x > w + 2 || s.y > h + 2) { if (strict) listed.push(l); continue; }
      const div = document.createElement('div');
      div.textContent = l.text;
      div.style.left = `${s.x}px`;
      div.style.top = `${s.y}px`;
      if (l.color) div.style.color = l.color;
      overlay.appendChild(div);
      // the preferred anchor, then the other corners and sides around the point: the first one inside the
      // plot, off the labels already placed and off the shapes to avoid wins
      const first = l.anchor || 'ne';
      const order = [first, ...ANCHORS.filter((x) => x !== first)];
      let chosen = null;
      for (const a of order) {
        div.className = `plot-label ${l.className || ''} anchor-${a}`;
        const r = div.getBoundingClientRect();
        if (fits(r) && own(r, [s.x + box.left, s.y + box.top])) { chosen = r; break; }
      }
      if (!chosen && strict) { div.remove(); listed.push(l); continue; }
      if (!chosen) { div.className = `plot-label ${l.className || ''} anchor-${first}`; chosen = div.getBoundingClientRect(); }
      placed.push(chosen);
    }
    for (const l of listed) {
      const li = document.createElement('li');
      li.textContent = l.text;
      // the label's colour as a swatch; the text stays in the page's ink (the plot colours are too light
      // for text on the page background)
      if (l.color) li.style.setProperty('--swatch', l.color);
      aside.appendChild(li);
    }
    aside.hidden = listed.length === 0;
    if (axesDrawn) placeTicks(box, fits, placed);
  }

  // Numbers at the axes' ticks: every tick the renderer draws, or every 2nd, 5th, 10th … of them (a "nice"
  // step of 1, 2, 5 × 10^k that stays a multiple of the tick step) so that numbers stay TICK_GAP apart; a
  // number that would cover a label, a shape to avoid or leave the plot is left out.
  function placeTicks(box, fits, placed) {
    const v = gl.viewBounds();
    const scale = v.width / (v.xmax - v.xmin);            // buffer pixels per unit (as plot2d.cpp)
    const css = scale / v.pixelRatio;                       // CSS pixels per unit
    const tick = tickStep(scale, v.pixelRatio);
    const o = gl.worldToScreen(0, 0);
    const axes = [
      { along: 'x', step: labelStep(tick, css, TICK_GAP.x), min: v.xmin, max: v.xmax },
      { along: 'y', step: labelStep(tick, css, TICK_GAP.y), min: v.ymin, max: v.ymax },
    ];
    for (const a of axes) {
      for (let k = Math.ceil(a.min / a.step); k * a.step <= a.max; k++) {
        if (k === 0) continue;
        const value = k * a.step;
        const s = a.along === 'x' ? gl.worldToScreen(value, 0) : gl.worldToScreen(0, value);
        const div = document.createElement('div');
        div.className = `plot-tick tick-${a.along}`;
        div.dataset.value = String(value);
        div.textContent = formatCoordinate(value);
        div.style.left = `${s.x}px`;
        div.style.top = `${s.y}px`;
        overlay.appendChild(div);
        let r = div.getBoundingClientRect();
        if (r.bottom > box.bottom - 1 || r.left < box.left + 1) {   // the axis runs along the plot's edge: the other side
          div.classList.add('tick-flip');
          r = div.getBoundingClientRect();
        }
        if (!fits(r) || (a.along === 'x' ? Math.abs(s.x - o.x) : Math.abs(s.y - o.y)) < 4) { div.remove(); continue; }
        placed.push(r);
      }
    }
  }

  // opts.fit: the plot's height follows the view's shape (width × view height / view width, within
  // FRAME_HEIGHT), so the content fills the plot instead of sitting in a band of empty plane.
  function frame(view) {
    const w = element.clientWidth;
    if (!w) return;
    const aspect = (view[3] - view[2]) / (view[1] - view[0]);
    const max = Math.max(FRAME_HEIGHT.min, Math.min(FRAME_HEIGHT.max, window.innerHeight * FRAME_HEIGHT.viewport));
    const h = Math.round(Math.max(FRAME_HEIGHT.min, Math.min(max, w * aspect)));
    if (element.style.height !== `${h}px`) element.style.height = `${h}px`;
  }

  function redraw() {
    if (!gl || !lastScene) return false;
    if (lastOpts.view && lastOpts.fit) frame(lastOpts.view);
    if (canvas.clientWidth === 0 || canvas.clientHeight === 0) return false;
    gl.clear();
    if (lastOpts.view) gl.setView(...lastOpts.view);
    axesDrawn = false;
    labels = lastScene(gl) || [];
    const ok = gl.render();
    if (ok && !firstFrameMarked) {
      firstFrameMarked = true;
      performance.mark('tl-first-frame');
    }
    element.dataset.frames = String(Number(element.dataset.frames || 0) + 1);
    const vb = gl.viewBounds();
    element.dataset.view = [vb.xmin, vb.xmax, vb.ymin, vb.ymax].join(',');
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
      aside.remove();
    },
    // CSS pixels per world unit in the current frame (for sizes given on screen, e.g. arrow heads)
    pixelsPerUnit() {
      const v = lastOpts.view;
      if (!v) return 1;
      return Math.min(canvas.clientWidth / (v[1] - v[0]), canvas.clientHeight / (v[3] - v[2])) || 1;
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
// The unit square (fill, outline) with the letter F inside it (filled with `letter`; '' leaves it out),
// all mapped by M, into the Plot2D p.
export function addLetterSquare(p, M, { fill, stroke, width, dashed, letter }) {
  p.addPolygon(M, UNIT_SQUARE, fill, stroke, width, dashed);
  if (letter) for (const piece of LETTER_F) p.addPolygon(M, piece, letter, '', 0, false);
}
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

// A rotation's turn: for M a rotation (the core's classify says rigid, orientation kept, not the identity
// nor a translation) { angle (radians, in (−π, π]), cx, cy } — the centre is the one fixed point,
// (I − L)·c = t; otherwise null.
export function rotationOf(M, cls) {
  if (!cls || !cls.isRigid || cls.reflection || !cls.invertible) return null;
  const [a, b, tx, c, d, ty] = M;
  const angle = Math.atan2(c, a);
  if (Math.abs(angle) < 1e-9) return null;   // the identity or a translation: a straight arrow says it
  const det = (1 - a) * (1 - d) - b * c;
  if (!(Math.abs(det) > 1e-12)) return null;
  return { angle, cx: ((1 - d) * tx + b * ty) / det, cy: (c * tx + (1 - a) * ty) / det };
}

// ARC: how a rotation's step is drawn — the arc's corners every STEP_DEG degrees, an arrow head HEAD_PX
// long at its end, the centre marked by a ring CENTRE_PX wide.
const ARC = { STEP_DEG: 3, HEAD_PX: 12, CENTRE_PX: 3 };

// The step of one point from `from` to `to` under M, drawn as what M does: a rotation as an arc about
// its centre sweeping its angle (the shorter way, |angle| <= 180°) with an arrow head at the end and the
// centre marked; anything else as a straight arrow. `rot` = rotationOf(M, cls). Returns the centre or null.
export function addStepArrow(plot, p, rot, from, to, color, width) {
  const [x0, y0] = from, [x1, y1] = to;
  if (!rot) { p.addArrow(x0, y0, x1, y1, color, width); return null; }
  const { angle, cx, cy } = rot;
  color = opaque(color);   // the arc's short pieces overlap at their joints: a see-through colour would bead
  const rx = x0 - cx, ry = y0 - cy;
  const r = Math.hypot(rx, ry);
  const ppu = plot.pixelsPerUnit();
  if (!(r * ppu > 2)) return null;            // the point is the centre: it does not move
  const at = (phi) => [cx + rx * Math.cos(phi) - ry * Math.sin(phi), cy + rx * Math.sin(phi) + ry * Math.cos(phi)];
  const head = Math.min(Math.abs(angle) / 2, ARC.HEAD_PX / (r * ppu)) * Math.sign(angle);
  const sweep = angle - head;
  const n = Math.max(2, Math.ceil(Math.abs(sweep) / (ARC.STEP_DEG * Math.PI / 180)));
  const pts = [];
  for (let i = 0; i <= n; i++) pts.push(...at((sweep * i) / n));
  p.addPolyline(IDENTITY, pts, color, width, false, false);
  const [bx, by] = at(sweep);
  p.addArrow(bx, by, x1, y1, color, width);
  p.addRing(cx, cy, color, ARC.CENTRE_PX, 1.5);
  return [cx, cy];
}
// '#rrggbbaa' as the opaque colour it shows on white ('#rrggbb'); other spellings as they are.
function opaque(color) {
  const m = /^#([0-9a-f]{6})([0-9a-f]{2})$/i.exec(color);
  if (!m) return color;
  const a = parseInt(m[2], 16) / 255;
  const ch = (i) => Math.round(255 - a * (255 - parseInt(m[1].slice(2 * i, 2 * i + 2), 16))).toString(16).padStart(2, '0');
  return `#${ch(0)}${ch(1)}${ch(2)}`;
}

// Points along the arc addStepArrow draws for `from` under the rotation `rot` (for framing a view).
export function arcSamples(rot, [x0, y0], n = 16) {
  if (!rot) return [];
  const rx = x0 - rot.cx, ry = y0 - rot.cy, out = [];
  for (let i = 0; i <= n; i++) {
    const phi = (rot.angle * i) / n;
    out.push([rot.cx + rx * Math.cos(phi) - ry * Math.sin(phi), rot.cy + rx * Math.sin(phi) + ry * Math.cos(phi)]);
  }
  return out;
}
