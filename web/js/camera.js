// camera.js — the "Camera" figure (#fig=camera): the camera, its view volume and NDC. Three views of one scene
// (a ground grid, a red box, a blue sphere, a letter F, a paper plane):
//   the world view   (orbit): the scene, the camera (its eye, right / up / back axes, the up given), its view
//                    volume (frustum or box) as lines, the eye and target handles, the picked pixel's ray;
//   the camera view  what the camera sees: Plot3D drawn with the core's V and P (setMatrices; GL clips);
//                    click a pixel, or move the crosshair with the arrow keys and press Enter, to pick;
//   the NDC view     (orbit): the scene clipped to the view volume, morphed from world space (t = 0) to NDC
//                    (t = 1) with the cube [−1, 1]³: the frustum becomes the cube.
// Every matrix (V = gluLookAt, P = gluPerspective / glFrustum / glOrtho, P·V) as a live table; the depth panel
// (depth-panel.js, shared with projection.js) for the current near and far.
//
// Deep link / mount params: #fig=camera&kind=perspective|frustum|orthographic&eye=4,3,5&target=0,0,0&up=0,1,0
//   &fovy=60&aspect=1.5&near=1&far=20&lrbt=-1,1,-1,1&t=1   (hash-params.js decodes them; the core checks them:
//   a bad one is named and its default kept).
// Every number comes from the core (src/core/viewing/camera_figure.hpp through src/web/3d/bindings_camera.cpp);
// typed numbers are read by the core's evalNumber. mount(container, { params }) -> { unmount(), state() }
import { formatEntry } from './display.js';
import { decodeNumberList } from './hash-params.js';
import { el, vecText, num, linkCss, load3d, call3d, createView3d, createHandle, createVectorField, createNumberControl,
  createReadout, colour, rayPlane, setText, setHtml, FIG3D_LIMITS } from './fig3d-util.js';
import { createPlot3d } from './plot3d.js';
import { createDepthPanel } from './depth-panel.js';

// Limits of the controls (the core's kCameraMaxCoord / kCameraMaxDepth bound what may be typed).
export const CAMERA_LIMITS = Object.freeze({ CROSS_STEP: 8, CROSS_STEP_FAST: 40, MAX_ABS: 1000 });
export const CAMERA_DEFAULTS = Object.freeze({
  kind: 'perspective', eye: [4, 3, 5], target: [0, 0, 0], up: [0, 1, 0], fovy: 60, aspect: 1.5, near: 1, far: 20,
  left: -1, right: 1, bottom: -1, top: 1, t: 1,
});
const KINDS = [['perspective', 'perspective (gluPerspective: fovy, aspect, near, far)'], ['frustum', 'frustum (glFrustum: l, r, b, t, n, f)'],
  ['orthographic', 'orthographic (glOrtho: l, r, b, t, n, f)']];
const C = { volume: '#6b4fa0', eye: '#1e8a4c', target: '#b04a17', ray: '#e07b00', pick: '#ffcc00', right: '#c0392b', up: '#2a9d5b', back: '#2e6fd8', grid: '#8a8f98', cube: '#333333' };

