// ifs/index.js — the 2D IFS lab (#fig=ifs, #fig=ifs&entry=<name>): pick a library entry, watch the chaos
// game (100 … tens of millions of points, refined on every core while idle) or the deterministic
// algorithm (levels 0..k, or adaptive), edit the maps by dragging their parallelograms or in the numeric
// table, import/export .ifs and PNG. All numbers come from the C++ core (IfsLab2D, bindings_ifs.cpp); the
// density image is tone-mapped by the core and drawn by the C++ WebGL2 renderer as one textured quad.
//
// The modules of this folder share one context object `ctx` that mount() builds and wires:
//   markup.js     the page and its elements (ctx.ui)
//   model.js      the editable maps and undo/redo (ctx.model; no DOM, no core)
//   render.js     the render loop: preview frames, idle refinement on the worker pool, status, overlay
//   editor.js     the numeric table and the drag overlay (ctx.editor, ctx.overlay)
//   io.js         library entries, .ifs import, .ifs and PNG export
//   controls.js   algorithm, points, level, tone, undo/redo buttons and keys
//   overlay.js    the SVG parallelograms and their handles
//   frames.js     their geometry: maps as images of a reference box, drags, the handle layout (no DOM)
//   busy.js       the busy bar with Cancel over the picture while heavy work runs on a worker (ctx.task:
//                 imports, framing; ctx.rasterTask: large levels, the adaptive algorithm, PNG export)
//   format.js     the lab's number formatting (one place); constants.js its fixed numbers
// Here: the messages, handing the model to the core (applyModel), start-up and unmount.
import { ChaosPool, IfsTask } from '../ifs-pool.js';
import { createBusy } from './busy.js';
import { loadLibrary, allEntries, findEntry } from '../ifs-library.js';
import { fromCore } from '../core-json.js';
import { DEFAULT_POINTS, POINT_STEPS, BOX_POINTS, BOX_MIN_P } from './constants.js';
import { attractorBox, chooseBox, corners, fixedPoint } from './frames.js';
import { fmtInt } from './format.js';
import { renderMarkup } from './markup.js';
import { IfsModel } from './model.js';
import { createRenderLoop } from './render.js';
import { createEditor, createMapOverlay } from './editor.js';
import { createIo, download } from './io.js';
import { createControls } from './controls.js';

export { download };

