// io.js — what goes into and out of the 2D lab: the library entries (worksheets/ifs/*.ifs, plus imported
// ones), importing .ifs text (file picker, pasted text, a dropped file or text, a paste onto the page),
// exporting the drawn IFS as .ifs and as a PNG rendered by the core at the chosen width.
//
//   const io = createIo(ctx)    ctx: { core, lab, ui, model, state, render, showMessage, afterModelChange }
//   io.fillEntrySelect()        the entry <select>: library and imported entries, the edited one
//   io.loadEntry(entry, { undoable })   make an entry the model when the core draws it (async: framed
//                                       on the worker); deep link. Refused or cancelled: nothing changes
//   io.syncEntrySelect()                the selector shows the drawn entry ("(edited)" once edited)
//   io.importText(text, source)         size cap, the core's reading (on the worker), its first 2D entry
//   io.dispose()                        remove the page-wide paste listener
//   download(blob, filename)            offer a blob as a downloaded file
import { fromCore } from '../core-json.js';
import { addImported, allEntries, displayName, ifsLimits, importSizeError, parseImport, textBytes } from '../ifs-library.js';
import { esc, fmtBytes } from './format.js';

// Framing an entry (the chaos-game estimate of its bounds, on the worker) that takes longer than this is
// stopped: an IFS whose points run away can make the estimate endless. The previous IFS stays.
export const FRAME_BUDGET_MS = 8000;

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

const fileStem = (name) => name.replace(/[^A-Za-z0-9_-]+/g, '_') || 'ifs';