function matrixTable(rows, cls, label) {
  const body = rows.map((r) => `<tr>${r.map((x) => `<td>${formatEntry(x, 4)}</td>`).join('')}</tr>`).join('');
  return `<div class="pj-wrap"><table class="pj-matrix ${cls}" aria-label="${label}"><tbody>${body}</tbody></table></div>`;
}
const flat = (rows) => rows.flat();

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss('projection', 'camera');
  const m3 = await load3d();
  const fig = (s) => call3d(m3, 'figCamera', JSON.stringify(s));

  // ---- the link's parameters: each checked by the core on its own, a bad one named and its default kept ----
  let S = { ...CAMERA_DEFAULTS, eye: [...CAMERA_DEFAULTS.eye], target: [...CAMERA_DEFAULTS.target], up: [...CAMERA_DEFAULTS.up] };
  const problems = [];
  const tryParam = (name, patch) => {
    const next = { ...S, ...patch };
    const r = fig(next);
    if (r.ok) S = next; else problems.push(`${name}=${params.get(name)}: ${r.error}; the default is used`);
  };
  if (params.has('kind')) {
    const k = params.get('kind') === 'ortho' ? 'orthographic' : params.get('kind');
    if (KINDS.some(([n]) => n === k)) tryParam('kind', { kind: k });
    else problems.push(`kind=${params.get('kind')} is not perspective, frustum or orthographic; perspective is used`);
  }
  for (const [name, len, keys] of [['eye', 3, null], ['target', 3, null], ['up', 3, null], ['lrbt', 4, ['left', 'right', 'bottom', 'top']],
    ['fovy', 1, null], ['aspect', 1, null], ['near', 1, null], ['far', 1, null], ['t', 1, null]]) {
    if (!params.has(name)) continue;
    const d = decodeNumberList(params.get(name), len, CAMERA_LIMITS.MAX_ABS);
    if (!d.ok) { problems.push(`${name}=${params.get(name)} ${d.error}; the default is used`); continue; }
    if (keys) tryParam(name, Object.fromEntries(keys.map((k, i) => [k, d.value[i]])));
    else tryParam(name, { [name]: len === 1 ? d.value[0] : d.value });
  }

  const root = el('section', 'figure figure-camera');
  root.setAttribute('aria-labelledby', 'cam-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="cam-title">The camera: its view volume, its picture and NDC</h1>
      <p class="lead">gluLookAt's V takes the world to the camera (eye at the origin, looking down −z, y up); the projection P
        takes the view volume — a frustum for a perspective, a box for an orthographic view — to clip space, and the divide by w
        to the NDC cube [−1, 1]³. Drag the eye and the target (or focus them and use the arrow keys, PageUp/PageDown for z),
        type any number, and move t to watch the frustum become the cube.</p>
    </header>
    <p class="cam-problem dp-message" role="status" hidden></p>
    <div class="cam-controls">
      <div class="cam-kind"><label for="cam-kind">Projection</label> <select id="cam-kind"></select></div>
      <div class="cam-vectors"></div>
      <div class="cam-numbers"></div>
      <p id="cam-msg" class="dp-message" role="alert" hidden></p>
      <p class="deeplink-row"><a class="deeplink" href="#fig=camera">Link to this view</a></p>
    </div>
    <div class="cam-views">
      <section class="cam-view cam-world" aria-labelledby="cam-w-title"><h2 id="cam-w-title">World: the scene, the camera and its view volume</h2><div class="cam-slot-w"></div></section>
      <section class="cam-view cam-cam" aria-labelledby="cam-c-title"><h2 id="cam-c-title">What the camera sees (P·V, clipped)</h2>
        <div class="cam-slot-c"></div>
        <p class="f3-note">Click an object to pick it, or focus the picture, move the crosshair with the arrow keys (Shift: faster) and press Enter.</p>
        <p class="cam-pick pj-point" aria-live="polite">Nothing picked yet.</p></section>
      <section class="cam-view cam-ndc" aria-labelledby="cam-n-title"><h2 id="cam-n-title">World → NDC: the morph</h2>
        <div class="cam-t"></div><div class="cam-slot-n"></div>
        <p class="f3-note cam-n-note"></p></section>
    </div>
    <section class="cam-matrices" aria-label="The matrices">
      <div><h2>V = gluLookAt(eye, target, up)</h2><div class="cam-mv"></div></div>
      <div><h2 class="cam-p-title">P</h2><div class="cam-mp"></div></div>
      <div><h2>P·V (world → clip)</h2><div class="cam-mpv"></div></div>
    </section>
    <p class="caption cam-legend"></p>
    <div class="cam-depth"></div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.cam-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.cam-problem').hidden = false; }
  $('.cam-legend').innerHTML = [[C.volume, 'the view volume'], [C.eye, 'the eye'], [C.target, 'the target'], [C.right, 'right u'],
    [C.up, 'true up v'], [C.back, 'back w'], [C.ray, 'the picked ray'], [C.pick, 'the picked object']]
    .map(([c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');

  let last = null, pickJ = null;
  const msg = $('#cam-msg');
  // ---- the controls ----
  const sel = $('#cam-kind');
  for (const [k, text] of KINDS) sel.append(new Option(text, k));
  const vecs = {};
  for (const [k, label] of [['eye', 'eye'], ['target', 'target'], ['up', 'up']]) {
    vecs[k] = createVectorField(m3, $('.cam-vectors'), { id: `cam-${k}`, label, value: S[k], onChange: (v) => update({ [k]: v }) });
  }
  const nums = {};
  const NUMS = [['fovy', 'fovy (degrees)', 1, 179, 1, ['perspective']], ['aspect', 'aspect (width / height)', 0.25, 4, 0.05, ['perspective']],
    ['left', 'left l', -10, 10, 0.1, ['frustum', 'orthographic']], ['right', 'right r', -10, 10, 0.1, ['frustum', 'orthographic']],
    ['bottom', 'bottom b', -10, 10, 0.1, ['frustum', 'orthographic']], ['top', 'top t', -10, 10, 0.1, ['frustum', 'orthographic']],
    ['near', 'near n', -10, 50, 0.05, null], ['far', 'far f', 0.1, 200, 0.5, null]];
  const readout = createReadout(() => writeReadout());
  for (const [k, label, min, max, step, kinds] of NUMS) {
    const box = el('div', 'cam-num');
    box.dataset.kinds = kinds ? kinds.join(' ') : 'all';
    $('.cam-numbers').append(box);
    nums[k] = createNumberControl(m3, box, { id: `cam-${k}`, label, min, max, step, value: S[k],
      onChange: (x, o) => update({ [k]: x }, o && o.dragging), onEnd: () => readout.flush() });
  }
  const tCtl = createNumberControl(m3, $('.cam-t'), { id: 'cam-t', label: 'morph t (0: world, 1: NDC)', min: 0, max: 1, step: 0.01, value: S.t,
    onChange: (x, o) => update({ t: x }, o && o.dragging), onEnd: () => readout.flush() });
  sel.addEventListener('change', () => {
    // a new kind starts from what the camera showed: glFrustum takes the near rectangle, glOrtho the target's
    const k = sel.value, r = k === 'orthographic' ? last.target_rect : last.near_rect;
    const patch = { kind: k };
    if (S.kind === 'perspective' || k === 'orthographic' || S.kind === 'orthographic') Object.assign(patch, { left: r.left, right: r.right, bottom: r.bottom, top: r.top });
    if (k === 'perspective' && S.kind !== 'perspective') Object.assign(patch, { aspect: Math.min(4, Math.max(0.25, last.aspect)) });
    if (!update(patch)) sel.value = S.kind;
  });

  // ---- the three views ----
  const vw = createView3d($('.cam-slot-w'), m3, { label: 'The world: the scene, the camera with its axes, its view volume', yaw: 80, pitch: 30, dist: 14, fovy: 40,
    target: [1.5, 1.2, 2], draw: (p) => drawWorld(p), onView: () => placeHandles(), fitHalfWidth: 4.5 });
  const handles = {};
  for (const [k, c] of [['eye', C.eye], ['target', C.target]]) {
    handles[k] = createHandle(vw, { name: `the ${k}: drag, or arrow keys and PageUp/PageDown (Shift: faster)`, color: c,
      onDrag: (ray) => {
        const back = vw.plot.cameraAxes().back;
        const q = rayPlane(ray, S[k], back);
        if (q) update({ [k]: q.map((x) => Math.max(-50, Math.min(50, x))) }, true);
      },
      onKey: (dx, dy, dz, shift) => {
        const s = FIG3D_LIMITS.VECTOR_KEY_STEP * (shift ? 5 : 1);
        update({ [k]: [S[k][0] + dx * s, S[k][1] + dy * s, S[k][2] + dz * s] });
      },
      onEnd: () => readout.flush() });
    handles[k].element.classList.add(`cam-h-${k}`);
  }
  function placeHandles() { handles.eye.place(S.eye); handles.target.place(S.target); }

  const cwrap = el('div', 'cam-canvas-wrap');
  $('.cam-slot-c').append(cwrap);
  const pc = createPlot3d(cwrap, m3, { label: 'What the camera sees', className: 'cam-plot' });
  pc.canvas.tabIndex = 0;
  pc.canvas.setAttribute('aria-roledescription', 'camera picture: click, or arrow keys and Enter, to pick');
  const cross = el('div', 'cam-cross');
  cross.setAttribute('aria-hidden', 'true');
  pc.element.append(cross);
  const crossAt = [0.5, 0.5];   // the crosshair, as fractions of the canvas
  const placeCross = () => { cross.style.left = `${crossAt[0] * 100}%`; cross.style.top = `${crossAt[1] * 100}%`; };
  placeCross();

  const vn = createView3d($('.cam-slot-n'), m3, { label: 'The scene morphed from world space to NDC, with the cube', yaw: 205, pitch: 22, dist: 6, fovy: 40, draw: (p) => drawNdc(p) });

  const objColour = (o, i) => (pickJ && pickJ.hit && pickJ.hit.object === i ? C.pick : o.colour);
  function drawMeshes(p) {
    last.objects.forEach((o, i) => p.addMesh(o.mesh, o.model, ...colour(objColour(o, i)).slice(0, 3), 1, true));
    p.addSegments(last.grid, ...colour(C.grid, 0.7), 1);
  }
  function drawWorld(p) {
    if (!last) return [];
    drawMeshes(p);
    const cam = last.camera, e = cam.eye;
    const corners = last.corners;
    p.addSegments(last.edges.flatMap(([a, b]) => [...corners[a], ...corners[b]]), ...colour(C.volume), 2);
    // the eye's lines to the near corners (perspective): the apex of the frustum
    if (last.kind !== 'orthographic') p.addSegments([0, 1, 2, 3].flatMap((i) => [...e, ...corners[i]]), ...colour(C.volume, 0.45), 1);
    p.addPoint(...e, 12, ...colour(C.eye));
    p.addPoint(...cam.target, 10, ...colour(C.target));
    for (const [k, c] of [['right', C.right], ['true_up', C.up], ['back', C.back]]) {
      const a = cam[k];
      p.addArrow(...e, e[0] + a[0], e[1] + a[1], e[2] + a[2], 2, ...colour(c));
    }
    const labels = [{ at: e, text: 'eye' }, { at: cam.target, text: 'target' }];
    if (pickJ) {
      const end = pickJ.hit ? pickJ.hit.point : pickJ.far_point;
      p.addLines([...pickJ.near_point, ...end], ...colour(C.ray), 3);
      if (pickJ.hit) p.addPoint(...pickJ.hit.point, 10, ...colour(C.ray));
    }
    return labels;
  }
  function drawCamera() {
    if (!pc.gl || !last) return;
    pc.gl.setMatrices(flat(last.view), flat(last.projection));
    pc.gl.setBackground(0.97, 0.98, 1);
    pc.draw((p) => { drawMeshes(p); return []; });
  }
  function drawNdc(p) {
    if (!last) return [];
    const c = [-1, 1];
    const cube = [];
    for (const a of c) for (const b of c) cube.push(-1, a, b, 1, a, b, a, -1, b, a, 1, b, a, b, -1, a, b, 1);
    p.addSegments(cube, ...colour(C.cube, 0.5), 1.5);
    for (const g of last.morph) {
      if (!g.segments.length) continue;
      const i = last.objects.findIndex((o) => o.name === g.name);
      const col = g.name === 'view volume' ? C.volume : i >= 0 ? objColour(last.objects[i], i) : C.grid;
      p.addSegments(g.segments, ...colour(col), g.name === 'grid' ? 1 : 2);
    }
    return [{ at: [1, -1, -1], text: 'x' }, { at: [-1, 1, -1], text: 'y' }, { at: [-1, -1, 1], text: 'z (far)' }];
  }

  // ---- picking ----
  function pickAt(fx, fy) {
    const w = pc.canvas.clientWidth, h = pc.canvas.clientHeight;
    if (!(w > 0 && h > 0)) return;
    const r = call3d(m3, 'figCameraPick', JSON.stringify(S), fx * w, fy * h, w, h);
    if (!r.ok) { setText($('.cam-pick'), `The pick was refused: ${r.error}`); return; }
    pickJ = r.j;
    const j = pickJ;
    root.dataset.picked = j.hit ? j.hit.name : 'nothing';
    setText($('.cam-pick'), `Pixel (${num(j.pixel[0], 1)}, ${num(j.pixel[1], 1)}) of ${num(j.size[0], 0)} × ${num(j.size[1], 0)}, NDC ${vecText(j.ndc, 3)}: `
      + `unprojected near point ${vecText(j.near_point, 3)}, far point ${vecText(j.far_point, 3)}. `
      + (j.hit ? `Picked: the ${j.hit.name} (a ${j.hit.shape}), hit at ${vecText(j.hit.point, 3)}, ${num(j.hit.t, 3)} along the ray.` : 'Picked: nothing (the ray misses every object).'));
    drawAll();
  }
  pc.canvas.addEventListener('click', (e) => {
    const b = pc.canvas.getBoundingClientRect();
    crossAt[0] = Math.max(0, Math.min(1, (e.clientX - b.left) / b.width));
    crossAt[1] = Math.max(0, Math.min(1, (e.clientY - b.top) / b.height));
    placeCross();
    pickAt(crossAt[0], crossAt[1]);
  });
  pc.canvas.addEventListener('keydown', (e) => {
    const k = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
    if (k) {
      e.preventDefault();
      const s = e.shiftKey ? CAMERA_LIMITS.CROSS_STEP_FAST : CAMERA_LIMITS.CROSS_STEP;
      crossAt[0] = Math.max(0, Math.min(1, crossAt[0] + (k[0] * s) / Math.max(1, pc.canvas.clientWidth)));
      crossAt[1] = Math.max(0, Math.min(1, crossAt[1] + (k[1] * s) / Math.max(1, pc.canvas.clientHeight)));
      placeCross();
    } else if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      pickAt(crossAt[0], crossAt[1]);
    }
  });

  // ---- the depth panel: the box (A) and the sphere (B) at their eye distances ----
  const depth = createDepthPanel($('.cam-depth'), m3, { idPrefix: 'cam', names: { a: 'the box', b: 'the sphere' },
    title: 'Depth after the divide: z_ndc against the distance −z_eye for this near and far' });

  // ---- one state -> every view and readout ----
  function showControls() {
    sel.value = S.kind;
    for (const k of ['eye', 'target', 'up']) vecs[k].set(S[k]);
    for (const [k] of NUMS) nums[k].set(S[k]);
    tCtl.set(S.t);
    root.querySelectorAll('.cam-num').forEach((b) => { b.hidden = !(b.dataset.kinds === 'all' || b.dataset.kinds.split(' ').includes(S.kind)); });
  }
  function writeReadout() {
    if (!last) return;
    const j = last;
    setHtml($('.cam-mv'), matrixTable(j.view, 'cam-m-view', 'V, the view matrix (gluLookAt)'));
    const pname = { perspective: 'gluPerspective(fovy, aspect, n, f)', frustum: 'glFrustum(l, r, b, t, n, f)', orthographic: 'glOrtho(l, r, b, t, n, f)' }[j.kind];
    setText($('.cam-p-title'), `P = ${pname}`);
    setHtml($('.cam-mp'), matrixTable(j.projection, 'cam-m-proj', `P, the projection matrix (${pname})`));
    setHtml($('.cam-mpv'), matrixTable(j.product, 'cam-m-pv', 'P·V, world to clip'));
    const lrbt = `${num(S.left, 3)},${num(S.right, 3)},${num(S.bottom, 3)},${num(S.top, 3)}`;
    const link = `#fig=camera&kind=${S.kind}&eye=${S.eye.map((x) => num(x, 4)).join(',')}&target=${S.target.map((x) => num(x, 4)).join(',')}`
      + `&up=${S.up.map((x) => num(x, 4)).join(',')}${S.kind === 'perspective' ? `&fovy=${num(S.fovy, 4)}&aspect=${num(S.aspect, 4)}` : `&lrbt=${lrbt}`}`
      + `&near=${num(S.near, 4)}&far=${num(S.far, 4)}&t=${num(S.t, 3)}`;
    $('.deeplink').href = link.replace(/−/g, '-');
    setText($('.cam-n-note'), `t = ${num(S.t, 2)}: each point of the scene inside the view volume moves on a straight path from where it is in the world `
      + '(t = 0) to where the divide puts it (t = 1). NDC is left-handed: +z points away from the camera, so this view looks from behind the near face.');
    if (j.depth) depth.show(j.depth); else depth.none('An orthographic view with near ≤ 0 has no perspective depth curve.');
  }
  function drawAll() {
    vw.now();
    drawCamera();
    const b = last.morph_bounds;
    if (vn.plot) vn.plot.setTarget(...b.centre);
    vn.view.dist = Math.max(3, b.radius * 2.8);
    vn.now();
  }
  // Asks the core for the state with `patch`; on a refusal names the field and keeps the last good state.
  function update(patch, dragging = false) {
    const next = { ...S, ...patch };
    const r = fig(next);
    if (!r.ok) {
      msg.textContent = `${r.field}: ${r.error}. The figure keeps the last good camera.`;
      msg.hidden = false;
      root.dataset.error = r.field;
      showControls();
      if (vecs[r.field]) vecs[r.field].refuse(msg.textContent);
      else if (nums[r.field]) nums[r.field].text.setAttribute('aria-invalid', 'true');
      return false;
    }
    msg.hidden = true;
    delete root.dataset.error;
    S = next;
    last = r.j;
    // long line lists as Float64Array: Plot3D reads them in one copy
    last.grid = Float64Array.from(last.grid);
    for (const g of last.morph) g.segments = Float64Array.from(g.segments);
    root.dataset.kind = S.kind;
    if (pickJ && !('t' in patch && Object.keys(patch).length === 1)) { pickJ = null; delete root.dataset.picked; setText($('.cam-pick'), 'The camera moved: pick again.'); }
    cwrap.style.aspectRatio = String(Math.max(0.25, Math.min(4, last.aspect)));
    if (!dragging) showControls(); else { for (const k of ['eye', 'target']) if (k in patch) vecs[k].set(S[k]); }
    drawAll();
    if (dragging) readout.drag(); else readout.now();
    return true;
  }
  update({});
  new ResizeObserver(() => drawCamera()).observe(pc.canvas);
  return {
    state: () => ({ ...S, figure: last, pick: pickJ }),
    unmount() { readout.cancel(); vw.destroy(); vn.destroy(); pc.destroy(); depth.destroy(); root.remove(); },
  };
}
