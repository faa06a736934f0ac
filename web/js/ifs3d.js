// ifs3d.js — the 3D IFS view (#fig=ifs3d, #fig=ifs3d&entry=<name>): Sierpinski tetrahedron, Menger
// sponge, 3D fern (and imported 3D entries) as chaos-game points or as the cubes of deterministic level k
// (one mesh of their visible faces, built by the core's cube_mesh, simple lighting), seen through an orbit camera whose look-at and perspective
// matrices come from the core (camera3d.hpp, via IfsLab3D in bindings_ifs.cpp).
// Camera: drag to rotate, wheel or pinch to zoom; with the view focused, arrows rotate and + / − zoom.
// Heavy work runs off the page thread (IfsTask): reading an import, and building a cube level of more
// than coarse_above cubes (Menger level 4: ~0.7 s) — with the busy bar and Cancel over the picture; the
// previous picture, level and status stay until the new mesh is there (Cancel: they stay for good); the
// bar stays up, saying so, while that mesh goes to WebGL and its first frame is drawn on the page thread.
// Points are darkened with depth; an entry opens with its OPENING view, point count and size.
import { loadLibrary, addImported, allEntries, findEntry, displayName, ifsLimits, importSizeError, parseImport } from './ifs-library.js';
import { fromCore } from './core-json.js';
import { IfsTask } from './ifs-pool.js';
import { createBusy } from './ifs/busy.js';
import { fmtBytes } from './ifs/format.js';

const POINT_CHOICES = [10000, 50000, 200000, 500000, 1000000, 2000000];
// How a library entry opens: the view "Reset view" returns to (yaw, pitch in radians), the point count
// and point size. Others: the core's 0.6, 0.45 and 200,000 points of size 1. The Menger sponge is seen
// nearly along its z axis (11°, 9° off it: the central tunnel, 18° wide, is seen through, the narrower
// ones show their walls, darker with depth), with enough 2-pixel points to cover its solid faces.
const OPENING = { menger: { yaw: 0.2, pitch: 0.16, points: 1000000, size: 2 } };
const DEFAULT_POINTS = 200000;
const PROBE_BUDGET_MS = 8000;      // an imported entry's box estimate on the worker is stopped after this
const fmtInt = (n) => Math.round(n).toLocaleString('en-US');
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

