// embed.js — talking to the page that embeds the lab in an iframe (?embed=1).
//
// Messages posted to window.parent (targetOrigin '*': the lab is static and sends nothing secret,
// and it cannot know which course site embeds it; a parent should check event.source / origin):
//   { type: "transformlab:resize",   height }                         whole-page height in CSS px,
//                                                                      on load and whenever it changes
//   { type: "transformlab:progress", worksheet, step, correct, attempts }   after every Check
//       worksheet: id ("composition"); step: 1-based step number; correct: boolean;
//       attempts: checks so far on that step (this variant) that counted (answers the core refused
//       or could not read are not attempts and post nothing)
// Also: embedSnippet(url) — the <iframe> code offered by the "Copy embed code" button.

const inFrame = (() => { try { return window.parent && window.parent !== window; } catch (e) { return true; } })();

function post(msg) {
  if (!inFrame) return false;
  try { window.parent.postMessage(msg, '*'); return true; } catch (e) { return false; }
}

let observer = null;
let lastHeight = -1;

// The height the parent should give the iframe so that nothing scrolls inside it.
function pageHeight() {
  const d = document.documentElement;
  const b = document.body;
  return Math.ceil(Math.max(d.scrollHeight, b ? b.scrollHeight : 0, d.getBoundingClientRect().height));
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

// The iframe snippet for the current page in embed mode: ?embed=1 added to the URL, hash kept.
export function embedUrl(href = location.href) {
  const u = new URL(href);
  u.searchParams.set('embed', '1');
  return u.toString();
}

const escAttr = (s) => String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

export function embedSnippet(href = location.href, title = 'transformlab', height = 720) {
  return `<iframe src="${escAttr(embedUrl(href))}" title="${escAttr(title)}" width="100%" height="${height}" ` +
    `style="border:0" loading="lazy"></iframe>`;
}

export const isEmbedded = inFrame;
