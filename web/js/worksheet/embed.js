// embed.js — talking to the page that embeds the lab in an iframe (?embed=1), and the embed code.
//
// Messages posted to window.parent (targetOrigin '*': the lab is static and sends nothing secret,
// and it cannot know which course site embeds it; a parent should check event.source / origin):
//   { type: "transformlab:resize",   height }                         the height of the page's content in
//                                                                      CSS px (not of the viewport, so it
//                                                                      goes down as well as up), on load
//                                                                      and whenever it changes
//   { type: "transformlab:progress", worksheet, step, correct, attempts }   after every Check
//       worksheet: id ("composition"); step: 1-based step number; correct: boolean;
//       attempts: checks so far on that step (this variant) that counted (answers the core refused
//       or could not read are not attempts and post nothing)
// The URL's query: embed=1 (no site chrome), student=1 with it (no Import progress, Reset progress or
// Copy embed code: the buttons an instructor needs and a student does not).
// Also: embedSnippet(url, title, { student }) — the <iframe> code; embedCodeBox() — the box that the
// "Copy embed code" buttons of worksheets and figures open; newTabLinks() — "Link to this figure" inside
// an embed or a worksheet step opens the full lab in a new tab instead of leaving the page.
import { h, vh } from './dom.js';

const inFrame = (() => { try { return window.parent && window.parent !== window; } catch (e) { return true; } })();

function post(msg) {
  if (!inFrame) return false;
  try { window.parent.postMessage(msg, '*'); return true; } catch (e) { return false; }
}

let observer = null;
let lastHeight = -1;

// The height the parent should give the iframe so that nothing scrolls inside it: the height of the
// body's content box. Not scrollHeight: a document's scrollHeight is at least its viewport's height,
// which in an iframe is the iframe's own height, so the page could never report itself shorter.
export function pageHeight() {
  const b = document.body;
  if (!b) return 0;
  const cs = getComputedStyle(b);
  return Math.ceil(b.getBoundingClientRect().height + parseFloat(cs.marginTop || 0) + parseFloat(cs.marginBottom || 0));
}

function sendResize(force = false) {
  const h = pageHeight();
  if (!force && h === lastHeight) return;
  lastHeight = h;
  post({ type: 'transformlab:resize', height: h });
}

// Start posting resize messages (idempotent). Called by app.js in embed mode for every view.
export function startResizeMessages() {
  if (observer || !inFrame) return;
  observer = new ResizeObserver(() => sendResize());
  observer.observe(document.documentElement);
  if (document.body) observer.observe(document.body);
  window.addEventListener('load', () => sendResize(true));
  sendResize(true);
}

// Post one resize now (e.g. after a view was mounted).
export function notifyResize() { if (inFrame) sendResize(true); }

// Post a progress message after a Check. `step` is 1-based.
export function postProgress({ worksheet, step, correct, attempts }) {
  return post({ type: 'transformlab:progress', worksheet, step, correct: !!correct, attempts });
}

// The URL of the current page in embed mode: ?embed=1 (and student=1 when asked) added, hash kept.
export function embedUrl(href = location.href, { student = false } = {}) {
  const u = new URL(href);
  u.searchParams.set('embed', '1');
  if (student) u.searchParams.set('student', '1'); else u.searchParams.delete('student');
  return u.toString();
}

// The same page in the full lab (site menu and all): for links that leave an embed.
export function fullUrl(href = location.href) {
  const u = new URL(href);
  u.searchParams.delete('embed');
  u.searchParams.delete('student');
  return u.toString();
}

const escAttr = (s) => String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

export function embedSnippet(href = location.href, title = 'transformlab', { height = 720, student = false } = {}) {
  return `<iframe src="${escAttr(embedUrl(href, { student }))}" title="${escAttr(title)}" width="100%" height="${height}" ` +
    `style="border:0" loading="lazy"></iframe>`;
}

// Fill `box` with the embed code of `href()` (read each time: a figure's link follows its inputs), try
// to copy it, and show whether that worked. studentOption: offer "hide the instructor's buttons"
// (on by default: the code is usually pasted for students).
export async function embedCodeBox(box, { title, href = () => location.href, studentOption = false, idPrefix = 'embed' }) {
  const areaId = `${idPrefix}-code`;
  const area = h('textarea', { id: areaId, readonly: true, rows: '3', class: 'ws-embed-code' });
  const status = h('p', { role: 'status', class: 'ws-tool-status' });
  let student = studentOption;
  const fill = () => { area.value = embedSnippet(href(), title, { student }); };
  fill();
  const parts = [h('label', { for: areaId, text: 'Embed code (paste it into your course page)' }), area];
  if (studentOption) {
    const boxId = `${idPrefix}-student`;
    const cb = h('input', { type: 'checkbox', id: boxId, checked: true });
    cb.addEventListener('change', () => { student = cb.checked; fill(); copy(); });
    parts.push(h('p', { class: 'ws-embed-option' }, cb, ' ',
      h('label', { for: boxId, text: 'For students: hide Import progress, Reset progress and Copy embed code (adds student=1)' })));
  }
  parts.push(status);
  box.replaceChildren(...parts);
  box.hidden = false;
  area.focus();
  area.select();
  async function copy() {
    let copied = false;
    try {
      if (navigator.clipboard && window.isSecureContext) { await navigator.clipboard.writeText(area.value); copied = true; }
    } catch (e) { copied = false; }
    status.textContent = copied ? 'Copied to the clipboard.' : 'Selected: press Ctrl+C (⌘C) to copy it.';
  }
  await copy();
  return area.value;
}

// "Link to this figure" (a.deeplink, a hash link that would replace the page it is on) inside an embed or
// a worksheet step: opens the full lab at that figure in a new tab. Idempotent.
export function newTabLinks(root) {
  for (const a of root.querySelectorAll('a.deeplink')) {
    if (a.dataset.newTab) continue;
    a.dataset.newTab = '1';
    a.target = '_blank';
    a.rel = 'noopener';
    a.append(vh(' (opens in a new tab)'));
    a.addEventListener('click', (e) => {
      if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey) return;
      e.preventDefault();
      window.open(fullUrl(a.href), '_blank', 'noopener');
    });
  }
}

export const isEmbedded = inFrame;
