// interpret.js — the "Two readings" figure (CS184 lecture 4, "Two interpretations of a transform"): one
// product of factors M = F1 F2 … Fn played step by step in its two readings, side by side.
//   Transform the object (right to left, fixed axes): after k steps the object is mapped by the last k
//     factors, Fn−k+1 ⋯ Fn; the world's axes stay where they are.
//   Transform the frame (left to right, moving axes): after k steps the frame is F1 ⋯ Fk — its columns
//     are the moved axes and origin — and the object keeps its coordinates in it.
// After all n factors both show M·p. Every matrix comes from the core; the factors are the lecture's.
//
// Deep link / mount params (URLSearchParams):
//   #fig=interpret&seq=lecture|second|inverse   the sequence (default lecture: T(−1,−1) S(0.5) R(45) T(1,1))
//   at=k                                         factors applied (0..n, default 0)
//   reading=object|frame&blind=1                 (worksheet steps) one reading only, not named, no controls
// mount(container, { core, params }) -> { unmount(), setStep(k), step() }
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoints, mapPoint } from './plot.js';
import { evalTransform, compose, classify } from './core.js';
import { formatPoint } from './display.js';

// The sequences: the lecture's line, the lecture's second line, and the inverse of the first as a product.
// `text` is the expression as the core reads it; `show` the same with typographic minus signs.
export const SEQUENCES = Object.freeze({
  lecture: { name: 'M', text: ['T(-1,-1)', 'S(0.5)', 'R(45)', 'T(1,1)'], title: 'the lecture’s M' },
  second: { name: 'N', text: ['T(1,1)', 'S(2)', 'R(-45)', 'T(-1,-1)'], title: 'the lecture’s second line N' },
  inverse: { name: 'M⁻¹', text: ['T(-1,-1)', 'R(-45)', 'S(2)', 'T(1,1)'], title: 'M⁻¹, M’s factors undone in reverse order' },
});
// M's factors as steps done in the order written (T(−1,−1) first): the product with that order
const WRITTEN_ORDER = 'T(1,1) R(45) S(0.5) T(-1,-1)';
const show = (t) => t.replace(/-/g, '−');
const HUE = { object: '#2457c5', frame: '#c2410c', blind: '#2457c5' };

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}