export async function mount(container, { core, params }) {
  container.innerHTML = `
  <section class="ifs-lab ifs3d-lab" aria-labelledby="ifs3d-title">
    <h1 id="ifs3d-title">IFS lab — iterated function systems in 3D</h1>
    <p class="ifs-caption">A 3D IFS is a set of contracting affine maps of space. As <strong>points</strong>: the chaos game
      (pick a map at random, apply it, plot, repeat). As <strong>cubes</strong>: the deterministic algorithm — start from the
      attractor's bounding box and apply every map k times; level k has n<sup>k</sup> boxes, coloured by their first map.
      Where the maps shrink by different amounts (the 3D fern), the largest box is split first instead, so the
      n<sup>k</sup> boxes come out about the same size.</p>
    <div id="ifs3d-message" class="ifs-message" role="alert" hidden></div>
    <div class="ifs-grid">
      <div class="ifs-stage-col">
        <div class="ifs-stage ifs3d-stage">
          <canvas id="ifs3d-canvas" tabindex="0" role="img"
            aria-label="3D view of the attractor. Drag to rotate, wheel or pinch to zoom; arrow keys rotate, plus and minus zoom."></canvas>
        </div>
        <p class="ifs-status" id="ifs3d-status" aria-live="polite"></p>
        <p class="ifs-info" id="ifs3d-info"></p>
      </div>
      <div class="ifs-controls">
        <fieldset>
          <legend>IFS</legend>
          <label>Library entry <select id="ifs3d-entry"></select></label>
          <label>Import .ifs file (3D entries) <input type="file" id="ifs3d-file" accept=".ifs,.txt,text/plain"></label>
        </fieldset>
        <fieldset>
          <legend>Draw as</legend>
          <div class="ifs-radio" role="radiogroup" aria-label="Draw as">
            <label><input type="radio" name="ifs3d-show" value="points" checked> Points (chaos game)</label>
            <label><input type="radio" name="ifs3d-show" value="cubes"> Cubes (deterministic level k)</label>
          </div>
          <label>Points <select id="ifs3d-points">${POINT_CHOICES.map((n) => `<option value="${n}" ${n === DEFAULT_POINTS ? 'selected' : ''}>${fmtInt(n)}</option>`).join('')}</select></label>
          <label>Point size <input type="range" id="ifs3d-psize" min="1" max="4" step="1" value="1"></label>
          <label>Level k <input type="range" id="ifs3d-level" min="0" max="4" step="1" value="3"></label>
          <output id="ifs3d-level-out" for="ifs3d-level"></output>
        </fieldset>
        <fieldset>
          <legend>Camera</legend>
          <div class="ifs-buttons">
            <button type="button" id="ifs3d-left" aria-label="Rotate left">⟲ left</button>
            <button type="button" id="ifs3d-right" aria-label="Rotate right">⟳ right</button>
            <button type="button" id="ifs3d-up" aria-label="Tilt up">up</button>
            <button type="button" id="ifs3d-down" aria-label="Tilt down">down</button>
            <button type="button" id="ifs3d-in" aria-label="Zoom in">+</button>
            <button type="button" id="ifs3d-out" aria-label="Zoom out">−</button>
            <button type="button" id="ifs3d-reset">Reset view</button>
          </div>
          <p class="ifs-hint">Camera: eye = target + d·(cos φ sin θ, sin φ, cos φ cos θ); V = lookAt(eye, target, up), P = perspective(45°, aspect, near, far) (45° across the shorter side: on a portrait screen the vertical angle widens so the object fits).</p>
        </fieldset>
      </div>
    </div>
  </section>`;
  const $ = (id) => container.querySelector('#' + id);
  const ui = {
    message: $('ifs3d-message'), canvas: $('ifs3d-canvas'), status: $('ifs3d-status'), info: $('ifs3d-info'),
    entry: $('ifs3d-entry'), file: $('ifs3d-file'), points: $('ifs3d-points'), psize: $('ifs3d-psize'),
    level: $('ifs3d-level'), levelOut: $('ifs3d-level-out'),
  };
  const showMessage = (text, kind = 'error') => { ui.message.textContent = text; ui.message.hidden = !text; ui.message.dataset.kind = kind; };

  const lab = new core.IfsLab3D('#ifs3d-canvas');
  if (!lab.ok()) { showMessage(`WebGL2 is needed for the 3D view: ${lab.glError()}`); return { unmount() { lab.delete(); } }; }
  // the core's caps: at most max_cubes cubes; an entry opens at the deepest level with at most
  // coarse_above cubes (above it the level below is kept for camera moves, and the mesh is built on the worker)
  const { max_cubes: MAX_CUBES, coarse_above: INTERACTIVE_CUBES } = ifsLimits(core);
  const task = new IfsTask();
  const busy = createBusy(container.querySelector('.ifs3d-stage'), { prefix: 'ifs3d' });
  let shownLevel = null;                   // the level the cubes on screen are (null: none yet)
  let meshSeq = 0;

  let entry = null;
  let show = 'points';
  let count = 0;
  let triangles = 0;
  const fps = { frames: 0, since: performance.now(), value: 0, coarseFrames: 0 };
  window.ifs3dStats = { fps: 0, lastDrawMs: 0 };
  // for the browser tests: where the last frame put a world point ({ x, y } fractions of the canvas)
  window.ifs3dProject = (x, y, z) => fromCore(lab.project(x, y, z));

  // ---- drawing ----------------------------------------------------------------------------------------
  let queued = false;
  function requestDraw() {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => { queued = false; drawNow(); });
  }
  function drawNow() {
    {
      const t0 = performance.now();
      lab.draw();
      const now = performance.now();
      fps.frames += 1;
      if (now - fps.since > 500) { fps.value = (fps.frames * 1000) / (now - fps.since); fps.frames = 0; fps.since = now; }
      if (coarse) fps.coarseFrames += 1;
      window.ifs3dStats = { fps: fps.value, lastDrawMs: now - t0, coarseFrames: fps.coarseFrames,
        sentTriangles: show === 'cubes' ? lab.sentTriangles() : 0 };
      updateStatus();
    }
  }

  function updateStatus() {
    const cam = fromCore(lab.camera());
    const what = show === 'points' ? `${fmtInt(count)} points (chaos game)`
      : `level ${shownLevel ?? ui.level.value}: ${fmtInt(count)} ${count === 1 ? 'cube' : 'cubes'} as one mesh of ${fmtInt(triangles)} visible triangles${coarse ? ` (level ${Number(shownLevel ?? ui.level.value) - 1} while the camera moves)` : ''}`;
    ui.status.textContent = `${entry ? displayName(entry.name) : ''}: ${what}. Camera yaw ${(cam.yaw * 180 / Math.PI).toFixed(0)}°, pitch ${(cam.pitch * 180 / Math.PI).toFixed(0)}°, distance ${cam.distance.toFixed(2)}.`;
    ui.status.dataset.count = String(count);
    ui.status.dataset.show = show;
  }

  // the deepest level k (at most 8) with m^k <= limit cubes
  function deepestLevel(limit) {
    const m = entry ? entry.rows.length / 13 : 1;
    return m <= 1 ? 8 : Math.min(8, Math.floor(Math.log(limit) / Math.log(m) + 1e-9));
  }
  function levelMax() { return deepestLevel(MAX_CUBES); }
  function updateLevelOut() {
    const m = entry ? entry.rows.length / 13 : 1;
    const k = Number(ui.level.value);
    ui.levelOut.textContent = `level ${k}: ${m}^${k} = ${fmtInt(m ** k)} cubes`;
    ui.level.setAttribute('aria-valuetext', `level ${k}, ${fmtInt(m ** k)} cubes`);
  }

  // Level of detail: the core keeps a big cube level (more than 20,000 cubes) and the level below it
  // as two meshes of their visible faces. Without a GPU (SwiftShader) Menger level 4 takes a few
  // hundred ms per frame, so while the camera moves the coarser mesh is drawn (Menger level 3) and
  // the full level returns 250 ms after the last camera input. Switching costs nothing.
  let coarse = false;
  let settleTimer = 0;
  function moving() {
    if (show === 'cubes' && !coarse && lab.setCoarse(true)) coarse = true;
    clearTimeout(settleTimer);
    settleTimer = setTimeout(() => {
      if (coarse) { coarse = false; lab.setCoarse(false); requestDraw(); updateStatus(); }
    }, 250);
  }

  function rebuild() {
    coarse = false;
    if (!entry) return;
    meshSeq += 1;
    if (busy.active) { task.cancel(); busy.hide(); }
    if (show === 'points') {
      const r = fromCore(lab.setPoints(Number(ui.points.value)));
      if (!r.ok) { showMessage(r.error); return; }
      count = r.count;
    } else {
      const level = Number(ui.level.value);
      const m = entry.rows.length / 13;
      if (m ** level > INTERACTIVE_CUBES && task.available) { buildOnWorker(level); return; }
      const r = fromCore(lab.setCubes(level));
      if (!r.ok) { showMessage(`${r.error}. Still showing the previous picture.`); return; }
      showCubes(r, level);
    }
    requestDraw();
  }
  function showCubes(r, level) {
    count = r.count;
    triangles = r.triangles;
    shownLevel = level;
    lab.showPoints(false);
  }
  // A big level on the worker: the previous picture stays, the busy bar says what is built; Cancel puts
  // the level slider back to the level on screen.
  async function buildOnWorker(level) {
    const seq = meshSeq;
    const m = entry.rows.length / 13;
    busy.show(`Building level ${level}: ${fmtInt(m ** level)} cubes as one mesh…`, () => {
      task.cancel();
    });
    const r = await task.run({ type: 'mesh', rows: Array.from(entry.rows), mode: 'given', level });
    if (seq !== meshSeq) return;                          // superseded by a newer choice
    if (r.ok && !r.cancelled) {
      // handing the mesh to WebGL and its first frame take the page thread for a while (Menger level 4:
      // ~1 s on SwiftShader): the bar stays up and says so, painted before that starts
      const text = container.querySelector('#ifs3d-busy-text');
      if (text) text.textContent = `Showing level ${level}: handing ${fmtInt(r.info.triangles)} triangles to WebGL…`;
      window.ifsBusy = { ...window.ifsBusy, text: text ? text.textContent : '' };
      await new Promise((res) => requestAnimationFrame(() => setTimeout(res, 0)));
      if (seq !== meshSeq) return;
      for (const slot of [0, 1]) lab.setMesh(slot, ...r.parts[slot]);
      const info = fromCore(lab.useMeshes(r.info.coarse_level, r.info.build_ms));
      showCubes(info, level);
      drawNow();
      busy.hide();
      return;
    }
    busy.hide();
    if (r.cancelled) {
      const back = shownLevel;
      if (back !== null && show === 'cubes') { ui.level.value = String(back); updateLevelOut(); }
      showMessage(`Building level ${level} was cancelled. Still showing ${back === null || show !== 'cubes' ? 'the previous picture' : `level ${back} (${fmtInt(count)} ${count === 1 ? 'cube' : 'cubes'})`}.`, 'warning');
      updateStatus();
      return;
    }
    showMessage(`${r.error}. Still showing the previous picture.`);
  }

  const opening = (e) => (e && e.source === 'library' && OPENING[e.name]) || {};
  function resetView() {
    lab.resetCamera();
    const v = opening(entry);
    if (v.yaw !== undefined) lab.setAngles(v.yaw, v.pitch);
  }
  function loadEntry(e) {
    const info = fromCore(lab.setIfs(e.rows, 'given'));
    if (!info.ok || (info.errors && info.errors.length)) {
      syncEntrySelect();
      const err = info.errors && info.errors.length ? info.errors.join('; ') : info.error;
      return { ok: false, error: err };
    }
    entry = e;
    ui.entry.value = e.source + '|' + e.name;
    resetView();
    ui.points.value = String(opening(e).points || DEFAULT_POINTS);
    ui.psize.value = String(opening(e).size || 1);
    lab.setPointSize(Number(ui.psize.value));
    const dim = info.fractal_dimension;
    ui.info.textContent = `${e.rows.length / 13} maps. ` + (dim === null || dim === undefined
      ? 'Similarity dimension: not defined (not every map is a similarity).'
      : `Similarity dimension s ≈ ${dim.toFixed(4)} (Σ rᵢˢ = 1).`);
    const warn = (info.warnings || []).filter(Boolean);
    showMessage(warn.length ? warn.join('; ') : '', 'warning');
    shownLevel = null;
    ui.level.max = String(Math.max(0, levelMax()));
    // each entry opens at its deepest level that stays interactive at full detail (Menger 3,
    // tetrahedron and 3D fern 7); the slider goes further
    ui.level.value = String(e.rows.length / 13 <= 1 ? 3 : deepestLevel(INTERACTIVE_CUBES));
    updateLevelOut();
    rebuild();
    const h = new URLSearchParams(location.hash.replace(/^#/, ''));
    if (h.get('fig') === 'ifs3d' && e.source === 'library') { h.set('entry', e.name); history.replaceState(null, '', '#' + h.toString()); }
    return { ok: true, warnings: warn };
  }
  // An imported entry is first tried on the worker (its box and level 0, what setIfs computes on the page):
  // an IFS whose points all run away can make that estimate endless, and then it is stopped there, after
  // PROBE_BUDGET_MS or by Cancel, instead of freezing the page. -> null (go ahead) or { ok: false, error }
  async function probe(e) {
    if (e.source === 'library' || !task.available) return null;
    meshSeq += 1;
    busy.show(`Trying “${e.name}”: estimating its attractor's box…`, () => task.cancel());
    const watchdog = setTimeout(() => task.cancel(), PROBE_BUDGET_MS);
    const r = await task.run({ type: 'mesh', rows: Array.from(e.rows), mode: 'given', level: 0 });
    clearTimeout(watchdog);
    busy.hide();
    if (r.cancelled) return { ok: false, error: `estimating its box was cancelled (or took longer than ${PROBE_BUDGET_MS / 1000} s)` };
    return r.ok ? null : { ok: false, error: r.error };
  }
  const pickEntry = async (e) => {
    const res = (await probe(e)) || loadEntry(e);
    if (!res.ok) syncEntrySelect();
    if (!res.ok) showMessage(`“${e.name}” cannot be drawn: ${res.error}. Still showing ${entry ? `“${entry.name}”` : 'nothing'}: the picture was not replaced.`);
  };
  // the selector shows the entry that is drawn
  function syncEntrySelect() { if (entry) ui.entry.value = entry.source + '|' + entry.name; }

  function fillEntrySelect() {
    const groups = {};
    for (const e of allEntries(3)) (groups[e.source] ||= []).push(e);
    ui.entry.innerHTML = Object.entries(groups).map(([src, es]) => `<optgroup label="${src === 'library' ? 'Library' : 'Imported: ' + esc(src)}">${
      es.map((e) => `<option value="${esc(src + '|' + e.name)}">${esc(displayName(e.name))}</option>`).join('')}</optgroup>`).join('');
    syncEntrySelect();
  }

  // ---- events -----------------------------------------------------------------------------------------
  ui.entry.addEventListener('change', () => {
    const [src, name] = ui.entry.value.split('|');
    const e = allEntries(3).find((x) => x.source === src && x.name === name);
    if (e) pickEntry(e);
  });
  // only the chosen mode's controls are live: points and point size for points, the level for cubes
  function syncModeControls() {
    ui.points.disabled = ui.psize.disabled = show !== 'points';
    ui.level.disabled = show !== 'cubes';
  }
  container.querySelectorAll('input[name="ifs3d-show"]').forEach((r) => r.addEventListener('change', () => {
    show = container.querySelector('input[name="ifs3d-show"]:checked').value;
    syncModeControls();
    rebuild();
  }));
  syncModeControls();
  ui.points.addEventListener('change', () => { if (show === 'points') rebuild(); });
  ui.psize.addEventListener('input', () => { lab.setPointSize(Number(ui.psize.value)); requestDraw(); });
  ui.level.addEventListener('input', () => { updateLevelOut(); if (show === 'cubes') rebuild(); });
  // Import: the size is checked before the file is read; the core reads it on the worker (Cancel).
  let importSeq = 0;
  const say = (text, kind) => {                           // on a phone the picker is far below the message
    showMessage(text, kind);
    const r = ui.message.getBoundingClientRect();
    if (r.bottom < 0 || r.top > innerHeight) ui.message.scrollIntoView({ block: 'nearest' });
  };
  ui.file.addEventListener('change', async () => {
    const f = ui.file.files && ui.file.files[0];
    if (!f) return;
    ui.file.value = '';
    const tooBig = importSizeError(core, f.size, f.name);
    if (tooBig) { say(tooBig); return; }
    const seq = ++importSeq;
    meshSeq += 1;                                          // a mesh being built is for the old entry
    busy.show(`Reading “${f.name}” (${fmtBytes(f.size)})…`, () => task.cancel());
    const r = await parseImport(core, task, await f.text());
    if (seq !== importSeq) return;
    busy.hide();
    const kept = `Still showing ${entry ? `“${entry.name}”` : 'nothing'}`;
    if (r.cancelled) { say(`Reading “${f.name}” was cancelled: nothing was imported. ${kept}.`, 'warning'); syncEntrySelect(); return; }
    if (!r.ok) { say(`Could not import “${f.name}”: ${r.error}. The previous IFS is kept.`); return; }
    addImported(r.entries, f.name);
    fillEntrySelect();
    const three = r.entries.filter((e) => e.dim === 3);
    if (!three.length) { say(`“${f.name}” has no 3D entries (open 2D entries in IFS 2D). The previous IFS is kept.`, 'warning'); return; }
    const head = `Imported ${r.entries.length} ${r.entries.length === 1 ? 'entry' : 'entries'} from “${f.name}”`;
    const e3 = allEntries(3).find((e) => e.source === f.name && e.name === three[0].name);
    const res = (await probe(e3)) || loadEntry(e3);
    if (!res.ok) syncEntrySelect();
    if (!res.ok) { say(`${head}; but “${three[0].name}” cannot be drawn: ${res.error}. ${kept}: the picture was not replaced.`); return; }
    const warn = [...r.warnings, ...res.warnings];
    say(warn.length ? `${head}. Drawing “${three[0].name}”, with warnings: ${warn.join('; ')}.` : `${head}. Drawing “${three[0].name}”.`, warn.length ? 'warning' : 'ok');
  });

  const ROT = 0.08;
  const actions = {
    'ifs3d-left': () => lab.rotate(-ROT * 2, 0), 'ifs3d-right': () => lab.rotate(ROT * 2, 0),
    'ifs3d-up': () => lab.rotate(0, ROT * 2), 'ifs3d-down': () => lab.rotate(0, -ROT * 2),
    'ifs3d-in': () => lab.zoom(1 / 1.15), 'ifs3d-out': () => lab.zoom(1.15), 'ifs3d-reset': () => resetView(),
  };
  for (const [id, fn] of Object.entries(actions)) $(id).addEventListener('click', () => { fn(); requestDraw(); });
  // only camera input counts as moving (not the level slider, whose keys also reach the page)

  ui.canvas.addEventListener('keydown', (ev) => {
    const k = ev.key;
    const step = ev.shiftKey ? ROT / 4 : ROT;
    if (k === 'ArrowLeft') lab.rotate(-step, 0);
    else if (k === 'ArrowRight') lab.rotate(step, 0);
    else if (k === 'ArrowUp') lab.rotate(0, step);
    else if (k === 'ArrowDown') lab.rotate(0, -step);
    else if (k === '+' || k === '=') lab.zoom(1 / 1.1);
    else if (k === '-' || k === '_') lab.zoom(1.1);
    else if (k === 'Home' || k === '0') resetView();
    else return;
    ev.preventDefault();
    moving();
    requestDraw();
  });
  const pointers = new Map();
  let pinch = 0;
  ui.canvas.addEventListener('pointerdown', (ev) => {
    ui.canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
    if (pointers.size === 2) { const [a, b] = [...pointers.values()]; pinch = Math.hypot(a.x - b.x, a.y - b.y); }
    ui.canvas.focus();
  });
  ui.canvas.addEventListener('pointermove', (ev) => {
    const p = pointers.get(ev.pointerId);
    if (!p) return;
    moving();
    if (pointers.size === 1) {
      lab.rotate((ev.clientX - p.x) * 0.01, (ev.clientY - p.y) * 0.01);
    } else if (pointers.size === 2) {
      p.x = ev.clientX; p.y = ev.clientY;
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a.x - b.x, a.y - b.y);
      if (pinch > 0 && d > 0) lab.zoom(pinch / d);
      pinch = d;
    }
    p.x = ev.clientX; p.y = ev.clientY;
    requestDraw();
  });
  const up = (ev) => { pointers.delete(ev.pointerId); pinch = 0; };
  ui.canvas.addEventListener('pointerup', up);
  ui.canvas.addEventListener('pointercancel', up);
  ui.canvas.addEventListener('wheel', (ev) => { ev.preventDefault(); moving(); lab.zoom(Math.exp(ev.deltaY * 0.0015)); requestDraw(); }, { passive: false });
  const ro = new ResizeObserver(() => requestDraw());

  // ---- start-up ---------------------------------------------------------------------------------------
  try { await loadLibrary(core); } catch (e) { showMessage(String(e.message || e)); }
  fillEntrySelect();
  const wanted = params.get('entry');
  // A name that is exactly a 2D entry ("fern") is not taken as the start of a 3D one ("fern3d").
  const exact2d = wanted ? findEntry(wanted, 2, { prefix: false }) : null;
  const found = wanted && !(exact2d && !findEntry(wanted, 3, { prefix: false })) ? findEntry(wanted, 3) : null;
  let first = found;
  const known = allEntries(3).map((e) => e.name).join(', ');
  if (!first) first = findEntry('tetrahedron', 3) || allEntries(3)[0];
  if (first) loadEntry(first);
  if (wanted && !found) {
    const in2d = exact2d || findEntry(wanted, 2);
    showMessage(in2d ? `“${wanted}” is a 2D entry: open it with #fig=ifs&entry=${in2d.name}. Known 3D entries: ${known}.`
      : `There is no 3D IFS entry called “${wanted}”. Known entries: ${known}. Showing ${first ? first.name : 'nothing'}.`);
  }
  ro.observe(ui.canvas);

  return {
    unmount() { window.ifs3dProject = null; clearTimeout(settleTimer); ro.disconnect(); meshSeq += 1; importSeq += 1; task.terminate(); busy.dispose(); lab.delete(); },
  };
}