export function createIo(ctx) {
  const { core, lab, ui, model, state } = ctx;
  let loadSeq = 0, importSeq = 0;
  // An import's message, shown where it can be seen: on a phone the file picker is far below it.
  const say = (text, kind) => {
    ctx.showMessage(text, kind);
    const r = ui.message.getBoundingClientRect();
    if (r.bottom < 0 || r.top > innerHeight) ui.message.scrollIntoView({ block: 'nearest' });
  };

  function fillEntrySelect() {
    const list = allEntries(2);
    const groups = {};
    for (const e of list) (groups[e.source] ||= []).push(e);
    ui.entry.innerHTML = Object.entries(groups).map(([src, es]) => `<optgroup label="${src === 'library' ? 'Library' : 'Imported: ' + esc(src)}">${
      es.map((e) => `<option value="${esc(src + '|' + e.name)}">${esc(displayName(e.name))}</option>`).join('')}</optgroup>`).join('')
      + '<option value="" disabled hidden class="ifs-edited-option"></option>';
    syncEntrySelect();
  }

  // The selector shows the entry that is drawn (the model the core accepted); once its maps were edited,
  // "<name> (edited)".
  function syncEntrySelect() {
    const good = model.good();
    if (!good) return;
    const e = allEntries(2).find((x) => x.source === good.source && x.name === good.name);
    const rows = model.rows(good.maps);
    const same = e && e.rows.length === rows.length && rows.every((v, i) => v === e.rows[i]);
    const edited = ui.entry.querySelector('.ifs-edited-option');
    if (same) { ui.entry.value = e.source + '|' + e.name; if (edited) edited.hidden = true; return; }
    if (edited) { edited.textContent = `${displayName(good.name)} (edited)`; edited.hidden = false; ui.entry.value = ''; }
  }

  const shownName = () => { const g = model.good(); return g ? `“${g.name}”` : 'nothing'; };
  const problems = (info) => (info.errors && info.errors.length ? info.errors.join('; ') : info.error);

  // Make an entry the model — only when the core accepts it and its view is framed (off the page thread
  // when a worker is there, with Cancel). On refusal or cancel the model, the picture, the maps table and
  // the selector stay as they were. -> { ok, warnings } | { ok: false, error } | { cancelled } | { stale }
  async function loadEntry(entry, { undoable = true } = {}) {
    const seq = ++loadSeq;
    const before = model.good();
    const restoreLab = () => { if (before) lab.setIfs(model.rows(before.maps), before.mode); };
    const info = fromCore(lab.setIfs(entry.rows, model.mode));
    if (!info.ok || (info.errors && info.errors.length)) {
      restoreLab();
      syncEntrySelect();
      return { ok: false, error: problems(info) };
    }
    let view = null;
    if (!before) lab.clear();               // start-up: fit the canvas first, so the view is framed to it
    // library entries are known to frame quickly (on the page); an imported one is framed on the worker
    if (ctx.task.available && entry.source !== 'library') {
      ctx.busy.show(`Framing “${entry.name}”: estimating its attractor's bounds…`, () => ctx.task.cancel());
      const watchdog = setTimeout(() => ctx.task.cancel(), FRAME_BUDGET_MS);
      const r = await ctx.task.run({ type: 'frame', rows: Array.from(entry.rows), mode: model.mode, width: lab.width(), height: lab.height() });
      clearTimeout(watchdog);
      if (seq !== loadSeq || state.dead) return { stale: true };
      ctx.busy.hide();
      if (r.cancelled) { restoreLab(); syncEntrySelect(); return { cancelled: true }; }
      if (r.ok && r.view) view = r.view;
    }
    if (undoable) model.beginEdit();
    model.load(entry.name, Array.from(entry.rows), entry.source);
    model.bbox = ctx.estimateBox(model.maps);
    if (undoable) ctx.endEdit();
    lab.setIfs(entry.rows, model.mode);
    if (view) lab.setView(view.xmin, view.xmax, view.ymin, view.ymax);
    ctx.afterModelChange({ rebuildEditor: true, reframe: !view, fit: true });
    const h = new URLSearchParams(location.hash.replace(/^#/, ''));
    if (h.get('fig') === 'ifs' && entry.source === 'library') {
      h.set('entry', entry.name);
      history.replaceState(null, '', '#' + h.toString());
    }
    return { ok: true, warnings: (fromCore(core.ifsInfo(entry.rows, 2, model.mode)).warnings || []).filter(Boolean) };
  }

  // Why loading the entry failed, for a message that ends by saying what is still drawn.
  const notDrawn = (res, name) => (res.cancelled
    ? `framing “${name}” was cancelled (or took longer than ${FRAME_BUDGET_MS / 1000} s)`
    : `“${name}” cannot be drawn: ${res.error}`);

  async function pickEntry(entry) {
    const res = await loadEntry(entry);
    if (res.stale || res.ok) return;
    say(`${notDrawn(res, entry.name)}. Still showing ${shownName()}: the picture was not replaced.`);
  }

  const list = (names) => (names.length > 8 ? `${names.slice(0, 8).join(', ')} and ${names.length - 8} more` : names.join(', '));

  // .ifs text (already read) from `source`: checked against the size cap before the core sees it, read
  // off the page thread, and its first 2D entry drawn — the message says which of these happened.
  async function importText(text, source, bytes = textBytes(text)) {
    const tooBig = importSizeError(core, bytes, source);
    if (tooBig) { say(tooBig); return false; }
    const seq = ++importSeq;
    ctx.busy.show(`Reading “${source}” (${fmtBytes(bytes)})…`, () => ctx.task.cancel());
    const r = await parseImport(core, ctx.task, text);
    if (seq !== importSeq || state.dead) return false;
    ctx.busy.hide();
    if (r.cancelled) { say(`Reading “${source}” was cancelled: nothing was imported. Still showing ${shownName()}.`, 'warning'); return false; }
    if (!r.ok) {
      say(`Could not import “${source}”: ${r.error}. The previous IFS is kept: still showing ${shownName()}.`);
      ui.message.dataset.line = String(r.line);
      ui.message.dataset.column = String(r.column);
      return false;
    }
    if (!r.entries.length) { say(`“${source}” holds no IFS entries. The previous IFS is kept: still showing ${shownName()}.`); return false; }
    addImported(r.entries, source);
    fillEntrySelect();
    const names = r.entries.map((e) => e.name);
    const two = r.entries.filter((e) => e.dim === 2);
    if (!two.length) {
      say(`“${source}” holds only 3D entries (${list(names)}): open them in IFS 3D. The previous IFS is kept: still showing ${shownName()}.`, 'warning');
      return false;
    }
    const head = `Imported ${r.entries.length} ${r.entries.length === 1 ? 'entry' : 'entries'} from “${source}”: ${list(names)}`;
    const res = await loadEntry(allEntries(2).find((e) => e.source === source && e.name === two[0].name));
    if (res.stale) return false;
    if (!res.ok) {
      say(`${head}; but ${notDrawn(res, two[0].name)}. Still showing ${shownName()}: the picture was not replaced.`);
      return false;
    }
    const warn = [...r.warnings, ...res.warnings];
    if (warn.length) say(`${head}. Drawing “${two[0].name}”, with warnings: ${warn.join('; ')}.`, 'warning');
    else say(`${head}. Drawing “${two[0].name}”.`, 'ok');
    return true;
  }

  // A file: its size is checked before it is read at all.
  async function importFile(f) {
    const tooBig = importSizeError(core, f.size, f.name);
    if (tooBig) { say(tooBig); return false; }
    return importText(await f.text(), f.name, f.size);
  }

  ui.entry.addEventListener('change', () => {
    const [src, name] = ui.entry.value.split('|');
    const e = allEntries(2).find((x) => x.source === src && x.name === name);
    if (e) pickEntry(e);
  });
  ui.file.addEventListener('change', async () => {
    const f = ui.file.files && ui.file.files[0];
    if (!f) return;
    ui.file.value = '';
    await importFile(f);
  });
  ui.pasteLoad.addEventListener('click', () => importText(ui.paste.value, 'pasted text'));
  // a paste into the box that is over the cap never lands there (a 13 MB text would stall the box)
  ui.paste.addEventListener('paste', (ev) => {
    const text = ev.clipboardData && ev.clipboardData.getData('text/plain');
    if (!text) return;
    const tooBig = importSizeError(core, textBytes(text), 'pasted text');
    if (tooBig) { ev.preventDefault(); say(tooBig); }
  });
  // text typed or put into the box by a script past the cap: said at once, and Load waits until it fits
  ui.paste.addEventListener('input', () => {
    const v = ui.paste.value;
    const tooBig = v.length * 3 > ifsLimits(core).max_import_bytes ? importSizeError(core, textBytes(v), 'pasted text') : null;
    ui.pasteLoad.disabled = !!tooBig;
    if (tooBig) ctx.showMessage(tooBig, 'error', 'paste-box');
    else ctx.clearMessage('paste-box');
  });
  ui.stage.addEventListener('dragover', (ev) => { ev.preventDefault(); ui.dropHint.hidden = false; });
  ui.stage.addEventListener('dragleave', () => { ui.dropHint.hidden = true; });
  ui.stage.addEventListener('drop', async (ev) => {
    ev.preventDefault();
    ui.dropHint.hidden = true;
    const f = ev.dataTransfer.files && ev.dataTransfer.files[0];
    if (f) importFile(f);
    else if (ev.dataTransfer.getData('text/plain')) importText(ev.dataTransfer.getData('text/plain'), 'dropped text');
  });
  const onPaste = (ev) => {
    if (ev.target.closest && ev.target.closest('input, textarea')) return;   // normal paste into fields
    const text = ev.clipboardData && ev.clipboardData.getData('text/plain');
    if (text && text.includes('{')) { ev.preventDefault(); importText(text, 'pasted text'); }
  };
  document.addEventListener('paste', onPaste);

  ui.exportIfs.addEventListener('click', () => {
    const good = model.good();
    const r = fromCore(core.ifsWrite(model.name, model.rows(good.maps), 2, good.mode));
    if (!r.ok) { ctx.showMessage(r.error); return; }
    download(new Blob([r.text], { type: 'text/plain' }), `${fileStem(model.name)}.ifs`);
  });
  // PNG export: on the worker (ctx.rasterTask, the busy bar with Cancel) when there is one, else here.
  ui.exportPng.addEventListener('click', async () => {
    const w = Number(ui.pngSize.value);
    const h = Math.max(16, Math.round((w * lab.height()) / lab.width()));
    const area = (w * h) / Math.max(1, lab.width() * lab.height());
    const points = Math.min(5e7, Math.max(2e6, state.targetPoints * area));
    // adaptive: the picture's piece size in export pixels (the core goes coarser only when the cap says so)
    const adaptive = ctx.render.adaptive;
    const algo = state.algo === 'det' ? 'level' : state.algo;
    const level = Number(ui.level.value), start = ui.start.value;
    const pixels = state.algo === 'adaptive' ? (adaptive ? adaptive.pixels : Number(ui.piece.value)) : 0;
    let info, rgba;
    if (ctx.rasterTask.available && !ctx.rasterTask.busy) {
      const good = model.good();
      let cancelled = false;
      ctx.busy.show(`Exporting a ${w} × ${h} PNG…`, () => { cancelled = true; ctx.rasterTask.cancel(); });
      const m = await ctx.rasterTask.run({ type: 'image', rows: model.rows(good.maps), mode: good.mode, algo,
        view: fromCore(lab.view()), width: w, height: h, points, level, start, pixels, maxPixels: 64, seed: 1,
        tone: { mode: ui.tone.value, gamma: Number(ui.gamma.value), brightness: Number(ui.brightness.value) } });
      ctx.busy.hide();
      if (m.cancelled) {
        if (cancelled) ctx.showMessage('The PNG export was stopped: nothing was saved.', 'warning', 'export');
        return;
      }
      if (!m.unavailable) { info = m.ok ? m.info : m; rgba = m.rgba; }
    }
    if (!info) {
      info = fromCore(lab.exportImage(algo, w, h, points, level, start, pixels));
      if (info.ok) rgba = lab.exportPixels().slice();        // copy out of wasm memory at once
    }
    if (!info.ok) { ctx.showMessage(`The PNG was not exported: ${info.error}.`, 'error', 'export'); return; }
    ctx.clearMessage('export');
    const cv = document.createElement('canvas');
    cv.width = info.width; cv.height = info.height;
    cv.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), info.width, info.height), 0, 0);
    cv.toBlob((blob) => download(blob, `${fileStem(model.name)}-${info.width}x${info.height}.png`), 'image/png');
  });

  return { fillEntrySelect, syncEntrySelect, loadEntry, importText, dispose() { document.removeEventListener('paste', onPaste); } };
}
