// render.js — the 2D lab's render loop: one picture per model (chaos game, a deterministic level, or the
// adaptive deterministic algorithm), the chaos game's live preview while dragging or typing (one frame
// per animation frame, half resolution), idle refinement on the worker pool (every core; chunks on the
// page thread when there are no workers), the status line and the SVG overlay of the maps.
//
//   const r = createRenderLoop(ctx)    ctx: { core, lab, pool, ui, model, state, overlay, showMessage,
//                                       applyModel, editor }; state: { algo, targetPoints, dragging, dead }
//   r.restart()          redraw from scratch (a first batch at once, then refinement while idle)
//   r.scheduleFrame()    the model changed: one preview frame at the next animation frame
//   r.requestRender()    the histogram or the tone changed: redraw it at the next animation frame
//   r.beginDrag() / r.endDrag()   live preview at half resolution while a map is dragged
//   r.updateStatus(), r.updateOverlay(), r.adaptive (the last adaptive result), r.stop()
//
// window.ifsLabStats = { fps, lastFrameMs, previewPoints } (read by the browser tests and bench.html).
import { fromCore } from '../core-json.js';
import { PREVIEW_POINTS } from './constants.js';
import { fmtInt, fmtNum } from './format.js';

export function createRenderLoop(ctx) {
  const { core, lab, pool, ui, model, state } = ctx;
  let gen = 0;                       // one generation per restart: late worker deltas of older ones are dropped
  let frameQueued = false;
  let dirty = false;                 // the model changed since the last preview frame
  let refineTimer = 0;
  let fallbackTimer = 0;
  let levelPieces = 0;
  let adaptive = null;               // the last adaptive result { pieces, min_level, max_level, pixels, cap }
  const fps = { frames: 0, since: performance.now(), value: 0, lastMs: 0 };
  window.ifsLabStats = { fps: 0, lastFrameMs: 0, previewPoints: PREVIEW_POINTS };

  // Redraw from scratch: a first batch of points at once (the live preview), then refinement while idle.
  function restart() {
    gen += 1;
    pool.stop();
    clearTimeout(refineTimer);
    clearTimeout(fallbackTimer);
    if (!model.hasGood) return;
    const t0 = performance.now();
    if (state.algo === 'det') {
      const r = fromCore(lab.showLevel(Number(ui.level.value), ui.start.value));
      if (!r.ok) ctx.showMessage(r.error);
      lab.render();
      levelPieces = r.ok ? r.pieces : 0;
    } else if (state.algo === 'adaptive') {
      // the chosen largest piece, or (when that needs more pieces than the cap, as the maple's
      // overlapping maps do at 1 px) the next size up to 32 px that fits, with a note saying so
      const want = Number(ui.piece.value);
      const r = fromCore(lab.showAdaptive(want, true));
      if (!r.ok) {
        ctx.showMessage(`${r.error}. Still showing the previous picture.`, 'error', 'adaptive');
      } else {
        adaptive = r;
        if (r.pixels !== want) {
          ctx.showMessage(`Pieces of at most ${want} px would need more than ${fmtInt(r.cap)} of them (these maps overlap), so this is drawn with pieces of at most ${r.pixels} px.`, 'warning', 'adaptive');
        } else ctx.clearMessage('adaptive');
      }
      lab.render();
    } else {
      lab.clear();
      lab.run(Math.min(state.targetPoints, PREVIEW_POINTS));
      lab.render();
      if (!state.dragging) { const g = gen; refineTimer = setTimeout(() => refine(g), 80); }
    }
    fps.lastMs = performance.now() - t0;
    updateOverlay();
    updateStatus();
  }

  // Idle refinement: the remaining points on the worker pool (every core), merged as they arrive.
  function refine(g) {
    if (g !== gen || state.dead) return;
    const remaining = state.targetPoints - lab.points();
    if (remaining <= 0) { updateStatus(); return; }
    if (pool.size > 0 && !pool.failed) {
      const good = model.good();
      pool.start({ rows: model.rows(good.maps), dim: 2, mode: good.mode, view: fromCore(lab.view()),
        width: lab.width(), height: lab.height(), planes: lab.planes(), seed: 1000 + g, points: remaining },
      (m) => {
        if (g !== gen || state.dead) return;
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
        lab.run(Math.min(2e6, state.targetPoints - lab.points()));
        requestRender();
        if (lab.points() < state.targetPoints) fallbackTimer = setTimeout(step, 0);
      };
      step();
    }
    updateStatus();
  }

  function requestRender() {
    if (frameQueued) return;
    frameQueued = true;
    requestAnimationFrame(() => { frameQueued = false; if (state.dead) return; lab.render(); updateStatus(); });
  }

  function updateStatus() {
    if (!model.hasGood) { ui.status.textContent = ''; return; }
    if (state.algo === 'adaptive') {
      ui.status.textContent = adaptive
        ? `Adaptive: ${fmtInt(adaptive.pieces)} images of the attractor's bounding box, each split until it is at most ${adaptive.pixels} px across (${adaptive.min_level === adaptive.max_level
          ? `all at level ${adaptive.min_level}: every map shrinks alike`
          : `levels ${adaptive.min_level} to ${adaptive.max_level}: deep where a map shrinks slowly`}).`
        : '';
      return;
    }
    if (state.algo === 'det') {
      const k = Number(ui.level.value);
      ui.status.textContent = `Level ${k}: ${fmtInt(levelPieces)} pieces = ${model.maps.length}^${k} images of the ${ui.start.value === 'triangle' ? 'triangle' : 'unit square'}.`;
      return;
    }
    const pts = lab.points();
    const done = pts >= state.targetPoints;
    let s = `Points so far: ${fmtInt(pts)} of ${fmtInt(state.targetPoints)}`;
    s += done ? ' — done.' : (state.dragging ? ' (live preview)' : ` — refining on ${pool.size || 1} ${pool.size > 1 ? 'workers' : 'thread'}…`);
    if (state.dragging && fps.value) s += ` ${fps.value.toFixed(0)} frames/s, ${fmtInt(Math.min(state.targetPoints, PREVIEW_POINTS))} points per frame (half resolution while dragging).`;
    const run = lab.runaway();
    if (run > 0) s += ` ${fmtInt(run)} runaway points dropped.`;
    ui.status.textContent = s;
    ui.status.dataset.points = String(pts);
    ui.status.dataset.done = String(done);
  }

  function updateOverlay() {
    ui.overlay.style.display = ui.handles.checked ? '' : 'none';
    const good = model.good();
    const maps = good ? good.maps : [];
    ui.overlay.dataset.maps = String(model.maps.length);
    const ref = ctx.referenceBox();
    ctx.overlay.update(model.maps.length ? model.maps : maps, fromCore(lab.view()), fromCore(core.ifsMapColours(Math.max(1, model.maps.length))), ref);
    const b = ref.box;
    const auto = ui.frames.value === 'auto';
    const note = ref.kind === 'unit' ? `Now: the unit square [0, 1] × [0, 1]${auto ? ' (a fair frame of this attractor)' : ''}.`
      : `Now: ${auto ? 'the unit square is small in this picture, so ' : ''}the attractor's bounding box [${fmtNum(b.xmin)}, ${fmtNum(b.xmax)}] × [${fmtNum(b.ymin)}, ${fmtNum(b.ymax)}] (estimated when the IFS was loaded or re-framed).`;
    if (ui.framesNote.textContent !== note) ui.framesNote.textContent = note;
  }

  // one preview frame (coalesced per animation frame) while dragging or typing
  function scheduleFrame() {
    dirty = true;
    if (frameQueued) return;
    frameQueued = true;
    requestAnimationFrame(() => {
      frameQueued = false;
      if (state.dead) return;
      if (!dirty) { lab.render(); updateStatus(); return; }
      dirty = false;
      if (ctx.applyModel()) restart();
      else updateOverlay();
      ctx.editor.refreshValues();
      const now = performance.now();
      fps.frames += 1;
      if (now - fps.since > 500) { fps.value = (fps.frames * 1000) / (now - fps.since); fps.frames = 0; fps.since = now; }
      window.ifsLabStats = { fps: fps.value, lastFrameMs: fps.lastMs, previewPoints: Math.min(state.targetPoints, PREVIEW_POINTS) };
    });
  }

  function beginDrag() { state.dragging = true; lab.setScale(2); fps.frames = 0; fps.since = performance.now(); }
  function endDrag() { state.dragging = false; lab.setScale(1); }

  // unmount: no refinement, no timer, no worker delta acts any more
  function stop() {
    gen += 1;
    clearTimeout(refineTimer);
    clearTimeout(fallbackTimer);
  }

  return { restart, scheduleFrame, requestRender, updateStatus, updateOverlay, beginDrag, endDrag, stop,
    get adaptive() { return adaptive; } };
}
