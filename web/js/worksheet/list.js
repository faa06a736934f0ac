// list.js — the list of worksheets (`#ws=index`): every worksheet of worksheets/index.json with its
// progress, and the progress export/import tools (the import control is shared with the player).
//
// Section index
//   1. loadIndex(): worksheets/index.json, ids checked
//   2. mountList(): the page
//   3. importControl(): "Import progress…" button, hidden file input, status line
import { h, parseJson, coreError, fetchText } from './dom.js';
import * as progress from './progress.js';

export const INDEX_URL = 'worksheets/index.json';
export const ID_RE = /^[a-z0-9-]+$/;

// ---- 1. The index file ---------------------------------------------------------------------------------
// worksheets/index.json: {"worksheets": [{"id": "composition", "file": "composition.json"}, …]}; an entry
// with "space": "3d" is a 3D sheet (checked by the 3D module, which the list does not load: it shows the
// entry's own title, section and steps)
export async function loadIndex() {
  const text = await fetchText(INDEX_URL);
  let doc;
  try { doc = JSON.parse(text); } catch (e) { throw new Error(`${INDEX_URL} is not valid JSON (${e.message})`); }
  const list = Array.isArray(doc) ? doc : doc && doc.worksheets;
  if (!Array.isArray(list)) throw new Error(`${INDEX_URL} has no "worksheets" list`);
  return list.filter((w) => w && typeof w.id === 'string' && ID_RE.test(w.id))
    .map((w) => ({ id: w.id, file: typeof w.file === 'string' ? w.file : `${w.id}.json`,
      space: w.space === '3d' ? '3d' : '2d',
      title: typeof w.title === 'string' ? w.title : w.id, section: typeof w.section === 'string' ? w.section : '',
      steps: Number.isInteger(w.steps) && w.steps > 0 ? w.steps : 0 }));
}

// ---- 2. The page -------------------------------------------------------------------------------------------
export async function mountList(root, core, embed) {
  root.append(h('h1', { text: 'Worksheets' }),
    h('p', { class: 'ws-lede', text: 'Exercises for the transformations lecture. Each step checks your answer, ' +
      'marks the wrong cells and names the mistake (for example, the factors in the wrong order). ' +
      'Work in pairs, as in the lecture; your progress stays in this browser.' }));
  let index;
  try { index = await loadIndex(); } catch (e) {
    root.append(h('p', { class: 'ws-problem', role: 'alert', text: `The list of worksheets could not be read: ${e.message}.` }));
    return;
  }
  const list = h('ol', { class: 'ws-index' });
  root.append(list);
  const texts = await Promise.all(index.map((w) => (w.space === '3d' ? null
    : fetchText(`worksheets/${w.file}`).catch((e) => ({ fetchError: e.message })))));
  index.forEach((w, i) => {
    const t = texts[i];
    const info = w.space === '3d' ? { ok: true, title: w.title, section: w.section, steps: w.steps }
      : typeof t === 'string' ? parseJson(core.wsLoad(t)) : { ok: false, error: t.fetchError };
    const rec = progress.loadProgress(w.id);
    const li = h('li', { class: 'ws-index-item' });
    if (!info.ok) {
      li.append(h('span', { class: 'ws-index-title', text: w.id }),
        h('span', { class: 'ws-index-bad', text: ` — cannot be opened: ${coreError(info)}` }));
    } else {
      const done = rec ? Object.values(rec.steps).filter((s) => s.completed).length : 0;
      const n = info.steps;
      const link = h('a', { href: `#ws=${w.id}`, class: 'ws-index-link' },
        h('span', { class: 'ws-index-title', text: info.title }));
      li.append(link,
        h('span', { class: 'ws-index-section', text: info.section }),
        h('span', { class: 'ws-index-progress', text: done === 0 ? `${n} steps` : `${done} of ${n} steps completed` }));
      if (done === n && n > 0) li.classList.add('ws-index-done');
    }
    list.append(li);
  });
  if (!embed) {
    const imp = importControl(() => { root.replaceChildren(); mountList(root, core, embed); });
    root.append(h('div', { class: 'ws-index-tools' },
      h('button', { type: 'button', text: 'Export all progress', onclick: () => {
        progress.downloadJson(progress.exportDocument(), 'transformlab-progress.json');
      } }), imp.button, imp.input, imp.status));
  }
}

// ---- 3. Import control ---------------------------------------------------------------------------------------
// onDone(ids, statusText, { saved, failed }) after a file that passed the checks (ids: every worksheet in it;
// failed ones are kept in memory until the page is closed, and the status says so).
export function importControl(onDone) {
  const input = h('input', { type: 'file', accept: '.json,application/json', class: 'visually-hidden', tabindex: '-1', 'aria-hidden': 'true' });
  const status = h('p', { class: 'ws-tool-status', role: 'status' });
  const button = h('button', { type: 'button', text: 'Import progress…', onclick: () => input.click() });
  input.addEventListener('change', async () => {
    const file = input.files && input.files[0];
    input.value = '';
    if (!file) return;
    let text;
    try { text = await file.text(); } catch (e) {
      status.textContent = `The file could not be read (${e && e.name ? e.name : 'error'}). Your progress was not changed.`;
      status.classList.add('ws-bad');
      return;
    }
    const parsed = progress.parseImport(text);
    if (!parsed.ok) { status.textContent = `${parsed.message} Your progress was not changed.`; status.classList.add('ws-bad'); return; }
    const { saved, failed } = progress.applyImport(parsed.worksheets);
    const parts = [];
    if (saved.length) parts.push(`Imported the progress of ${saved.length} worksheet${saved.length === 1 ? '' : 's'}: ${saved.join(', ')}.`);
    for (const f of failed) parts.push(f.message);
    parts.push(...parsed.warnings);
    status.classList.toggle('ws-bad', failed.length > 0);
    status.textContent = parts.join(' ');
    onDone([...saved, ...failed.map((f) => f.id)], status.textContent, { saved, failed });
  });
  return { button, input, status };
}
