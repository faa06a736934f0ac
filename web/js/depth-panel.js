// depth-panel.js — the depth panel shared by #fig=projection and #fig=camera: z_ndc against the eye distance
// −z_eye for one near and far (perspective curve, with the orthographic line in grey), and two points A and B
// with their z_ndc and one 24-bit depth step, from the core's depth_figure JSON
// (src/core/viewing/projection_figure.hpp; figDepth, or the "depth" of figCamera). Drawing only: no maths here
// but mapping the distance axis onto the drawing's x in [−2, 2].
//
// API
//   const panel = createDepthPanel(slot, m3, { prefix: 'pj', title, names: { a: 'A', b: 'B' } });
//   panel.controls      the element for a figure's own near/far/A/B controls (empty otherwise)
//   panel.show(depth)   draw a depth_figure JSON and write the reading (.PREFIX-depth-read, data-order-kept)
//   panel.none(text)    no curve (e.g. an orthographic view with near <= 0): the text instead
//   panel.root, panel.view, panel.destroy()
// Class names (tests and CSS): .PREFIX-depth (the section), .PREFIX-depth-controls, .PREFIX-depth-read.
import { el, num, createView3d, colour } from './fig3d-util.js';

const C = { a: '#b04a17', b: '#c02a5a', curve: '#2457c5', ortho: '#9aa3b2', frame: '#5c6675' };

export function createDepthPanel(slot, m3, { prefix = 'dp', title = 'Depth after the divide: z_ndc against the distance −z_eye', names = { a: 'A', b: 'B' } } = {}) {
  const root = el('section', `${prefix}-depth`);
  root.setAttribute('aria-labelledby', `${prefix}-depth-title`);
  root.innerHTML = `
      <h2 id="${prefix}-depth-title"></h2>
      <p class="f3-note">gluPerspective's z_ndc = (f + n)/(f − n) + 2 f n / ((f − n) z_eye) goes from −1 at near to 1 at far, always
        increasing: two points never swap (their order is kept), but most of the range is used up close to the eye, so a
        depth-buffer step covers more and more distance toward far. The grey line is the orthographic (linear) depth.</p>
      <div class="${prefix}-depth-row dp-depth-row">
        <div class="${prefix}-depth-controls dp-depth-controls"></div>
        <div class="${prefix}-slot-d"></div>
      </div>
      <p class="${prefix}-depth-read pj-point" aria-live="polite"></p>`;
  root.querySelector('h2').textContent = title;
  slot.append(root);
  const read = root.querySelector(`.${prefix}-depth-read`);
  let depth = null;
  const view = createView3d(root.querySelector(`.${prefix}-slot-d`), m3, { label: `z_ndc against the eye distance, with ${names.a} and ${names.b}`,
    yaw: 0, pitch: 0, dist: 3.6, fovy: 40, fitHalfWidth: 2.7, draw: (p) => draw(p) });
  view.canvas.closest('.f3-canvas-wrap').classList.add('f3-wide');
  const X = (dist) => (4 * (dist - depth.near)) / (depth.far - depth.near) - 2;   // distance -> drawing x in [-2, 2]
  function draw(p) {
    if (!depth) return [];
    p.addLines([-2, -1, 0, 2, -1, 0, 2, 1, 0, -2, 1, 0, -2, -1, 0], ...colour(C.frame), 1.5);
    p.addSegments([-2, 0, 0, 2, 0, 0], ...colour(C.ortho, 0.6), 1);
    p.addLines(depth.curve.flatMap(([x, , o]) => [X(x), o, 0]), ...colour(C.ortho), 2);
    p.addLines(depth.curve.flatMap(([x, z]) => [X(x), z, 0]), ...colour(C.curve), 3);
    const lab = [{ at: [-2, -1.08, 0], text: `near ${num(depth.near, 3)}` }, { at: [1.6, -1.08, 0], text: `far ${num(depth.far, 3)}` },
      { at: [-2.35, 1, 0], text: '1' }, { at: [-2.4, -1, 0], text: '−1' }];
    for (const k of ['a', 'b']) {
      const q = depth[k], x = X(-q.z_eye);
      p.addSegments([x, -1, 0, x, q.z_ndc, 0, x, q.z_ndc, 0, -2, q.z_ndc, 0], ...colour(C[k], 0.8), 1.5);
      p.addPoint(x, q.z_ndc, 0, 10, ...colour(C[k]));
      lab.push({ at: [x, q.z_ndc, 0], text: names[k].length <= 2 ? names[k] : names[k].replace(/^the /, '') });
    }
    return lab;
  }
  return {
    root, view,
    controls: root.querySelector(`.${prefix}-depth-controls`),
    show(j) {
      depth = j;
      const a = j.a, b = j.b;
      read.textContent = `${names.a} at ${num(-a.z_eye)}: z_ndc = ${num(a.z_ndc, 6)} (one 24-bit step ≈ ${num(a.eye_step_24bit, 6)}); `
        + `${names.b} at ${num(-b.z_eye)}: z_ndc = ${num(b.z_ndc, 6)} (step ≈ ${num(b.eye_step_24bit, 6)}). `
        + (j.order_kept ? 'The order is kept: the nearer point has the smaller z_ndc.' : 'The order is not kept.');
      read.dataset.orderKept = String(j.order_kept);
      view.now();
    },
    none(text) { depth = null; read.textContent = text; delete read.dataset.orderKept; view.now(); },
    destroy() { view.destroy(); root.remove(); },
  };
}
