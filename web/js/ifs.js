// ifs.js — the 2D IFS lab (#fig=ifs, #fig=ifs&entry=<name>): pick a library entry, watch the chaos game
// (100 … tens of millions of points, refined on every core while idle) or the deterministic algorithm
// (levels 0..k), edit the maps by dragging their parallelograms or in the numeric table, import/export
// .ifs and PNG. All numbers come from the C++ core (IfsLab2D, bindings_ifs.cpp); the density image is
// tone-mapped by the core and drawn by the C++ WebGL2 renderer as one textured quad.
//
// Section index
//   1. Constants and small helpers
//   2. mount(): markup
//   3. Model, undo/redo
//   4. Rendering: preview frame, idle refinement on the worker pool, status
//   5. Numeric editor
//   6. Library, import, export
//   7. Events and start-up
import { ChaosPool } from './ifs-pool.js';
import { createOverlay } from './ifs-overlay.js';
import { loadLibrary, addImported, allEntries, findEntry, displayName } from './ifs-library.js';
import { fromCore } from './core-json.js';

// ---- 1. Constants and helpers -------------------------------------------------------------------------
const POINT_STEPS = [100, 200, 500, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5, 2e5, 5e5, 1e6, 2e6, 5e6, 1e7, 2e7, 5e7, 1e8];
const DEFAULT_POINTS = 5e6;
const MAX_POINTS = 1e9;              // typed counts above this are capped (with a message)
const PREVIEW_POINTS = 300000;       // points per frame while dragging (live preview)
const MAX_LEVEL_PIECES = 300000;     // deterministic 2D cap (same as the binding)
const COEFFS = ['a', 'b', 'c', 'd', 'e', 'f', 'p'];
const fmtInt = (n) => Math.round(n).toLocaleString('en-US');
const fmtNum = (x) => (Number.isFinite(x) ? String(Number(x.toPrecision(6))) : String(x));
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));

export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 5000);
}