export async function mount(container, { core, params }) {
  const ui = renderMarkup(container);

  // The message above the picture. `from` tags a message that a later state of the same control
  // clears (clearMessage(from)); any other message replaces it.
  function showMessage(text, kind = 'error', from = '') {
    delete ui.message.dataset.from;
    ui.message.textContent = text;
    ui.message.hidden = !text;
    ui.message.dataset.kind = kind;
    if (from) ui.message.dataset.from = from;
  }
  function clearMessage(from) { if (ui.message.dataset.from === from) showMessage(''); }

  const lab = new core.IfsLab2D('#ifs-canvas');
  if (!lab.ok()) {
    showMessage(`WebGL2 is needed for the IFS lab: ${lab.glError()}`);
    return { unmount() { lab.delete(); } };
  }

  const ctx = {
    core, lab, ui, container,
    pool: new ChaosPool(),
    task: new IfsTask(),                  // one-off heavy jobs off the page thread (read an import, frame a view)
    rasterTask: new IfsTask(),            // the pictures off the page thread (a large level, adaptive, PNG export)
    busy: createBusy(ui.stage, { prefix: 'ifs' }),
    model: new IfsModel(),
    // algo: 'chaos' | 'det' | 'adaptive'; lastInfo: the core's info on the drawn IFS; dead: unmounted
    state: { algo: 'chaos', targetPoints: DEFAULT_POINTS, dragging: false, dead: false, lastInfo: null },
    showMessage, clearMessage, applyModel, afterModelChange, endEdit, undo, redo, estimateBox, referenceBox, fitFrames,
  };
  const { model, state } = ctx;

  function updateUndoButtons() { ui.undo.disabled = !model.canUndo; ui.redo.disabled = !model.canRedo; }
  function endEdit() { model.endEdit(); updateUndoButtons(); }
  function undo() { const changed = model.undo(); updateUndoButtons(); if (changed) afterModelChange({ rebuildEditor: true }); }
  function redo() { const changed = model.redo(); updateUndoButtons(); if (changed) afterModelChange({ rebuildEditor: true }); }

  // Hand the model to the core. On success it is drawn; on failure the message names the problem and
  // the last good IFS keeps being drawn.
  function applyModel() {
    const info = fromCore(lab.setIfs(model.rows(), model.mode));
    if (!info.ok) {
      const errs = info.errors && info.errors.length ? info.errors.join('; ') : info.error;
      showMessage(`This IFS cannot be drawn: ${errs}. Still showing the last valid IFS.`);
      return false;
    }
    model.accept();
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
    state.lastInfo = info;
    ctx.editor.refreshInfo();
  }

  // The attractor's bounding box (the overlay's reference box when the unit square is small in the
  // picture): the core's seeded chaos-game points with the given probabilities (they reach the fern's tip),
  // each at least BOX_MIN_P of their sum so that no map is left out (a p of 0 draws the same attractor).
  function estimateBox(maps) {
    if (!maps.length) return null;
    const ps = maps.map((m) => (Number.isFinite(m.p) && m.p > 0 ? m.p : 0));
    const sum = ps.reduce((x, y) => x + y, 0) || 1;
    const rows = maps.flatMap((m, i) => [m.a, m.b, m.c, m.d, m.e, m.f, Math.max(ps[i], BOX_MIN_P * sum)]);
    const r = fromCore(core.ifsChaosPoints(rows, 2, 1, BOX_POINTS, 20));
    if (!r.ok) return null;
    const fixed = maps.map(fixedPoint).filter(Boolean).flat();
    return attractorBox([...r.points, ...fixed]);
  }
  // The box each map's frame is the image of ({ box, kind }), as the Frames choice and the model say.
  function referenceBox() { return chooseBox(ui.frames.value, model.bbox); }
  // Grow the view (never shrink it) so that every frame and the reference box are in the picture.
  function fitFrames() {
    const ref = referenceBox();
    if (ref.kind === 'unit' || !model.hasGood) return false;
    const v = fromCore(lab.view());
    const b = ref.box;
    let x0 = v.xmin, x1 = v.xmax, y0 = v.ymin, y1 = v.ymax;
    const pts = [[b.xmin, b.ymin], [b.xmax, b.ymax], ...model.maps.flatMap((m) => corners(m, b))];
    for (const [x, y] of pts) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    if (x0 === v.xmin && x1 === v.xmax && y0 === v.ymin && y1 === v.ymax) return false;
    const f = fromCore(core.ifsFrameView(x0, x1, y0, y1, lab.width(), lab.height(), 0.03));
    lab.setView(f.xmin, f.xmax, f.ymin, f.ymax);
    return true;
  }

  function afterModelChange({ rebuildEditor = false, reframe = false, fit = false } = {}) {
    const ok = applyModel();
    ui.mode.value = model.mode;
    if (rebuildEditor) ctx.editor.build(); else ctx.editor.refreshValues();
    ctx.controls.updateLevelRange();
    updateUndoButtons();
    if (ok && reframe) lab.frame(true);
    if (ok && fit) fitFrames();
    ctx.io.syncEntrySelect();
    ctx.render.restart();
  }

  ctx.render = createRenderLoop(ctx);
  ctx.overlay = createMapOverlay(ctx);
  ctx.editor = createEditor(ctx);
  ctx.io = createIo(ctx);
  ctx.controls = createControls(ctx);
  const ro = new ResizeObserver(() => {
    if (!model.hasGood) return;
    const v = fromCore(lab.view());
    lab.setView(v.xmin, v.xmax, v.ymin, v.ymax);
    ctx.render.restart();
  });

  // start-up: library, deep link, first picture
  try {
    await loadLibrary(core);
  } catch (e) {
    showMessage(String(e.message || e));
  }
  ctx.io.fillEntrySelect();
  lab.setTone(ui.tone.value, Number(ui.gamma.value), Number(ui.brightness.value));
  ui.points.value = fmtInt(state.targetPoints);
  ui.pointsOut.textContent = fmtInt(state.targetPoints);
  ctx.controls.showSliderValues();
  ui.pointsSlider.value = String(POINT_STEPS.indexOf(DEFAULT_POINTS));
  const wanted = params.get('entry');
  let first = wanted ? findEntry(wanted, 2) : null;
  const twoD = allEntries(2);
  if (!first) first = findEntry('sierpinski', 2) || twoD[0];
  if (first) {
    const res = await ctx.io.loadEntry(first, { undoable: false });
    if (!res.ok && !res.stale) showMessage(`“${first.name}” cannot be drawn: ${res.error || 'framing was cancelled'}.`);
  }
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
      state.dead = true;
      ctx.render.stop();
      ro.disconnect();
      ctx.io.dispose();
      ctx.controls.dispose();
      ctx.pool.terminate();
      ctx.task.terminate();
      ctx.rasterTask.terminate();
      ctx.busy.dispose();
      lab.delete();
    },
  };
}
