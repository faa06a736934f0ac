// plot3d.js — a thin JS wrapper around the C++ WebGL2 3D renderer (core3d.Plot3D, src/web/3d/plot3d.hpp
// documents its API): one canvas, an HTML overlay for text labels placed with project(), redraws when the
// canvas changes size, and a message instead of a blank box when WebGL2 is missing.
//
// API
//   import { createPlot3d, colour, model4 } from './plot3d.js';
//   const plot = createPlot3d(container, core3d, { label: 'accessible description', className });
//   plot.draw((p) => {                  // p is the Plot3D: p.addMesh('letterF', model4(R), ...colour('#d0612a')) …
//     …; return [{ at: [x, y, z], text, className }]   // optional labels at world points
//   });
//   plot.redraw()                       // repeat the last draw (also on a size change)
//   plot.project(x, y, z) -> [px, py, depth]   plot.unproject(px, py) -> {origin, direction}
//   plot.canvas, plot.overlay, plot.element, plot.gl (the Plot3D or null), plot.destroy()
//   colour('#rrggbb', alpha = 1) -> [r, g, b, a] in [0, 1]
//   model4(rows3 = identity, t = [0, 0, 0], s = 1) -> 16 numbers (4 rows): [s·R t; 0 0 0 1]
//                                       (rows3: 3 rows of 3, as the core's JSON gives a rotation)
let plotCount = 0;

export function colour(hex, alpha = 1) {
  const h = String(hex).replace('#', '');
  const n = (i) => parseInt(h.slice(i, i + 2), 16) / 255;
  return [n(0), n(2), n(4), alpha];
}

export function model4(rows3 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], t = [0, 0, 0], s = 1) {
  const out = [];
  for (let i = 0; i < 3; ++i) out.push(rows3[i][0] * s, rows3[i][1] * s, rows3[i][2] * s, t[i]);
  out.push(0, 0, 0, 1);
  return out;
}

export function createPlot3d(container, core3d, { label = '3D view', className = '' } = {}) {
  const id = `tl-plot3d-${++plotCount}`;
  const element = document.createElement('div');
  element.className = `plot plot3d ${className}`.trim();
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
    gl = new core3d.Plot3D(`#${id}`);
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

  let lastScene = null;
  // The label spans are kept and moved (a drag redraws every frame: no new elements, and text, class and
  // position are written only when they change, so the page is not laid out again for nothing).
  const spans = [];
  const put = (e, key, v) => { if (e[key] !== v) e[key] = v; };
  function placeLabels(labels) {
    let n = 0;
    for (const l of labels) {
      const [x, y, depth] = gl.project(...l.at);
      if (depth < 0 || depth > 1) continue;
      let e = spans[n];
      if (!e) { e = document.createElement('span'); spans.push(e); overlay.append(e); }
      put(e, 'className', `plot-label anchor-ne ${l.className || ''}`.trim());
      put(e, 'textContent', l.text);
      put(e, 'hidden', false);
      const left = `${x}px`, top = `${y}px`;
      if (e.style.left !== left) e.style.left = left;
      if (e.style.top !== top) e.style.top = top;
      n++;
    }
    for (let i = n; i < spans.length; i++) put(spans[i], 'hidden', true);
  }
  function redraw() {
    if (!gl || !lastScene) return false;
    if (canvas.clientWidth === 0 || canvas.clientHeight === 0) return false;
    gl.clear();
    const labels = lastScene(gl) || [];
    const ok = gl.render();
    element.dataset.frames = String(Number(element.dataset.frames || 0) + 1);
    if (ok) placeLabels(labels);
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
    draw(scene) { lastScene = scene; return redraw(); },
    redraw,
    project: (x, y, z) => (gl ? gl.project(x, y, z) : [0, 0, -1]),
    unproject: (px, py) => (gl ? gl.unproject(px, py) : null),
    destroy() {
      observer.disconnect();
      if (gl) { gl.destroy(); gl.delete(); gl = null; }
      element.remove();
    },
  };
}