// ---- 2. mount ---------------------------------------------------------------------------------------------
export async function mount(container, { core, params }) {
  container.innerHTML = `
  <section class="ifs-lab" aria-labelledby="ifs-title">
    <h1 id="ifs-title">IFS lab — iterated function systems in 2D</h1>
    <p class="ifs-caption">Each coloured parallelogram is one map f<sub>i</sub> applied to the unit square (dashed);
      the attractor A = f<sub>1</sub>(A) ∪ … ∪ f<sub>n</sub>(A) is the picture behind them. Drag a parallelogram to move
      its map, a round corner to scale or shear it, the square corner to scale, the knob to rotate.</p>
    <div id="ifs-message" class="ifs-message" role="alert" hidden></div>
    <div class="ifs-grid">
      <div class="ifs-stage-col">
        <div class="ifs-stage" id="ifs-stage">
          <canvas id="ifs-canvas" role="img" aria-label="The attractor of the current IFS"></canvas>
          <svg class="ifs-overlay" id="ifs-overlay" aria-label="Maps of the IFS as parallelograms"></svg>
          <div class="ifs-drop-hint" hidden>Drop a .ifs file to import it</div>
        </div>
        <p class="ifs-status" id="ifs-status" aria-live="polite"></p>
        <p class="ifs-info" id="ifs-info"></p>
      </div>
      <div class="ifs-controls">
        <fieldset>
          <legend>IFS</legend>
          <label>Library entry <select id="ifs-entry"></select></label>
          <label>Probabilities
            <select id="ifs-mode">
              <option value="given">as given (p column)</option>
              <option value="equal">equal (1/n each)</option>
              <option value="det">proportional to |det| (area)</option>
            </select></label>
          <div class="ifs-buttons">
            <button type="button" id="ifs-undo" aria-keyshortcuts="Control+Z">Undo</button>
            <button type="button" id="ifs-redo" aria-keyshortcuts="Control+Shift+Z">Redo</button>
            <button type="button" id="ifs-add">Add map</button>
            <button type="button" id="ifs-frame">Re-frame view</button>
          </div>
          <label class="ifs-check"><input type="checkbox" id="ifs-handles" checked> Show maps and handles</label>
        </fieldset>
        <fieldset>
          <legend>Iterations</legend>
          <div class="ifs-radio" role="radiogroup" aria-label="Algorithm">
            <label><input type="radio" name="ifs-algo" value="chaos" checked> Chaos game (random iteration)</label>
            <label><input type="radio" name="ifs-algo" value="det"> Deterministic (apply every map k times)</label>
            <label><input type="radio" name="ifs-algo" value="adaptive"> Deterministic until every piece is pixel-sized (adaptive)</label>
          </div>
          <div id="ifs-chaos-controls">
            <label>Number of points <input type="range" id="ifs-points-slider" min="0" max="${POINT_STEPS.length - 1}" step="1"></label>
            <label>Points (type any number) <input type="text" inputmode="numeric" id="ifs-points" size="12"></label>
          </div>
          <div id="ifs-det-controls" hidden>
            <div id="ifs-level-controls">
              <label>Level k <input type="range" id="ifs-level" min="0" max="8" step="1" value="4"></label>
              <output id="ifs-level-out" for="ifs-level"></output>
            </div>
            <label id="ifs-piece-label" hidden>Largest piece
              <select id="ifs-piece"><option value="1">1 pixel</option><option value="2">2 pixels</option><option value="4">4 pixels</option><option value="8">8 pixels</option></select></label>
            <label id="ifs-start-label">Start shape
              <select id="ifs-start"><option value="square">unit square</option><option value="triangle">triangle</option></select></label>
          </div>
        </fieldset>
        <fieldset>
          <legend>Tone mapping</legend>
          <label>Colouring
            <select id="ifs-tone">
              <option value="color">colour by map (log density)</option>
              <option value="density">log density, white on dark</option>
              <option value="ink">ink on paper</option>
            </select></label>
          <label>Gamma <input type="range" id="ifs-gamma" min="0.5" max="5" step="0.1" value="2.2"></label>
          <label>Brightness <input type="range" id="ifs-brightness" min="0.2" max="4" step="0.1" value="1"></label>
        </fieldset>
        <fieldset>
          <legend>Import and export</legend>
          <label>Import .ifs file <input type="file" id="ifs-file" accept=".ifs,.txt,text/plain"></label>
          <label>Or paste .ifs text <textarea id="ifs-paste" rows="3" placeholder="name { a b c d e f p … }"></textarea></label>
          <div class="ifs-buttons">
            <button type="button" id="ifs-paste-load">Load pasted text</button>
            <button type="button" id="ifs-export-ifs">Export .ifs</button>
          </div>
          <label>PNG width
            <select id="ifs-png-size"><option>512</option><option selected>1024</option><option>2048</option><option>4096</option></select></label>
          <button type="button" id="ifs-export-png">Export PNG</button>
        </fieldset>
      </div>
    </div>
    <h2 class="ifs-editor-title" id="ifs-editor-title">Maps: x′ = a·x + b·y + e, y′ = c·x + d·y + f, chosen with probability p</h2>
    <div class="ifs-editor-wrap"><table class="ifs-editor" id="ifs-editor" aria-labelledby="ifs-editor-title"></table></div>
  </section>`;
  const $ = (id) => container.querySelector('#' + id);
  const ui = {
    message: $('ifs-message'), stage: $('ifs-stage'), canvas: $('ifs-canvas'), overlay: $('ifs-overlay'),
    status: $('ifs-status'), info: $('ifs-info'), entry: $('ifs-entry'), mode: $('ifs-mode'), undo: $('ifs-undo'),
    redo: $('ifs-redo'), add: $('ifs-add'), frame: $('ifs-frame'), handles: $('ifs-handles'),
    pointsSlider: $('ifs-points-slider'), points: $('ifs-points'), level: $('ifs-level'), levelOut: $('ifs-level-out'),
    start: $('ifs-start'), chaosControls: $('ifs-chaos-controls'), detControls: $('ifs-det-controls'),
    levelControls: $('ifs-level-controls'), pieceLabel: $('ifs-piece-label'), piece: $('ifs-piece'),
    startLabel: $('ifs-start-label'),
    tone: $('ifs-tone'), gamma: $('ifs-gamma'), brightness: $('ifs-brightness'), file: $('ifs-file'),
    paste: $('ifs-paste'), pasteLoad: $('ifs-paste-load'), exportIfs: $('ifs-export-ifs'), pngSize: $('ifs-png-size'),
    exportPng: $('ifs-export-png'), editor: $('ifs-editor'), dropHint: container.querySelector('.ifs-drop-hint'),
  };

  const lab = new core.IfsLab2D('#ifs-canvas');
  if (!lab.ok()) {
    showMessage(`WebGL2 is needed for the IFS lab: ${lab.glError()}`);
    return { unmount() { lab.delete(); } };
  }
  const pool = new ChaosPool();

  // ---- 3. Model, undo/redo ---------------------------------------------------------------------------------
  // The editable model; `good` is the last model the core accepted (what is drawn).
  const model = { name: 'untitled', mode: 'given', maps: [] };
  let good = null;
  let algo = 'chaos';
  let targetPoints = DEFAULT_POINTS;
  const undoStack = [], redoStack = [];
  let pending = null;                                      // snapshot before an edit in progress
  const snapshot = () => JSON.stringify({ name: model.name, mode: model.mode, maps: model.maps });
  const restore = (s) => { const o = JSON.parse(s); model.name = o.name; model.mode = o.mode; model.maps = o.maps; };
  const rows = (maps = model.maps) => maps.flatMap((m) => COEFFS.map((k) => m[k]));

  function beginEdit() { if (pending === null) pending = snapshot(); }
  function endEdit() {
    if (pending === null) return;
    if (pending !== snapshot()) { undoStack.push(pending); if (undoStack.length > 200) undoStack.shift(); redoStack.length = 0; }
    pending = null;
    updateUndoButtons();
  }
  function undo() {
    endEdit();
    if (!undoStack.length) return;
    redoStack.push(snapshot());
    restore(undoStack.pop());
    afterModelChange({ rebuildEditor: true });
  }
  function redo() {
    endEdit();
    if (!redoStack.length) return;
    undoStack.push(snapshot());
    restore(redoStack.pop());
    afterModelChange({ rebuildEditor: true });
  }
  function updateUndoButtons() { ui.undo.disabled = undoStack.length === 0; ui.redo.disabled = redoStack.length === 0; }

  function showMessage(text, kind = 'error') {
    delete ui.message.dataset.from;
    ui.message.textContent = text;
    ui.message.hidden = !text;
    ui.message.dataset.kind = kind;
  }

  // Hand the model to the core. On success it is drawn; on failure the message names the problem and
  // the last good IFS keeps being drawn.
  function applyModel() {
    const info = fromCore(lab.setIfs(rows(), model.mode));
    if (!info.ok) {
      const errs = info.errors && info.errors.length ? info.errors.join('; ') : info.error;
      showMessage(`This IFS cannot be drawn: ${errs}. Still showing the last valid IFS.`);
      return false;
    }
    good = snapshot();
    const warn = (info.warnings || []).filter(Boolean);
    if (warn.length) showMessage(`${warn.join('; ')}. Points that run away are counted and dropped, so the picture stays bounded.`, 'warning');
    else showMessage('');
    showInfo(info);
    return true;
  }

  function showInfo(info) {
    const dim = info.fractal_dimension;
    const dimText = dim === null || dim === undefined
      ? 'Similarity dimension: not defined (not every map is a similarity, as in the fern).'
      : `Similarity dimension s ≈ ${dim.toFixed(4)} (the s with Σ rᵢˢ = 1).`;
    ui.info.textContent = `${model.maps.length} maps. ${dimText}`;
    lastInfo = info;
    refreshEditorInfo();
  }
  let lastInfo = null;

  function afterModelChange({ rebuildEditor = false, reframe = false } = {}) {
    const ok = applyModel();
    ui.mode.value = model.mode;
    if (rebuildEditor) buildEditor(); else refreshEditorValues();
    updateLevelRange();
    updateUndoButtons();
    if (ok && reframe) lab.frame(true);
    restart();
  }

  // ---- 4. Rendering ------------------------------------------------------------------------------------------
  let gen = 0;
  let dragging = false;
  let frameQueued = false;
  let refineTimer = 0;
  let fallbackTimer = 0;
  const fps = { frames: 0, since: performance.now(), value: 0, lastMs: 0 };
  window.ifsLabStats = { fps: 0, lastFrameMs: 0, previewPoints: PREVIEW_POINTS };

  // Redraw from scratch: a first batch of points at once (the live preview), then refinement while idle.
  function restart() {
    gen += 1;
    pool.stop();
    clearTimeout(refineTimer);
    clearTimeout(fallbackTimer);
    if (!good) return;
    const t0 = performance.now();
    if (algo === 'det') {
      const r = fromCore(lab.showLevel(Number(ui.level.value), ui.start.value));
      if (!r.ok) showMessage(r.error);
      lab.render();
      levelPieces = r.ok ? r.pieces : 0;
    } else if (algo === 'adaptive') {
      // the chosen largest piece, or (when that needs more pieces than the cap, as the maple's
      // overlapping maps do at 1 px) the next size up to 32 px that fits, with a note saying so
      const want = Number(ui.piece.value);
      const r = fromCore(lab.showAdaptive(want, true));
      if (!r.ok) {
        showMessage(`${r.error}. Still showing the previous picture.`);
        ui.message.dataset.from = 'adaptive';
      } else {
        adaptive = r;
        if (r.pixels !== want) {
          showMessage(`Pieces of at most ${want} px would need more than ${fmtInt(r.cap)} of them (these maps overlap), so this is drawn with pieces of at most ${r.pixels} px.`, 'warning');
          ui.message.dataset.from = 'adaptive';
        } else if (ui.message.dataset.from === 'adaptive') showMessage('');
      }
      lab.render();
    } else {
      lab.clear();
      lab.run(Math.min(targetPoints, PREVIEW_POINTS));
      lab.render();
      if (!dragging) { const g = gen; refineTimer = setTimeout(() => refine(g), 80); }
    }
    fps.lastMs = performance.now() - t0;
    updateOverlay();
    updateStatus();
  }
  let levelPieces = 0;
  let adaptive = null;                                     // the last adaptive result { pieces, min_level, max_level, pixels, cap }

  // Idle refinement: the remaining points on the worker pool (every core), merged as they arrive.
  function refine(g) {
    if (g !== gen || dead) return;
    const remaining = targetPoints - lab.points();
    if (remaining <= 0) { updateStatus(); return; }
    if (pool.size > 0 && !pool.failed) {
      pool.start({ rows: rows(JSON.parse(good).maps), dim: 2, mode: JSON.parse(good).mode, view: fromCore(lab.view()),
        width: lab.width(), height: lab.height(), planes: lab.planes(), seed: 1000 + g, points: remaining },
      (m) => {
        if (g !== gen || dead) return;
        const sc = lab.scratchCounts();
        if (sc.length !== m.counts.length) return;
        sc.set(m.counts);
        const sm = lab.scratchMapCounts();
        if (sm.length === m.mapCounts.length) sm.set(m.mapCounts);
        lab.mergeScratch(m.plotted, m.outside, m.runaway);
        requestRender();
      }, () => { if (g === gen) { requestRender(); } });
    } else {
      // no workers: chunks on the main thread, yielding between them (the tab never freezes)
      const step = () => {
        if (g !== gen) return;
        lab.run(Math.min(2e6, targetPoints - lab.points()));
        requestRender();
        if (lab.points() < targetPoints) fallbackTimer = setTimeout(step, 0);
      };
      step();
    }
    updateStatus();
  }

  let dead = false;                                        // set by unmount: late callbacks do nothing
  function requestRender() {
    if (frameQueued) return;
    frameQueued = true;
    requestAnimationFrame(() => { frameQueued = false; if (dead) return; lab.render(); updateStatus(); });
  }

  function updateStatus() {
    if (!good) { ui.status.textContent = ''; return; }
    if (algo === 'adaptive') {
      ui.status.textContent = adaptive
        ? `Adaptive: ${fmtInt(adaptive.pieces)} images of the attractor's bounding box, each split until it is at most ${adaptive.pixels} px across (${adaptive.min_level === adaptive.max_level
          ? `all at level ${adaptive.min_level}: every map shrinks alike`
          : `levels ${adaptive.min_level} to ${adaptive.max_level}: deep where a map shrinks slowly`}).`
        : '';
      return;
    }
    if (algo === 'det') {
      const k = Number(ui.level.value);
      ui.status.textContent = `Level ${k}: ${fmtInt(levelPieces)} pieces = ${model.maps.length}^${k} images of the ${ui.start.value === 'triangle' ? 'triangle' : 'unit square'}.`;
      return;
    }
    const pts = lab.points();
    const done = pts >= targetPoints;
    let s = `Points so far: ${fmtInt(pts)} of ${fmtInt(targetPoints)}`;
    s += done ? ' — done.' : (dragging ? ' (live preview)' : ` — refining on ${pool.size || 1} ${pool.size > 1 ? 'workers' : 'thread'}…`);
    if (dragging && fps.value) s += ` ${fps.value.toFixed(0)} frames/s, ${fmtInt(Math.min(targetPoints, PREVIEW_POINTS))} points per frame (half resolution while dragging).`;
    const run = lab.runaway();
    if (run > 0) s += ` ${fmtInt(run)} runaway points dropped.`;
    ui.status.textContent = s;
    ui.status.dataset.points = String(pts);
    ui.status.dataset.done = String(done);
  }

  function updateOverlay() {
    ui.overlay.style.display = ui.handles.checked ? '' : 'none';
    const maps = good ? JSON.parse(good).maps : [];
    ui.overlay.dataset.maps = String(model.maps.length);
    overlay.update(model.maps.length ? model.maps : maps, fromCore(lab.view()), fromCore(core.ifsMapColours(Math.max(1, model.maps.length))));
  }

  // one preview frame (coalesced per animation frame) while dragging or typing
  let dirty = false;
  function scheduleFrame() {
    dirty = true;
    if (frameQueued) return;
    frameQueued = true;
    requestAnimationFrame(() => {
      frameQueued = false;
      if (dead) return;
      if (!dirty) { lab.render(); updateStatus(); return; }
      dirty = false;
      if (applyModel()) restart();
      else updateOverlay();
      refreshEditorValues();
      const now = performance.now();
      fps.frames += 1;
      if (now - fps.since > 500) { fps.value = (fps.frames * 1000) / (now - fps.since); fps.frames = 0; fps.since = now; }
      window.ifsLabStats = { fps: fps.value, lastFrameMs: fps.lastMs, previewPoints: Math.min(targetPoints, PREVIEW_POINTS) };
    });
  }

  const overlay = createOverlay(ui.overlay, {
    onBegin() { beginEdit(); dragging = true; lab.setScale(2); fps.frames = 0; fps.since = performance.now(); },
    onChange(i, m) { model.maps[i] = { ...model.maps[i], ...m }; scheduleFrame(); },
    onEnd(_i, changed) {
      dragging = false;
      lab.setScale(1);
      if (!changed) restart();
      if (changed) { applyModel(); restart(); refreshEditorValues(); }
      endEdit();
    },
  });
  window.ifsOverlay = overlay;

  // ---- 5. Numeric editor -------------------------------------------------------------------------------------
  function parseNumber(text) {
    const t = String(text).trim();
    if (t === '') return { ok: false, error: 'empty' };
    if (core.evalNumber) {
      const r = core.evalNumber(t);
      if (r.ok && Number.isFinite(r.value)) return { ok: true, value: r.value };
      return { ok: false, error: r.error || 'not a number' };
    }
    const v = Number(t);
    return Number.isFinite(v) ? { ok: true, value: v } : { ok: false, error: 'not a finite number' };
  }

  function buildEditor() {
    const colours = fromCore(core.ifsMapColours(Math.max(1, model.maps.length)));
    const head = `<thead><tr><th scope="col">map</th>${COEFFS.map((k) => `<th scope="col">${k}</th>`).join('')}
      <th scope="col">used p</th><th scope="col">contraction r</th><th scope="col"><span class="sr-only">remove</span></th></tr></thead>`;
    const body = model.maps.map((m, i) => `<tr data-i="${i}">
      <th scope="row"><span class="ifs-swatch" style="background:${colours[i % colours.length]}"></span> f<sub>${i + 1}</sub></th>
      ${COEFFS.map((k) => `<td><input type="text" inputmode="decimal" size="7" data-k="${k}" aria-label="map ${i + 1} ${k}" value="${esc(fmtNum(m[k]))}"></td>`).join('')}
      <td class="ifs-used-p"></td><td class="ifs-contraction"></td>
      <td><button type="button" class="ifs-remove" aria-label="Remove map ${i + 1}" ${model.maps.length <= 1 ? 'disabled' : ''}>Remove</button></td>
    </tr>`).join('');
    ui.editor.innerHTML = head + `<tbody>${body}</tbody>`;
    refreshEditorInfo();
  }

  function refreshEditorValues() {
    if (ui.editor.querySelectorAll('tbody tr').length !== model.maps.length) { buildEditor(); return; }
    ui.editor.querySelectorAll('tbody tr').forEach((tr, i) => {
      tr.querySelectorAll('input').forEach((inp) => {
        if (inp === document.activeElement || inp.getAttribute('aria-invalid') === 'true') return;
        const v = fmtNum(model.maps[i][inp.dataset.k]);
        if (inp.value !== v) inp.value = v;
      });
    });
    refreshEditorInfo();
  }

  function refreshEditorInfo() {
    if (!lastInfo) return;
    ui.editor.querySelectorAll('tbody tr').forEach((tr, i) => {
      const p = lastInfo.probabilities[i], r = lastInfo.contraction[i];
      tr.querySelector('.ifs-used-p').textContent = p === undefined ? '–' : p.toFixed(3);
      const c = tr.querySelector('.ifs-contraction');
      c.textContent = r === undefined ? '–' : r.toFixed(3);
      c.classList.toggle('ifs-bad', r !== undefined && r >= 1);
    });
  }

  ui.editor.addEventListener('input', (ev) => {
    const inp = ev.target.closest('input[data-k]');
    if (!inp) return;
    const i = Number(inp.closest('tr').dataset.i);
    const r = parseNumber(inp.value);
    if (!r.ok) {
      inp.setAttribute('aria-invalid', 'true');
      showMessage(`Map ${i + 1}, ${inp.dataset.k}: “${inp.value}” is not a number (${r.error}). Still showing the last valid IFS.`);
      return;
    }
    inp.removeAttribute('aria-invalid');
    beginEdit();
    model.maps[i] = { ...model.maps[i], [inp.dataset.k]: r.value };
    scheduleFrame();
  });
  ui.editor.addEventListener('change', () => endEdit());
  ui.editor.addEventListener('click', (ev) => {
    const b = ev.target.closest('.ifs-remove');
    if (!b || model.maps.length <= 1) return;
    const i = Number(b.closest('tr').dataset.i);
    beginEdit();
    model.maps.splice(i, 1);
    endEdit();
    afterModelChange({ rebuildEditor: true });
    const next = ui.editor.querySelector(`tbody tr[data-i="${Math.min(i, model.maps.length - 1)}"] input`);
    if (next) next.focus();
  });

  // ---- 6. Library, import, export ---------------------------------------------------------------------------
  function fillEntrySelect() {
    const list = allEntries(2);
    const groups = {};
    for (const e of list) (groups[e.source] ||= []).push(e);
    ui.entry.innerHTML = Object.entries(groups).map(([src, es]) => `<optgroup label="${src === 'library' ? 'Library' : 'Imported: ' + esc(src)}">${
      es.map((e) => `<option value="${esc(src + '|' + e.name)}">${esc(displayName(e.name))}</option>`).join('')}</optgroup>`).join('')
      + (model.name && !list.some((e) => e.name === model.name) ? `<option value="" disabled>${esc(displayName(model.name))} (edited)</option>` : '');
  }
  function selectEntryOption(entry) {
    if (!entry) return;
    ui.entry.value = entry.source + '|' + entry.name;
  }

  function loadEntry(entry, { undoable = true } = {}) {
    if (undoable) beginEdit();
    model.name = entry.name;
    model.maps = [];
    for (let i = 0; i < entry.rows.length; i += 7) {
      const m = {};
      COEFFS.forEach((k, j) => { m[k] = entry.rows[i + j]; });
      model.maps.push(m);
    }
    if (undoable) endEdit();
    selectEntryOption(entry);
    afterModelChange({ rebuildEditor: true, reframe: true });
    const h = new URLSearchParams(location.hash.replace(/^#/, ''));
    if (h.get('fig') === 'ifs' && entry.source === 'library') {
      h.set('entry', entry.name);
      history.replaceState(null, '', '#' + h.toString());
    }
  }

  function importText(text, source) {
    const r = fromCore(core.ifsParse(text));
    if (!r.ok) {
      showMessage(`Could not import “${source}”: ${r.error}. The previous IFS is kept.`);
      ui.message.dataset.line = String(r.line);
      ui.message.dataset.column = String(r.column);
      return false;
    }
    if (!r.entries.length) { showMessage(`“${source}” holds no IFS entries. The previous IFS is kept.`); return false; }
    addImported(r.entries, source);
    fillEntrySelect();
    const two = r.entries.filter((e) => e.dim === 2);
    if (!two.length) {
      showMessage(`“${source}” holds only 3D entries (${r.entries.map((e) => e.name).join(', ')}): open them in IFS 3D. The previous IFS is kept.`, 'warning');
      return false;
    }
    loadEntry(allEntries(2).find((e) => e.source === source && e.name === two[0].name));
    const warn = r.warnings.length ? ` Warnings: ${r.warnings.join('; ')}.` : '';
    showMessage(`Imported ${r.entries.length} ${r.entries.length === 1 ? 'entry' : 'entries'} from “${source}”: ${r.entries.map((e) => e.name).join(', ')}.${warn}`, 'ok');
    return true;
  }

  ui.file.addEventListener('change', async () => {
    const f = ui.file.files && ui.file.files[0];
    if (!f) return;
    if (f.size > 4 * 1024 * 1024) { showMessage(`“${f.name}” is larger than 4 MB: not an .ifs file? The previous IFS is kept.`); return; }
    importText(await f.text(), f.name);
    ui.file.value = '';
  });
  ui.pasteLoad.addEventListener('click', () => importText(ui.paste.value, 'pasted text'));
  ui.stage.addEventListener('dragover', (ev) => { ev.preventDefault(); ui.dropHint.hidden = false; });
  ui.stage.addEventListener('dragleave', () => { ui.dropHint.hidden = true; });
  ui.stage.addEventListener('drop', async (ev) => {
    ev.preventDefault();
    ui.dropHint.hidden = true;
    const f = ev.dataTransfer.files && ev.dataTransfer.files[0];
    if (f) importText(await f.text(), f.name);
    else if (ev.dataTransfer.getData('text/plain')) importText(ev.dataTransfer.getData('text/plain'), 'dropped text');
  });
  const onPaste = (ev) => {
    if (ev.target.closest && ev.target.closest('input, textarea')) return;   // normal paste into fields
    const text = ev.clipboardData && ev.clipboardData.getData('text/plain');
    if (text && text.includes('{')) { ev.preventDefault(); importText(text, 'pasted text'); }
  };
  document.addEventListener('paste', onPaste);

  ui.exportIfs.addEventListener('click', () => {
    const r = fromCore(core.ifsWrite(model.name, rows(JSON.parse(good).maps), 2, JSON.parse(good).mode));
    if (!r.ok) { showMessage(r.error); return; }
    download(new Blob([r.text], { type: 'text/plain' }), `${model.name.replace(/[^A-Za-z0-9_-]+/g, '_') || 'ifs'}.ifs`);
  });
  ui.exportPng.addEventListener('click', () => {
    const w = Number(ui.pngSize.value);
    const h = Math.max(16, Math.round((w * lab.height()) / lab.width()));
    const area = (w * h) / Math.max(1, lab.width() * lab.height());
    const pts = Math.min(5e7, Math.max(2e6, targetPoints * area));
    // adaptive: the picture's piece size in export pixels (the core goes coarser only when the cap says so)
    const r = fromCore(lab.exportImage(w, h, pts, algo === 'det' ? Number(ui.level.value) : -1, ui.start.value,
      algo === 'adaptive' ? (adaptive ? adaptive.pixels : Number(ui.piece.value)) : 0));
    if (!r.ok) { showMessage(r.error); return; }
    const rgba = lab.exportPixels().slice();                 // copy out of wasm memory at once
    const cv = document.createElement('canvas');
    cv.width = r.width; cv.height = r.height;
    cv.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), r.width, r.height), 0, 0);
    cv.toBlob((blob) => download(blob, `${model.name.replace(/[^A-Za-z0-9_-]+/g, '_') || 'ifs'}-${r.width}x${r.height}.png`), 'image/png');
  });

  // ---- 7. Events and start-up -------------------------------------------------------------------------------
  function setPoints(n, { fromSlider = false } = {}) {
    if (!Number.isFinite(n) || n < 1) {
      showMessage(`The number of points must be a positive number, not “${ui.points.value}”. Keeping ${fmtInt(targetPoints)}.`);
      ui.points.setAttribute('aria-invalid', 'true');
      return;
    }
    ui.points.removeAttribute('aria-invalid');
    let capped = Math.round(n);
    if (capped > MAX_POINTS) {
      showMessage(`${fmtInt(n)} points is more than this lab computes: capped at ${fmtInt(MAX_POINTS)} (refined in chunks on every core, the page stays responsive).`, 'warning');
      capped = MAX_POINTS;
    } else if (/capped|number of points/.test(ui.message.textContent)) showMessage('');
    targetPoints = Math.max(100, capped);
    if (!fromSlider) {
      let k = 0;
      POINT_STEPS.forEach((s, i) => { if (Math.abs(Math.log(s / targetPoints)) < Math.abs(Math.log(POINT_STEPS[k] / targetPoints))) k = i; });
      ui.pointsSlider.value = String(k);
    }
    ui.points.value = fmtInt(targetPoints);
    ui.pointsSlider.setAttribute('aria-valuetext', `${fmtInt(targetPoints)} points`);
    restart();
  }

  function updateLevelRange() {
    const m = Math.max(1, model.maps.length);
    const kmax = m === 1 ? 12 : Math.min(12, Math.floor(Math.log(MAX_LEVEL_PIECES) / Math.log(m) + 1e-9));
    ui.level.max = String(kmax);
    if (Number(ui.level.value) > kmax) ui.level.value = String(kmax);
    const k = Number(ui.level.value);
    ui.levelOut.textContent = `level ${k}: ${m}^${k} = ${fmtInt(m ** k)} pieces (at most ${kmax} levels here)`;
    ui.level.setAttribute('aria-valuetext', `level ${k}, ${fmtInt(m ** k)} pieces`);
  }

  ui.entry.addEventListener('change', () => {
    const [src, name] = ui.entry.value.split('|');
    const e = allEntries(2).find((x) => x.source === src && x.name === name);
    if (e) loadEntry(e);
  });
  ui.mode.addEventListener('change', () => { beginEdit(); model.mode = ui.mode.value; endEdit(); afterModelChange(); });
  ui.undo.addEventListener('click', undo);
  ui.redo.addEventListener('click', redo);
  ui.add.addEventListener('click', () => {
    beginEdit();
    const k = model.maps.length;
    model.maps.push({ a: 0.4, b: 0, c: 0, d: 0.4, e: 0.3 * (k % 3), f: 0.3 * ((k + 1) % 3), p: 1 / (k + 1) });
    endEdit();
    afterModelChange({ rebuildEditor: true });
  });
  ui.frame.addEventListener('click', () => { lab.frame(true); restart(); });
  ui.handles.addEventListener('change', updateOverlay);
  container.querySelectorAll('input[name="ifs-algo"]').forEach((r) => r.addEventListener('change', () => {
    algo = container.querySelector('input[name="ifs-algo"]:checked').value;
    ui.chaosControls.hidden = algo !== 'chaos';
    ui.detControls.hidden = algo === 'chaos';
    ui.levelControls.hidden = algo !== 'det';
    ui.pieceLabel.hidden = algo !== 'adaptive';
    ui.startLabel.hidden = algo !== 'det';                 // adaptive starts from the attractor's bounding box
    restart();
  }));
  ui.pointsSlider.addEventListener('input', () => setPoints(POINT_STEPS[Number(ui.pointsSlider.value)], { fromSlider: true }));
  ui.points.addEventListener('change', () => setPoints(Number(ui.points.value.replace(/[, _]/g, ''))));
  ui.level.addEventListener('input', () => { updateLevelRange(); restart(); });
  ui.start.addEventListener('change', restart);
  ui.piece.addEventListener('change', restart);
  const toneChanged = () => { lab.setTone(ui.tone.value, Number(ui.gamma.value), Number(ui.brightness.value)); requestRender(); };
  ui.tone.addEventListener('change', toneChanged);
  ui.gamma.addEventListener('input', toneChanged);
  ui.brightness.addEventListener('input', toneChanged);
  const onKey = (ev) => {
    if (!(ev.ctrlKey || ev.metaKey)) return;
    if (ev.target.closest && ev.target.closest('input[type="text"], textarea')) return;  // native text undo
    const k = ev.key.toLowerCase();
    if (k === 'z' && !ev.shiftKey) { ev.preventDefault(); undo(); } else if ((k === 'z' && ev.shiftKey) || k === 'y') { ev.preventDefault(); redo(); }
  };
  document.addEventListener('keydown', onKey);
  const ro = new ResizeObserver(() => {
    if (!good) return;
    const v = fromCore(lab.view());
    lab.setView(v.xmin, v.xmax, v.ymin, v.ymax);
    restart();
  });

  // start-up: library, deep link, first picture
  try {
    await loadLibrary(core);
  } catch (e) {
    showMessage(String(e.message || e));
  }
  fillEntrySelect();
  lab.setTone(ui.tone.value, Number(ui.gamma.value), Number(ui.brightness.value));
  ui.points.value = fmtInt(targetPoints);
  ui.pointsSlider.value = String(POINT_STEPS.indexOf(DEFAULT_POINTS));
  const wanted = params.get('entry');
  let first = wanted ? findEntry(wanted, 2) : null;
  const twoD = allEntries(2);
  if (!first) first = findEntry('sierpinski', 2) || twoD[0];
  if (first) loadEntry(first, { undoable: false });
  if (wanted && !findEntry(wanted, 2)) {
    const in3d = findEntry(wanted, 3);
    const known = twoD.map((e) => e.name).join(', ');
    showMessage(in3d
      ? `“${wanted}” is a 3D entry: open it with #fig=ifs3d&entry=${in3d.name}. Known 2D entries: ${known}.`
      : `There is no IFS entry called “${wanted}”. Known entries: ${known}. Showing ${first ? first.name : 'nothing'}.`);
  }
  updateUndoButtons();
  ro.observe(ui.stage);

  return {
    unmount() {
      gen += 1;
      dead = true;
      ro.disconnect();
      document.removeEventListener('paste', onPaste);
      document.removeEventListener('keydown', onKey);
      clearTimeout(refineTimer);
      clearTimeout(fallbackTimer);
      pool.terminate();
      lab.delete();
    },
  };
}
