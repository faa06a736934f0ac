// io.js — what goes into and out of the 2D lab: the library entries (worksheets/ifs/*.ifs, plus imported
// ones), importing .ifs text (file picker, pasted text, a dropped file or text, a paste onto the page),
// exporting the drawn IFS as .ifs and as a PNG rendered by the core at the chosen width.
//
//   const io = createIo(ctx)    ctx: { core, lab, ui, model, state, render, showMessage, afterModelChange }
//   io.fillEntrySelect()        the entry <select>: library and imported entries, the edited one
//   io.loadEntry(entry, { undoable })   make an entry the model (undoable unless at start-up); deep link
//   io.importText(text, source)         parse .ifs text with the core; load its first 2D entry
//   io.dispose()                        remove the page-wide paste listener
//   download(blob, filename)            offer a blob as a downloaded file
import { fromCore } from '../core-json.js';
import { addImported, allEntries, displayName } from '../ifs-library.js';
import { esc } from './format.js';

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

  function fillEntrySelect() {
    const list = allEntries(2);
    const groups = {};
    for (const e of list) (groups[e.source] ||= []).push(e);
    ui.entry.innerHTML = Object.entries(groups).map(([src, es]) => `<optgroup label="${src === 'library' ? 'Library' : 'Imported: ' + esc(src)}">${
      es.map((e) => `<option value="${esc(src + '|' + e.name)}">${esc(displayName(e.name))}</option>`).join('')}</optgroup>`).join('')
      + (model.name && !list.some((e) => e.name === model.name) ? `<option value="" disabled>${esc(displayName(model.name))} (edited)</option>` : '');
  }

  function loadEntry(entry, { undoable = true } = {}) {
    if (undoable) model.beginEdit();
    model.load(entry.name, entry.rows);
    if (undoable) ctx.endEdit();
    ui.entry.value = entry.source + '|' + entry.name;
    ctx.afterModelChange({ rebuildEditor: true, reframe: true });
    const h = new URLSearchParams(location.hash.replace(/^#/, ''));
    if (h.get('fig') === 'ifs' && entry.source === 'library') {
      h.set('entry', entry.name);
      history.replaceState(null, '', '#' + h.toString());
    }
  }

  function importText(text, source) {
    const r = fromCore(core.ifsParse(text));
    if (!r.ok) {
      ctx.showMessage(`Could not import “${source}”: ${r.error}. The previous IFS is kept.`);
      ui.message.dataset.line = String(r.line);
      ui.message.dataset.column = String(r.column);
      return false;
    }
    if (!r.entries.length) { ctx.showMessage(`“${source}” holds no IFS entries. The previous IFS is kept.`); return false; }
    addImported(r.entries, source);
    fillEntrySelect();
    const two = r.entries.filter((e) => e.dim === 2);
    if (!two.length) {
      ctx.showMessage(`“${source}” holds only 3D entries (${r.entries.map((e) => e.name).join(', ')}): open them in IFS 3D. The previous IFS is kept.`, 'warning');
      return false;
    }
    loadEntry(allEntries(2).find((e) => e.source === source && e.name === two[0].name));
    const warn = r.warnings.length ? ` Warnings: ${r.warnings.join('; ')}.` : '';
    ctx.showMessage(`Imported ${r.entries.length} ${r.entries.length === 1 ? 'entry' : 'entries'} from “${source}”: ${r.entries.map((e) => e.name).join(', ')}.${warn}`, 'ok');
    return true;
  }

  ui.entry.addEventListener('change', () => {
    const [src, name] = ui.entry.value.split('|');
    const e = allEntries(2).find((x) => x.source === src && x.name === name);
    if (e) loadEntry(e);
  });
  ui.file.addEventListener('change', async () => {
    const f = ui.file.files && ui.file.files[0];
    if (!f) return;
    if (f.size > 4 * 1024 * 1024) { ctx.showMessage(`“${f.name}” is larger than 4 MB: not an .ifs file? The previous IFS is kept.`); return; }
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
    const good = model.good();
    const r = fromCore(core.ifsWrite(model.name, model.rows(good.maps), 2, good.mode));
    if (!r.ok) { ctx.showMessage(r.error); return; }
    download(new Blob([r.text], { type: 'text/plain' }), `${fileStem(model.name)}.ifs`);
  });
  ui.exportPng.addEventListener('click', () => {
    const w = Number(ui.pngSize.value);
    const h = Math.max(16, Math.round((w * lab.height()) / lab.width()));
    const area = (w * h) / Math.max(1, lab.width() * lab.height());
    const pts = Math.min(5e7, Math.max(2e6, state.targetPoints * area));
    // adaptive: the picture's piece size in export pixels (the core goes coarser only when the cap says so)
    const adaptive = ctx.render.adaptive;
    const r = fromCore(lab.exportImage(w, h, pts, state.algo === 'det' ? Number(ui.level.value) : -1, ui.start.value,
      state.algo === 'adaptive' ? (adaptive ? adaptive.pixels : Number(ui.piece.value)) : 0));
    if (!r.ok) { ctx.showMessage(r.error); return; }
    const rgba = lab.exportPixels().slice();                 // copy out of wasm memory at once
    const cv = document.createElement('canvas');
    cv.width = r.width; cv.height = r.height;
    cv.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), r.width, r.height), 0, 0);
    cv.toBlob((blob) => download(blob, `${fileStem(model.name)}-${r.width}x${r.height}.png`), 'image/png');
  });

  return { fillEntrySelect, loadEntry, importText, dispose() { document.removeEventListener('paste', onPaste); } };
}
