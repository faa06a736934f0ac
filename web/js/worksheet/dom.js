// dom.js — the small DOM and data helpers every worksheet module shares.
//
// Section index
//   1. h(): a tiny element builder (no innerHTML for user data); vh(): text for screen readers only
//   2. Core answers: parseJson (never throws), coreError (the first error message of an answer)
//   3. Text segments from the core ([{text}, {matrix, label, mathml}, {point}, {code}]) into the page
//   4. fetchText, demoteHeadings (a figure's headings inside a step)
import { matrixToMathML, pointToMathML } from '../mathml.js';

// ---- 1. Elements ------------------------------------------------------------------------------------
// h('div', {class: 'x', text: 'hi'}, child…)
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = v;
    else if (k === 'text') el.textContent = v;
    else if (k === 'html') el.innerHTML = v;
    else if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (k in el && typeof v !== 'string') el[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

// A visually hidden text for screen readers.
export const vh = (text) => h('span', { class: 'visually-hidden', text });

export const isInt = (s) => /^\d+$/.test(s);

// ---- 2. Core answers ----------------------------------------------------------------------------------
export function parseJson(text) {
  try { return JSON.parse(text); } catch (e) { return { ok: false, error: `the core answered something that is not JSON (${e.message})` }; }
}

// The first error message of a core answer.
export function coreError(res) {
  if (!res) return 'no answer from the core';
  if (res.error) return res.error;
  if (Array.isArray(res.errors) && res.errors.length) {
    return res.errors.map((e) => (e.line ? `line ${e.line}: ${e.message}` : e.message)).join('; ');
  }
  return 'the core could not read this worksheet';
}

// ---- 3. Text segments ------------------------------------------------------------------------------------
// Render core text segments into `el` (inline flow); a string is one text segment.
export function renderSegments(el, segments, { printable = false } = {}) {
  if (typeof segments === 'string') segments = [{ text: segments }];
  for (const seg of segments || []) {
    if (!seg || typeof seg !== 'object') continue;
    if (seg.matrix || seg.mathml) {
      const span = h('span', { class: 'ws-math' });
      span.innerHTML = seg.mathml || matrixToMathML(seg.matrix, { label: seg.label || '', display: 'inline' });
      el.append(span);
    } else if (seg.point) {
      const span = h('span', { class: 'ws-math' });
      span.innerHTML = pointToMathML(seg.point, { label: seg.label || '' });
      el.append(span);
    } else if (seg.code || seg.expr) {  // {"text": "T(3,1) S(2,2)", "code": true}
      el.append(h('code', { text: typeof seg.code === 'string' ? seg.code : seg.text !== undefined ? seg.text : seg.expr }));
    } else if (seg.text !== undefined) {
      const parts = String(seg.text).split('\n');
      parts.forEach((p, i) => { if (i) el.append(h('br')); el.append(document.createTextNode(p)); });
    }
  }
  if (printable) el.classList.add('ws-printable');
  return el;
}

// Plain text of segments (for messages, titles and the embed snippet).
export function segmentsText(segments) {
  if (typeof segments === 'string') return segments;
  return (segments || []).map((s) => (s.text !== undefined ? s.text : s.label || '')).join('');
}

// ---- 4. Fetching, headings ---------------------------------------------------------------------------------
export async function fetchText(url) {
  const res = await fetch(url, { cache: 'no-cache' });
  if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
  return res.text();
}

// A figure written as a page of its own starts with <h1>; inside a step (an <h2>) its headings are
// announced two levels down (aria-level; the elements stay, figures keep references to them) so that
// the page keeps one h1 and a sensible outline.
export function demoteHeadings(el) {
  for (const hd of el.querySelectorAll('h1, h2, h3, h4')) {
    hd.setAttribute('aria-level', String(Math.min(6, Number(hd.tagName[1]) + 2)));
    hd.classList.add('ws-demoted');
  }
}
