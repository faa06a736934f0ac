// vanishing.js — the "Vanishing points" figure: a street of parallel lines (the road's edges, dashes and cross
// lines, lamp posts, a building) seen through a perspective camera that turns. The camera's picture (image
// coordinates (aspect·x_ndc, y_ndc), computed by the core) is drawn flat with Plot3D (a fixed orthographic front
// view of the plane z = 0) with the picture frame, each family of parallel lines extended to its vanishing point
// and the horizon of the ground; the view zooms out so vanishing points outside the frame are seen. A small world
// view (orbitable) shows the camera, its pyramid of sight and the scene from above.
//   Presets (buttons): one-, two- and three-point perspective. Yaw and pitch: sliders (arrow keys), typed in
//   degrees, or drag / arrow keys on the picture. Readouts: each family's d and vanishing point (or "at infinity"),
//   the count of finite vanishing points explained, the horizon's equation, the view matrix V.
//
// Deep link / mount params:  #fig=vanishing&preset=two&yaw=30&pitch=0&zoom=2  (decoded and bounded in
// hash-params.js decodeVanishingParam; yaw and pitch override the preset's). Every number comes from the core
// (src/core/viewing/vanishing_figure.hpp through src/web/3d/bindings_vanishing.cpp); the router fetches only the
// 3D module (app.js CORE3D_ONLY).
// mount(container, { params }) -> { unmount(), state() }
import { formatEntry } from './display.js';
import { decodeVanishingParam, VANISHING_PARAMS } from './hash-params.js';
import { el, vecText, num, linkCss, load3d, call3d, createView3d, createNumberControl, colour, setText, setHtml } from './fig3d-util.js';
import { createPlot3d } from './plot3d.js';

