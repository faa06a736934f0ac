// print.js — the paper version of a worksheet, for pair work (shown only by @media print).
//
//   buildPrintView(section, ws, { renderSegments, images })   every step: prompt, "try this" list, figure slot,
//        and the empty answer space of its kind (an empty n×n grid, a point's brackets, ruled lines, boxes)
//   fillPrintFigure(section, stepIndex, [dataURL…])              put static pictures into a step's figure slot
//   missingPrintFigure(section, stepIndex)                        a plain note where a figure could not be drawn
//   capturePrintFigures(ws, core, figures, cache, onImages)       mount each step's figure off-screen, let it
//        draw, copy its canvases with toDataURL (preserveDrawingBuffer is on), unmount; cached per step
// The screen never shows this section (worksheet.css); the print stylesheet hides everything else.

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// An empty n×n matrix in brackets to write into.
function emptyGrid(n) {
  const wrap = el('div', 'wsp-grid-wrap');
  const table = el('table', 'wsp-grid');
  table.setAttribute('aria-label', `empty ${n} by ${n} matrix to fill in`);
  for (let r = 0; r < n; r++) {
    const tr = el('tr');
    for (let c = 0; c < n; c++) tr.append(el('td'));
    table.append(tr);
  }
  wrap.append(table);
  return wrap;
}

function lines(k) {
  const d = el('div', 'wsp-lines');
  for (let i = 0; i < k; i++) d.append(el('div', 'wsp-line'));
  return d;
}

export function buildPrintView(section, ws, { renderSegments, images = new Map() } = {}) {
  section.replaceChildren();
  const head = el('header', 'wsp-head');
  head.append(el('h1', 'wsp-title', ws.title));
  const meta = el('p', 'wsp-meta', `${ws.section ? `Follows ${ws.section}. ` : ''}Variant ${ws.variant || 1}${(ws.variant || 1) === 1 && ws.lecture_numbers ? ' (the lecture’s numbers)' : ''}.`);
  head.append(meta);
  const names = el('p', 'wsp-names', 'Names: ______________________________   ______________________________');
  head.append(names);
  head.append(el('p', 'wsp-instructions', 'Work in pairs. Show your work. If you finish early, solve the problem using a different technique.'));
  section.append(head);
  if (ws.intro && ws.intro.length) section.append(renderSegments(el('div', 'wsp-intro'), ws.intro));
  ws.steps.forEach((st, i) => {
    const art = el('article', 'wsp-step');
    art.dataset.step = String(i);
    art.append(el('h2', 'wsp-step-title', `${i + 1}. ${st.title || ''}`));
    art.append(renderSegments(el('div', 'wsp-prompt'), st.prompt || st.prompt_text || ''));
    if (st.figure && st.figure.figure) {
      const slot = el('div', 'wsp-figure');
      slot.dataset.figure = st.figure.figure;
      const imgs = images.get(i);
      if (imgs) fill(slot, imgs);
      else slot.append(el('p', 'wsp-figure-note', `(Figure: ${st.figure.figure} — use “Print for pair work” to include it as a picture.)`));
      art.append(slot);
    }
    if (Array.isArray(st.tries) && st.tries.length) {
      const ul = el('ul', 'wsp-tries');
      for (const t of st.tries) ul.append(renderSegments(el('li'), typeof t === 'string' ? [{ text: t }] : t));
      art.append(ul);
    }
    art.append(answerSpace(st, renderSegments));
    section.append(art);
  });
}

