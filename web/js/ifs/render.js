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
// window.ifsLabStats = { fps, lastFrameMs, previewPoints, pictureThread ('page' | 'worker': where the last
// deterministic picture was drawn) } (read by the browser tests and bench.html).
import { fromCore } from '../core-json.js';
import { ifsLimits } from '../ifs-library.js';
import { PREVIEW_POINTS } from './constants.js';

// A level of at most this many pieces is drawn on the page thread (a few milliseconds); a larger one, and
// every adaptive picture, on the worker with the busy bar. A level above the core's cap (ifsLimits'
// max_2d_pieces) is refused at once, on the page.
const SYNC_PIECES = 20000;
import { fmtInt, fmtNum } from './format.js';

export function createRenderLoop(ctx) {
  const { core, lab, pool, ui, model, state } = ctx;
  let gen = 0;                       // one generation per restart: late worker deltas of older ones are dropped
  let frameQueued = false;
  let dirty = false;                 // the model changed since the last preview frame
  let refineTimer = 0;
  let fallbackTimer = 0;
  let shownLevel = null;             // the level drawn { level, start, pieces } (the controls may ask for another)
  let adaptive = null;               // the last adaptive result { pieces, min_level, max_level, pixels, cap }
  let picturePending = false;        // the model changed while the worker drew a picture during a drag
  let pictureBusy = false;           // the busy bar is showing the worker's picture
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
    if (state.algo === 'det' || state.algo === 'adaptive') {
      const req = pictureRequest();
      if (offThread(req)) {
        drawOffThread(req);
        return;
      }
      cancelPicture();
      showPicture(req, fromCore(lab.showPicture(req.algo, req.level, req.start, req.pixels, req.maxPixels)));
    } else {
      cancelPicture();
      lab.clear();
      lab.run(Math.min(state.targetPoints, PREVIEW_POINTS));
      lab.render();
      if (!state.dragging) { const g = gen; refineTimer = setTimeout(() => refine(g), 80); }
    }
    fps.lastMs = performance.now() - t0;
    updateOverlay();
    updateStatus();
  }

  // ---- Deterministic pictures (a level, the adaptive algorithm) ---------------------------------------
  // What to draw: { algo: 'level' | 'adaptive', level, start, pixels, maxPixels, pieces (a level's count) }.
  // Adaptive: the chosen largest piece, or (when that needs more pieces than the cap, as the maple's
  // overlapping maps do at 1 px) the next size up to 32 px that fits, with a note saying so.
  function pictureRequest() {
    if (state.algo === 'adaptive') {
      const want = Number(ui.piece.value);
      return { algo: 'adaptive', level: 0, start: 'square', pixels: want, maxPixels: 32, pieces: 0 };
    }
    const k = Number(ui.level.value);
    return { algo: 'level', level: k, start: ui.start.value, pixels: 0, maxPixels: 0,
      pieces: Math.pow(Math.max(1, model.good().maps.length), k) };
  }
  // The worker draws a picture that takes more than a few milliseconds: every adaptive one, a level of
  // more than SYNC_PIECES pieces (a level over the core's cap is refused at once, on the page).
  function offThread(req) {
    if (!ctx.rasterTask || !ctx.rasterTask.available) return false;
    return req.algo === 'adaptive' || (req.pieces > SYNC_PIECES && req.pieces <= ifsLimits(core).max_2d_pieces);
  }
  // The core's answer (picture_json or a failure) becomes the status and the messages; on a failure the
  // previous picture stays.
  function showPicture(req, r, thread = 'page') {
    if (r.ok) window.ifsLabStats.pictureThread = thread;
    if (!r.ok) {
      ctx.showMessage(`${r.error}. Still showing the previous picture.`, 'error', 'picture');
    } else if (req.algo === 'adaptive') {
      ctx.clearMessage('picture');
      adaptive = r;
      if (r.pixels !== req.pixels) {
        ctx.showMessage(`Pieces of at most ${req.pixels} px would need more than ${fmtInt(r.cap)} of them (these maps overlap), so this is drawn with pieces of at most ${r.pixels} px.`, 'warning', 'adaptive');
      } else ctx.clearMessage('adaptive');
    } else {
      ctx.clearMessage('picture');
      shownLevel = { level: req.level, start: req.start, pieces: r.pieces };
    }
    lab.render();
    updateOverlay();
    updateStatus();
  }
  // On the worker (ctx.rasterTask, IfsImageJob): the picture behind stays until the new one is adopted
  // into the page's histogram. While a map is dragged, a picture still being drawn is not abandoned:
  // the newest model is drawn once it is done (the drag stays fluid, the picture follows). Otherwise a
  // new request supersedes the running one, and the busy bar's Cancel stops it.
  function drawOffThread(req) {
    if (state.dragging && ctx.rasterTask.busy) { picturePending = true; return; }
    picturePending = false;
    pictureBusy = !state.dragging;
    const good = model.good();
    const view = fromCore(lab.view());
    const width = lab.width(), height = lab.height();
    let cancelledByUser = false;
    if (!state.dragging) {
      ctx.busy.show(req.algo === 'adaptive'
        ? `Adaptive algorithm: splitting the images of the bounding box until each is at most ${req.pixels} px…`
        : `Drawing level ${req.level}: ${fmtInt(req.pieces)} pieces…`, () => { cancelledByUser = true; ctx.rasterTask.cancel(); });
    }
    ctx.rasterTask.run({ type: 'image', rows: model.rows(good.maps), mode: good.mode, algo: req.algo, view, width, height,
      level: req.level, start: req.start, pixels: req.pixels, maxPixels: req.maxPixels, seed: 1 }).then((m) => {
      if (state.dead) return;
      if (m.cancelled) {
        if (cancelledByUser) {
          pictureBusy = false;
          ctx.busy.hide();
          ctx.showMessage(`Stopped: still showing the previous picture. A lower level${req.algo === 'adaptive' ? ' (or larger pieces)' : ''} draws faster.`, 'warning', 'picture');
          updateStatus();
        }
        return;                                             // superseded: the newer request is running
      }
      if (pictureBusy) ctx.busy.hide();
      pictureBusy = false;
      if (m.unavailable) {                                  // the worker failed: draw on the page
        showPicture(req, fromCore(lab.showPicture(req.algo, req.level, req.start, req.pixels, req.maxPixels)));
        return;
      }
      if (m.ok) {
        // adopt the worker's histogram, unless the canvas or the view changed meanwhile (draw again)
        lab.clear();
        const sameView = JSON.stringify(fromCore(lab.view())) === JSON.stringify(view);
        const sc = lab.scratchCounts();
        if (!sameView || lab.width() !== width || lab.height() !== height || sc.length !== m.counts.length) { restart(); return; }
        sc.set(m.counts);
        const sm = lab.scratchMapCounts();
        if (sm.length === m.mapCounts.length) sm.set(m.mapCounts);
        lab.mergeScratch(m.info.plotted, m.info.outside, m.info.runaway);
      }
      showPicture(req, m.ok ? m.info : m, 'worker');
      if (picturePending) restart();
    });
  }

  // Another kind of picture (or a small level) replaces the one being drawn on the worker: stop that one.
  function cancelPicture() {
    picturePending = false;
    if (!ctx.rasterTask || !ctx.rasterTask.busy) return;
    ctx.rasterTask.cancel();
    if (pictureBusy) ctx.busy.hide();
    pictureBusy = false;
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
      const v = shownLevel;
      ui.status.textContent = v
        ? `Level ${v.level}: ${fmtInt(v.pieces)} pieces = ${model.maps.length}^${v.level} images of the ${v.start === 'triangle' ? 'triangle' : 'unit square'}.`
        : '';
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
      window.ifsLabStats = { ...window.ifsLabStats, fps: fps.value, lastFrameMs: fps.lastMs, previewPoints: Math.min(state.targetPoints, PREVIEW_POINTS) };
    });
  }

  function beginDrag() { state.dragging = true; lab.setScale(2); fps.frames = 0; fps.since = performance.now(); }
  function endDrag() { state.dragging = false; lab.setScale(1); }

  // unmount: no refinement, no timer, no worker delta acts any more
  function stop() {
    gen += 1;
    cancelPicture();
    clearTimeout(refineTimer);
    clearTimeout(fallbackTimer);
  }

  return { restart, scheduleFrame, requestRender, updateStatus, updateOverlay, beginDrag, endDrag, stop,
    get adaptive() { return adaptive; } };
}