export function mount(container, { core, params = new URLSearchParams() } = {}) {
  const problems = [];
  let seqKey = params.get('seq') || 'lecture';
  if (!Object.prototype.hasOwnProperty.call(SEQUENCES, seqKey)) {
    problems.push(`The link's seq=${String(seqKey).slice(0, 40)} is not a sequence of this figure (it knows ${Object.keys(SEQUENCES).join(', ')}); the lecture's is shown.`);
    seqKey = 'lecture';
  }
  const blindReading = params.get('blind') === '1' ? params.get('reading') : null;
  const blind = blindReading === 'object' || blindReading === 'frame';
  if (params.get('blind') === '1' && !blind) problems.push('blind=1 needs reading=object or reading=frame; both readings are shown.');
  let k = 0;
  const atText = params.get('at');

  const root = el('section', `figure figure-interpret${blind ? ' interpret-blind' : ''}`);
  root.setAttribute('aria-labelledby', 'interpret-title');
  root.innerHTML = blind ? `
    <h1 id="interpret-title" class="interpret-blind-title">The transform after <span class="interpret-k"></span></h1>
    <p class="interpret-product"></p>
    <div class="interpret-panels interpret-panels-one"></div>
    <p class="caption">Grey: the world's axes and grid. Dashed: the letter F where it started.</p>` : `
    <header class="figure-head">
      <h1 id="interpret-title">Two readings of one transform</h1>
      <p class="lead">A product M = F₁ F₂ ⋯ Fₙ (column vectors, p′ = M·p) can be read two ways. <strong>Transform the
        object</strong>: right to left, each factor moves the object on the world's fixed axes. <strong>Transform the
        frame</strong>: left to right, each factor moves the frame's axes — in the frame's own, already moved
        axes — and the object keeps its coordinates in that frame. Both end in the same picture, M·p.</p>
    </header>
    <div class="interpret-controls">
      <label class="interpret-seq-label">Sequence <select class="interpret-seq"></select></label>
      <div class="interpret-steps" role="group" aria-label="Steps">
        <button type="button" class="interpret-first">◀◀ Start</button>
        <button type="button" class="interpret-back">◀ Back</button>
        <input type="range" class="interpret-slider" min="0" max="4" step="1" value="0" aria-label="Factors applied">
        <button type="button" class="interpret-next">Next ▶</button>
        <button type="button" class="interpret-last">End ▶▶</button>
      </div>
      <p class="interpret-status" aria-live="polite"></p>
      <p class="interpret-problems" role="status" hidden></p>
    </div>
    <div class="interpret-panels"></div>
    <div class="interpret-relations"></div>
    <p class="deeplink-row"><a class="deeplink" href="#fig=interpret">Link to this figure</a></p>`;
  container.appendChild(root);
  const $ = (s) => root.querySelector(s);

  const readings = blind ? [blindReading] : ['object', 'frame'];
  const panels = readings.map((reading) => {
    const fig = el('figure', `panel interpret-panel interpret-${blind ? 'only' : reading}`);
    const cap = el('figcaption');
    if (!blind) {
      cap.append(el('h2', 'panel-title', reading === 'object' ? 'Transform the object: right to left, fixed axes'
        : 'Transform the frame: left to right, moving axes'));
    }
    const chips = el('p', 'interpret-chips');
    const math = el('div', 'interpret-math');
    const note = el('p', 'interpret-note');
    if (!blind) cap.append(chips, math, note);
    fig.append(cap);
    const slot = el('div', 'plot-slot');
    fig.append(slot);
    $('.interpret-panels').append(fig);
    return { reading, fig, chips, math, note, plot: createPlot(slot, core, { label: '', className: 'plot-interpret' }) };
  });

  let seq, factors, n, view;
  function load(key) {
    seqKey = key;
    seq = SEQUENCES[key];
    factors = seq.text.map((t) => evalTransform(core, t).matrix);
    n = factors.length;
    // one view for every step of both readings (the picture does not jump while stepping)
    const pts = [];
    for (let j = 0; j <= n; j++) {
      pts.push(...mapPoints(core, partial('object', j), UNIT_SQUARE));
      const Q = partial('frame', j);
      pts.push(...mapPoints(core, Q, [0, 0, 1, 0, 0, 1, 1, 1]));
    }
    view = fitBounds(pts, { pad: 0.14, minSize: 3 });
  }
  // the partial product after j steps of a reading: the last j factors (object), the first j (frame)
  function partial(reading, j) {
    const list = reading === 'object' ? factors.slice(n - j) : factors.slice(0, j);
    let P = IDENTITY.slice();
    for (const f of list) P = compose(core, f, P).matrix;   // P·f: each next factor on the right
    return P;
  }
  const names = (reading, j) => (reading === 'object' ? seq.text.slice(n - j) : seq.text.slice(0, j));

  function draw(panel) {
    const { reading } = panel;
    const P = partial(reading, k);
    const hue = blind ? HUE.blind : HUE[reading];
    const used = names(reading, k);
    const word = (j) => (j === 1 ? '1 factor' : `${j} factors`);
    if (!blind) {
      panel.chips.replaceChildren();
      const order = reading === 'object' ? 'applied right to left' : 'applied left to right';
      panel.chips.append(document.createTextNode(`${seq.name} = `));
      seq.text.forEach((t, i) => {
        const on = reading === 'object' ? i >= n - k : i < k;
        const next = reading === 'object' ? i === n - k - 1 : i === k;
        const c = el('span', `interpret-chip${on ? ' is-on' : ''}${next ? ' is-next' : ''}`, show(t));
        c.style.setProperty('--hue', hue);
        if (next) c.title = 'the next factor';
        panel.chips.append(c, document.createTextNode(' '));
      });
      panel.chips.append(el('span', 'interpret-order', `(${order})`));
      const label = used.length ? used.map(show).join(' ') : 'I';
      panel.math.innerHTML = matrixToMathML(P);
      panel.math.dataset.matrix = P.join(',');
      panel.math.setAttribute('aria-label', `${reading === 'object' ? 'P' : 'F'} = ${label}`);
      panel.math.prepend(el('span', 'interpret-partial', `${reading === 'object' ? 'P' : 'F'} = ${label} =`));
      const corner = mapPoint(core, P, 1, 1);
      if (reading === 'object') {
        panel.note.textContent = k === 0 ? 'Nothing applied yet: the letter F in the unit square, on the world\'s axes.'
          : `The letter moved by ${used.slice().reverse().map(show).join(', then ')}; its corner (1, 1) is at ${formatPoint(corner)}.`;
      } else {
        const o = mapPoint(core, P, 0, 0);
        panel.note.textContent = `The frame's origin o = ${formatPoint(o)}, axes u = (${fmtCol(P, 0)}), v = (${fmtCol(P, 1)}): `
          + `the letter's corner, (1, 1) in the frame, is at ${formatPoint(corner)} in the world.`;
      }
      panel.fig.dataset.corner = `${corner.x},${corner.y}`;
    }
    panel.plot.canvas.setAttribute('aria-label', blind
      ? `The letter F after ${word(k)} of ${n}, with the world's axes${reading === 'frame' ? ' and a second, moved pair of axes carrying the letter' : ''}.`
      : reading === 'object' ? `The letter F moved by the last ${word(k)} of ${seq.name}, on the world's fixed axes.`
        : `The frame moved by the first ${word(k)} of ${seq.name}, with the letter F fixed in it.`);
    panel.plot.draw((p) => {
      p.setBackground('#ffffff');
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addAxes('#3b4350', 1.25);
      addLetterSquare(p, IDENTITY, { fill: '', stroke: '#5c6675', width: 1.5, dashed: true, letter: '' });
      const labels = [];
      if (reading === 'frame') {
        p.addGrid(P, 12, 1, `${hue}33`, 1);
        const o = mapPoint(core, P, 0, 0), u = mapPoint(core, P, 1, 0), v = mapPoint(core, P, 0, 1);
        p.addArrow(o.x, o.y, u.x, u.y, hue, 2.5);
        p.addArrow(o.x, o.y, v.x, v.y, hue, 2.5);
        p.addPoint(o.x, o.y, hue, 4);
        if (!blind) labels.push({ x: u.x, y: u.y, text: 'u', color: hue, anchor: 'e' }, { x: v.x, y: v.y, text: 'v', color: hue, anchor: 'n' });
      }
      addLetterSquare(p, P, { fill: `${hue}30`, stroke: hue, width: 2, dashed: false, letter: `${hue}cc` });
      return labels;
    }, { view, fit: true, avoid: [mapPoints(core, P, UNIT_SQUARE).flat()] });
  }
  const fmtCol = (P, c) => `${formatPoint({ x: P[c], y: P[3 + c] }).slice(1, -1)}`;

  function relations() {
    const box = $('.interpret-relations');
    if (!box) return;
    box.replaceChildren();
    const M = evalTransform(core, SEQUENCES.lecture.text.join(' ')).matrix;
    const N = evalTransform(core, SEQUENCES.second.text.join(' ')).matrix;
    const Minv = evalTransform(core, SEQUENCES.inverse.text.join(' ')).matrix;
    const W = evalTransform(core, WRITTEN_ORDER).matrix;
    const isI = (A) => classify(core, A).kind === 'identity';
    const line = (text, A, cls) => {
      const p = el('p', `interpret-rel ${cls}`);
      p.append(document.createTextNode(text));
      const span = el('span', 'interpret-rel-math');
      span.innerHTML = matrixToMathML(A, { label: '', display: 'inline' });
      p.append(span);
      p.dataset.identity = String(isI(A));
      box.append(p);
    };
    box.append(el('h2', 'interpret-rel-title', 'The inverse'));
    const says = (A) => (isI(A) ? '= I' : '≠ I');
    const MinvM = compose(core, M, Minv).matrix, NM = compose(core, M, N).matrix, NW = compose(core, W, N).matrix;
    line(`M⁻¹ undoes M's factors in reverse order: M⁻¹ = ${show(SEQUENCES.inverse.text.join(' '))}, and M⁻¹·M ${says(MinvM)}: M⁻¹·M = `, MinvM, 'rel-minv');
    line(`The lecture's second line N = ${show(SEQUENCES.second.text.join(' '))} undoes each factor of M in the same order. As a product it is not M⁻¹: N·M ${says(NM)}, N·M = `, NM, 'rel-nm');
    line(`N undoes M's factors done as steps in the order they are written (T(−1,−1) first), which is the product W = ${show(WRITTEN_ORDER)}: N·W ${says(NW)}, N·W = `, NW, 'rel-nw');
    box.append(el('p', 'interpret-rel-note', 'So the lecture\'s two lines pair up as: the object moved by T(−1,−1), then S(0.5), R(45), T(1,1) on fixed axes (the written order) — and the frame moved by N read left to right while the object stays where it is in the world: at every step that frame is the inverse of the object\'s motion so far, so the object\'s coordinates in the moved frame are the moved object\'s coordinates.'));
  }

  const slider = $('.interpret-slider');
  const status = $('.interpret-status');
  const link = $('.deeplink');
  function render() {
    for (const panel of panels) draw(panel);
    const word = (j) => (j === 1 ? '1 factor' : `${j} factors`);
    if (blind) {
      $('.interpret-k').textContent = `${word(k)} of ${n}`;
      $('.interpret-product').textContent = `${seq.name} = ${show(seq.text.join(' '))}`;
      return;
    }
    slider.max = String(n);
    slider.value = String(k);
    slider.setAttribute('aria-valuetext', `${word(k)} of ${n} applied`);
    $('.interpret-back').disabled = k === 0;
    $('.interpret-first').disabled = k === 0;
    $('.interpret-next').disabled = k === n;
    $('.interpret-last').disabled = k === n;
    status.textContent = k === n
      ? `All ${n} factors applied: both readings show ${seq.name}·p, the same picture.`
      : `Step ${k} of ${n}: the object reading has applied ${k === 0 ? 'nothing' : seq.text.slice(n - k).map(show).join(' ')}, the frame reading ${k === 0 ? 'nothing' : seq.text.slice(0, k).map(show).join(' ')}.`;
    root.dataset.step = String(k);
    link.href = `#fig=interpret&seq=${seqKey}&at=${k}`;
  }
  function setStep(j) { k = Math.max(0, Math.min(n, j)); render(); }

  load(seqKey);
  if (atText !== null) {
    const j = /^\d{1,2}$/.test(atText) ? Number(atText) : NaN;
    if (Number.isInteger(j) && j <= n) k = j;
    else problems.push(`The link's at=${String(atText).slice(0, 40)} is not a step from 0 to ${n}; step 0 is shown.`);
  }
  if (!blind) {
    const select = $('.interpret-seq');
    for (const [key, s] of Object.entries(SEQUENCES)) {
      const o = el('option', '', `${s.name} = ${show(s.text.join(' '))} (${s.title})`);
      o.value = key;
      select.append(o);
    }
    select.value = seqKey;
    select.addEventListener('change', () => { load(select.value); setStep(0); });
    slider.addEventListener('input', () => setStep(Number(slider.value)));
    $('.interpret-first').addEventListener('click', () => setStep(0));
    $('.interpret-back').addEventListener('click', () => setStep(k - 1));
    $('.interpret-next').addEventListener('click', () => setStep(k + 1));
    $('.interpret-last').addEventListener('click', () => setStep(n));
    if (problems.length) { $('.interpret-problems').textContent = problems.join(' '); $('.interpret-problems').hidden = false; }
    relations();
  }
  render();
  return {
    setStep, step: () => k,
    unmount() { panels.forEach((p) => p.plot.destroy()); root.remove(); },
  };
}