function answerSpace(st, renderSegments) {
  const box = el('div', 'wsp-answer');
  switch (st.kind) {
    case 'matrix': case 'manipulate': {
      box.append(el('p', 'wsp-label', 'Your matrix:'), emptyGrid(st.size || 3));
      if (Array.isArray(st.accept) && st.accept.includes('expression')) box.append(el('p', 'wsp-label', 'As a product of primitives:'), lines(1));
      box.append(el('p', 'wsp-label', 'Your work:'), lines(3));
      break;
    }
    case 'expression':
      box.append(el('p', 'wsp-label', 'Your expression:'), lines(1), el('p', 'wsp-label', 'Its matrix:'), emptyGrid(st.size || 3));
      break;
    case 'point': {
      const n = (st.dims || 2) + (st.homogeneous && !st.dims ? 1 : 0);
      const p = el('p', 'wsp-point', `(${Array(Math.max(2, n)).fill('  ________ ').join(',')})`);
      box.append(el('p', 'wsp-label', 'The image point:'), p, el('p', 'wsp-label', 'Your work:'), lines(2));
      break;
    }
    case 'choice': {
      const ul = el('ul', 'wsp-options');
      for (const o of st.options || []) {
        const li = el('li');
        li.append(el('span', 'wsp-box', '☐ '));
        renderSegments(li, o.label || o.label_text || o.id);
        ul.append(li);
      }
      box.append(el('p', 'wsp-label', st.multiple ? 'Tick every answer that is right:' : 'Tick one:'), ul, el('p', 'wsp-label', 'Why?'), lines(2));
      break;
    }
    case 'quaternion':
      box.append(el('p', 'wsp-label', 'Your quaternion, scalar first:'), el('p', 'wsp-point', 'w = ______ ,  x = ______ ,  y = ______ ,  z = ______'), el('p', 'wsp-label', 'Your work:'), lines(2));
      break;
    case 'euler':
      box.append(el('p', 'wsp-label', `Your angles in degrees${st.order ? ` (order ${st.order})` : ''}:`), el('p', 'wsp-point', 'a = ______ °,  b = ______ °,  c = ______ °'), el('p', 'wsp-label', 'Your work:'), lines(2));
      break;
    case 'axis_angle':
      box.append(el('p', 'wsp-label', 'Your axis and angle:'), el('p', 'wsp-point', 'k = (  ______ ,  ______ ,  ______ ),  θ = ______ °'), el('p', 'wsp-label', 'Your work:'), lines(2));
      break;
    case 'number':
      box.append(el('p', 'wsp-label', 'Your answer:'), lines(1), el('p', 'wsp-label', 'Your work:'), lines(2));
      break;
    case 'ifs': {
      box.append(el('p', 'wsp-label', `Your maps (${st.min_maps || 1}${st.max_maps && st.max_maps !== st.min_maps ? `–${st.max_maps}` : ''}):`), lines(Math.max(3, st.min_maps || 3)));
      break;
    }
    default:
      box.append(el('p', 'wsp-label', 'What did you see?'), lines(3));
  }
  return box;
}

function fill(slot, imgs) {
  slot.replaceChildren();
  imgs.forEach((src, k) => {
    const img = el('img', 'wsp-figure-img');
    img.src = src;
    img.alt = `figure of this step${imgs.length > 1 ? ` (part ${k + 1})` : ''}`;
    slot.append(img);
  });
}

// A figure that could not be made into a picture: a plain note instead (the figure is on the screen page).
export function missingPrintFigure(section, stepIndex) {
  const slot = section.querySelector(`.wsp-step[data-step="${stepIndex}"] .wsp-figure`);
  if (!slot) return;
  slot.replaceChildren(el('p', 'wsp-figure-note', '(This step has a figure on the worksheet’s page; it is not printed here. Sketch the situation the prompt describes.)'));
}

export function fillPrintFigure(section, stepIndex, imgs) {
  const slot = section.querySelector(`.wsp-step[data-step="${stepIndex}"] .wsp-figure`);
  if (slot && imgs && imgs.length) fill(slot, imgs);
}

const frames = (n) => new Promise((resolve) => {
  const tick = (k) => (k <= 0 ? resolve() : requestAnimationFrame(() => tick(k - 1)));
  tick(n);
});

// Mount every step's figure (not yet cached) in an off-screen box the size of the print column,
// copy its canvases, unmount. One at a time, so only one extra WebGL context lives at once.
// `options(i)` adds to step i's mount options (a 3D sheet: the 3D module, the step and its wsFigure3d numbers);
// a figure with snapshot() (the WebGL step figures) draws and copies itself; one that cannot be drawn leaves a
// plain note in its slot (`onMissing(i)`), never an error.
export async function capturePrintFigures(ws, core, figures, cache, onImages, { options = () => ({}), onMissing = () => {} } = {}) {
  const host = el('div', 'wsp-offscreen');
  host.setAttribute('aria-hidden', 'true');
  document.body.append(host);
  try {
    for (let i = 0; i < ws.steps.length; i++) {
      const fig = ws.steps[i].figure;
      if (!fig || !fig.figure || cache.has(i) || !figures[fig.figure]) continue;
      const box = el('div', 'wsp-offscreen-figure');
      host.append(box);
      let handle = null;
      try {
        const mod = await import(figures[fig.figure]);
        const params = new URLSearchParams();
        params.set('fig', fig.figure);
        for (const [k, v] of Object.entries(fig)) if (k !== 'figure') params.set(k, typeof v === 'object' ? JSON.stringify(v) : String(v));
        handle = await mod.mount(box, Object.assign({ core, params, embed: true, worksheet: true, print: true }, options(i)));
        await frames(3);
        const imgs = handle && handle.snapshot ? handle.snapshot() : [];
        if (!(handle && handle.snapshot)) {
          for (const c of box.querySelectorAll('canvas')) {
            try { if (c.width && c.height) imgs.push(c.toDataURL('image/png')); } catch (e) { /* skip */ }
          }
        }
        if (imgs.length) { cache.set(i, imgs); onImages(i, imgs); } else onMissing(i);
      } catch (e) {
        console.warn(`print: figure of step ${i + 1} could not be drawn`, e);
        onMissing(i);
      } finally {
        if (handle && handle.unmount) { try { handle.unmount(); } catch (e) { /* ignore */ } }
        box.remove();
      }
    }
  } finally {
    host.remove();
  }
}