const C = { z: '#2457c5', x: '#d0612a', y: '#1e8a4c', frame: '#333a45', horizon: '#c02a5a', eye: '#8a2be2' };
const DEFAULTS = { preset: 'two', zoom: 2 };
export const VANISHING_LIMITS = Object.freeze({
  PICTURE_MARGIN: 1.3,    // the picture view shows ±(margin · zoom) about the frame's height (display only)
  KEY_STEP: 1,            // degrees per arrow key on the picture (Shift: x5)
  DRAG_DEG_PER_PX: 0.25,  // degrees per pixel of a drag on the picture
});
const deg = (x) => `${num(x, 4)}°`;
// a x + b y + c = 0 with the zero terms left out (and y = m x + k when not vertical)
function lineText(l0) {
  const s = l0.b < 0 || (l0.b === 0 && l0.a < 0) ? -1 : 1;   // the same line written with b > 0
  const l = { a: s * l0.a, b: s * l0.b, c: s * l0.c };
  const small = (x) => Math.abs(x) < 5e-5;
  const terms = [[l.a, 'x'], [l.b, 'y'], [l.c, '']].filter(([x]) => !small(x));
  const t = terms.map(([x, n], i) => `${x < 0 ? (i ? ' − ' : '−') : i ? ' + ' : ''}${n && Math.abs(Math.abs(x) - 1) < 5e-5 ? '' : `${num(Math.abs(x), 4)}${n ? ' ' : ''}`}${n}`).join('');
  if (small(l.b)) return `${t} = 0, i.e. x = ${num(-l.c / l.a, 4)}`;
  const m = -l.a / l.b, k = -l.c / l.b;
  const rhs = small(m) ? num(k, 4) : `${num(m, 4)} x${small(k) ? '' : ` ${k < 0 ? '−' : '+'} ${num(Math.abs(k), 4)}`}`;
  return `${t} = 0, i.e. y = ${rhs}`;
}
function matrixTable(rows, cls, label) {
  const body = rows.map((r) => `<tr>${r.map((x) => `<td>${formatEntry(x, 4)}</td>`).join('')}</tr>`).join('');
  return `<div class="vp-wrap"><table class="vp-matrix ${cls}" aria-label="${label}"><tbody>${body}</tbody></table></div>`;
}

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss('vanishing');
  const m3 = await load3d();
  const first = call3d(m3, 'figVanishing', 0, 0);
  const presets = first.j.presets;
  // the link (the router has named bad values already and left them out; checked again for a direct mount)
  const got = {};
  for (const k of ['preset', 'yaw', 'pitch', 'zoom']) {
    if (!params.has(k)) continue;
    const r = decodeVanishingParam(k, params.get(k));
    if (r.ok) got[k] = r.value;
  }
  const start = presets.find((p) => p.name === (got.preset || DEFAULTS.preset));
  let yaw = got.yaw ?? start.yaw, pitch = got.pitch ?? start.pitch, zoom = got.zoom ?? DEFAULTS.zoom;
  let last = null;

  const root = el('section', 'figure figure-vanishing');
  root.setAttribute('aria-labelledby', 'vp-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="vp-title">Vanishing points and the horizon</h1>
      <p class="lead">Parallel lines in the world meet in the picture at the vanishing point of their direction d: the image
        PV (d, 0) of the point at infinity. A family parallel to the image plane has w = 0 there: its lines stay parallel and
        its vanishing point is at infinity. The vanishing points of every horizontal direction lie on one line, the horizon.
        Turn the camera (sliders, typed degrees, or drag the picture) and zoom out to see vanishing points outside the frame.</p>
    </header>
    <div class="vp-presets" role="group" aria-label="Perspective presets"></div>
    <p class="vp-preset-text f3-note" aria-live="polite"></p>
    <div class="vp-controls"></div>
    <p class="deeplink-row"><a class="deeplink" href="#fig=vanishing">Link to this figure</a></p>
    <div class="vp-views">
      <section class="vp-picture" aria-labelledby="vp-pic-title">
        <h2 id="vp-pic-title">The camera's picture (image coordinates: aspect · x_ndc, y_ndc)</h2>
        <div class="vp-slot-pic"></div>
        <p class="caption vp-legend"></p>
      </section>
      <section class="vp-world" aria-labelledby="vp-world-title">
        <h2 id="vp-world-title">The world, seen from above</h2>
        <div class="vp-slot-world"></div>
        <p class="f3-note">The camera (purple) and its pyramid of sight. Drag or use the arrow keys to turn this view.</p>
      </section>
    </div>
    <p class="vp-count" aria-live="polite"></p>
    <div class="vp-read">
      <h3 class="vp-fam-title">The line families</h3>
      <table class="vp-families" aria-label="The line families">
        <thead><tr><th scope="col">family</th><th scope="col">direction d</th><th scope="col">vanishing point (NDC)</th><th scope="col">what it means</th></tr></thead>
        <tbody></tbody></table>
      <p class="vp-horizon"></p>
      <div class="vp-mats">
        <div><h3>View matrix V (gluLookAt)</h3><div class="vp-view-m"></div></div>
        <div><h3>Projection P (gluPerspective, fovy 60°, aspect 1.5)</h3><div class="vp-proj-m"></div></div>
      </div>
    </div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  $('.vp-legend').innerHTML = [[C.z, 'along the road (z)'], [C.x, 'across (x)'], [C.y, 'vertical (y)'], [C.horizon, 'the horizon'], [C.frame, 'the picture frame']]
    .map(([c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');

  // ---- controls ----
  const buttons = presets.map((p) => {
    const b = el('button', 'vp-preset-btn', p.label);
    b.type = 'button';
    b.dataset.preset = p.name;
    b.addEventListener('click', () => setCamera(p.yaw, p.pitch));
    $('.vp-presets').append(b);
    return b;
  });
  const box = $('.vp-controls');
  const yawC = createNumberControl(m3, box, { id: 'vp-yaw', label: 'yaw (degrees)', min: VANISHING_PARAMS.yaw[0], max: VANISHING_PARAMS.yaw[1], step: 1, value: yaw, unit: '°', onChange: (x) => setCamera(x, pitch) });
  const pitchC = createNumberControl(m3, box, { id: 'vp-pitch', label: 'pitch (degrees)', min: VANISHING_PARAMS.pitch[0], max: VANISHING_PARAMS.pitch[1], step: 1, value: pitch, unit: '°', onChange: (x) => setCamera(yaw, x) });
  const zoomC = createNumberControl(m3, box, { id: 'vp-zoom', label: 'zoom out', min: VANISHING_PARAMS.zoom[0], max: VANISHING_PARAMS.zoom[1], step: 0.5, value: zoom, onChange: (x) => { zoom = x; link(); pic.redraw(); } });

  // ---- the picture: a fixed orthographic front view of z = 0 ----
  const picWrap = el('div', 'f3-canvas-wrap vp-pic-wrap');
  $('.vp-slot-pic').append(picWrap);
  const pic = createPlot3d(picWrap, m3, { label: 'The camera picture', className: 'f3-plot' });
  pic.canvas.tabIndex = 0;
  pic.canvas.setAttribute('aria-roledescription', 'camera picture: arrow keys or a drag turn the camera');
  const FOV = 40, TAN = Math.tan((FOV * Math.PI) / 360);
  function drawPicture(p) {
    if (!last) return [];
    const j = last, cw = pic.canvas.clientWidth, ch = Math.max(1, pic.canvas.clientHeight);
    const fw = j.frame.half_width, fh = j.frame.half_height;
    const H = VANISHING_LIMITS.PICTURE_MARGIN * zoom * fh * Math.max(1, (fw / fh) / (cw / ch));
    p.setTarget(0, 0, 0);
    p.setView(0, 0, H / TAN, FOV, true);
    p.setBackground(1, 1, 1);
    const labels = [];
    const flat = (segs) => segs.flatMap((s) => [s[0], s[1], 0, s[2], s[3], 0]);
    // the frame: the image rectangle, lightly filled by its outline only
    p.addLines([-fw, -fh, 0, fw, -fh, 0, fw, fh, 0, -fw, fh, 0, -fw, -fh, 0], ...colour(C.frame), 2.5);
    const hz = j.horizon;
    if (hz.segment) { p.addSegments(flat([hz.segment]), ...colour(C.horizon, 0.9), 2); }
    for (const f of j.families) {
      if (f.rays.length) p.addSegments(flat(f.rays), ...colour(f.key in C ? C[f.key] : '#555', 0.45), 1.2);
      if (f.segments.length) p.addSegments(flat(f.segments), ...colour(C[f.key]), 2.5);
      const v = f.vanishing;
      if (v.picture) {
        p.addPoint(v.picture[0], v.picture[1], 0, 12, ...colour(C[f.key]));
        labels.push({ at: [v.picture[0], v.picture[1], 0], text: `V${f.key}`, className: `vp-label vp-label-${f.key}` });
      }
    }
    const atInf = j.families.filter((f) => f.vanishing.at_infinity).map((f) => `V${f.key}`);
    if (atInf.length) labels.push({ at: [-fw, -fh, 0], text: `${atInf.join(', ')} at infinity: those lines stay parallel`, className: 'vp-label vp-inf' });
    if (hz.segment) {
      const [x0, y0, x1, y1] = hz.segment;
      // the label where the horizon crosses the frame's left part (or its middle point)
      const t = Math.abs(x1 - x0) > 1e-9 ? Math.max(0, Math.min(1, (-0.8 * fw - x0) / (x1 - x0))) : 0.5;
      labels.push({ at: [x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0], text: 'horizon', className: 'vp-label' });
    }
    return labels;
  }
  // drag and keys on the picture turn the camera
  let drag = null;
  pic.canvas.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; try { pic.canvas.setPointerCapture(e.pointerId); } catch { /* gone */ } });
  pic.canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const k = VANISHING_LIMITS.DRAG_DEG_PER_PX;
    const ny = wrapYaw(yaw - (e.clientX - drag.x) * k), np = clampPitch(pitch + (e.clientY - drag.y) * k);
    drag = { x: e.clientX, y: e.clientY };
    setCamera(Math.round(ny * 100) / 100, Math.round(np * 100) / 100);
  });
  const end = () => { drag = null; };
  pic.canvas.addEventListener('pointerup', end);
  pic.canvas.addEventListener('pointercancel', end);
  pic.canvas.addEventListener('keydown', (e) => {
    const s = VANISHING_LIMITS.KEY_STEP * (e.shiftKey ? 5 : 1);
    const k = { ArrowLeft: [-s, 0], ArrowRight: [s, 0], ArrowUp: [0, s], ArrowDown: [0, -s] }[e.key];
    if (!k) return;
    e.preventDefault();
    setCamera(wrapYaw(yaw + k[0]), clampPitch(pitch + k[1]));
  });
  const wrapYaw = (y) => (y > 180 ? y - 360 : y < -180 ? y + 360 : y);
  const clampPitch = (x) => Math.max(VANISHING_PARAMS.pitch[0], Math.min(VANISHING_PARAMS.pitch[1], x));

  // ---- the world view ----
  const world = createView3d($('.vp-slot-world'), m3, { label: 'The world: the camera, its pyramid of sight and the street', yaw: 35, pitch: 55, dist: 62, fovy: 40, target: [2, 0, -14], fitHalfWidth: 20, draw: (p) => drawWorld(p) });
  function drawWorld(p) {
    if (!last) return [];
    const j = last, cam = j.camera, e = cam.eye, fr = cam.frustum;
    // the ground
    p.addLines([-12, 0, 6, 14, 0, 6, 14, 0, -42, -12, 0, -42, -12, 0, 6], ...colour('#9aa3b2', 0.6), 1);
    for (const f of j.families) p.addSegments(f.world.flat(), ...colour(C[f.key]), 2);
    p.addPoint(...e, 12, ...colour(C.eye));
    p.addSegments(fr.flatMap((q) => [...e, ...q]), ...colour(C.eye, 0.8), 1.5);
    p.addLines([...fr.flat(), ...fr[0]], ...colour(C.eye), 2);
    p.addArrow(...e, e[0] + 8 * cam.dir[0], e[1] + 8 * cam.dir[1], e[2] + 8 * cam.dir[2], 2, ...colour(C.eye));
    return [{ at: e, text: 'camera' }];
  }

  // ---- the readouts ----
  function write(j) {
    setText($('.vp-count'), j.count_text);
    root.dataset.finiteCount = String(j.finite_count);
    root.dataset.preset = j.preset || '';
    setText($('.vp-preset-text'), j.preset_text || `Yaw ${deg(j.camera.yaw)}, pitch ${deg(j.camera.pitch)}: ${j.camera.pitch === 0 ? 'a level camera, the verticals stay parallel' : 'a tilted camera, the verticals meet too'}.`);
    buttons.forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.preset === j.preset)));
    const rowsHtml = j.families.map((f, i) => {
      const v = f.vanishing;
      const at = v.at_infinity
        ? `at infinity, towards ${vecText(v.ndc_direction, 3)}`
        : `${vecText(v.ndc, 4)}${v.behind ? ' (of −d)' : ''}${v.in_frame ? '' : ' — outside the frame'}`;
      return `<tr class="vp-fam-${f.key}"><th scope="row"><span class="swatch lin-swatch" style="--hue:${C[f.key]}"></span> ${f.name} (${f.key})</th>`
        + `<td>${vecText(f.d, 3)}</td><td class="vp-at">${at}</td><td class="vp-note">${j.family_notes[i]}</td></tr>`;
    }).join('');
    setHtml($('.vp-families tbody'), rowsHtml);
    const h = j.horizon;
    setText($('.vp-horizon'), h.at_infinity ? `Horizon: ${h.text}.` : `Horizon (NDC): ${lineText(h.ndc)} — ${h.text}.`);
    setHtml($('.vp-view-m'), matrixTable(j.view, 'vp-m-view', `the view matrix V for yaw ${deg(j.camera.yaw)}, pitch ${deg(j.camera.pitch)}`));
    setHtml($('.vp-proj-m'), matrixTable(j.projection, 'vp-m-proj', 'the projection matrix P'));
    const finite = j.families.filter((f) => !f.vanishing.at_infinity).map((f) => `V${f.key} at ${vecText(f.vanishing.ndc, 2)}`);
    pic.canvas.setAttribute('aria-label', `The camera picture, yaw ${deg(j.camera.yaw)}, pitch ${deg(j.camera.pitch)}: ${j.finite_count} finite vanishing point${j.finite_count === 1 ? '' : 's'}${finite.length ? ` (${finite.join('; ')})` : ''}`);
  }
  function link() {
    const pr = last && last.preset;
    $('.deeplink').href = `#fig=vanishing${pr ? `&preset=${pr}` : ''}&yaw=${encodeURIComponent(num(yaw, 4))}&pitch=${encodeURIComponent(num(pitch, 4))}&zoom=${encodeURIComponent(num(zoom, 4))}`;
  }
  // Asks the core for the camera; a refusal (the core names yaw or pitch) keeps the last good state.
  function setCamera(ny, np) {
    const r = call3d(m3, 'figVanishing', ny, np);
    if (!r.ok) {
      const c = r.field === 'pitch' ? pitchC : yawC;
      c.set(r.field === 'pitch' ? pitch : yaw);
      return false;
    }
    yaw = ny; pitch = np; last = r.j;
    yawC.set(yaw); pitchC.set(pitch);
    write(last);
    link();
    pic.draw(drawPicture);
    world.now();
    return true;
  }
  zoomC.set(zoom);
  setCamera(yaw, pitch);
  return {
    state: () => ({ yaw, pitch, zoom, ...last }),
    unmount() { world.destroy(); pic.destroy(); root.remove(); },
  };
}
