// classify.js — the "Classify" figure: which class a 3x3 falls into (identity ⊂ rigid ⊂ similarity ⊂
// affine ⊂ projective, with linear beside: the maps that keep the origin fixed), what it preserves, its
// decomposition, and the plane, a square and a circle deformed by it.
//
// Deep link / mount params (URLSearchParams):
//   #fig=classify&m=R(30) S(2)       the expression for M (default R(30) S(2,1))
//   decomp=svd|polar|eigen            open the decompositions figure (decompose-figure.js) in that mode
// mount(container, { core, params }) -> { unmount(), editor }
import { createMatrixEditor, addPresetButtons } from './matrix-editor.js';
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, LETTER_F, circlePoints, mapPoints } from './plot.js';
import { evalTransform, classify } from './core.js';

const DEFAULT_M = 'R(30) S(2,1)';
const PRESETS = [
  ['I', 'identity'], ['T(2,1) R(30)', 'rigid'], ['Rey', 'reflection'], ['T(1,0) R(45) S(1.5)', 'similarity'],
  ['H(0.5,0)', 'linear (shear)'], ['T(1,1) S(2,1)', 'affine'], ['[1 0 0; 0 1 0; 0.5 0 1]', 'projective'], ['S(0,1)', 'singular'],
];
// Properties listed in the readout, in this order; each is ✓ when the core says it is preserved.
const PROPERTIES = ['lengths', 'angles', 'ratios of lengths', 'areas', 'parallel lines', 'ratios along a line',
  'straight lines', 'orientation', 'the origin'];
const BLUE = '#2457c5';

// The nested-classes picture (SVG). Regions by name; `band` is the linear maps (no translation). Drawn at
// about its own size (340 units wide, text 14 units) so its words stay >= 12 CSS px wherever the panel
// is at least 292 px wide (narrower, fitNestedText() enlarges the text); the band's label sits on a
// white chip, so its purple reads the same on every region colour.
const SVG = `
<svg class="nested" viewBox="0 0 340 330" role="img" aria-labelledby="nested-title nested-desc">
  <title id="nested-title">Classes of plane transforms</title>
  <desc id="nested-desc"></desc>
  <g data-region="projective"><rect x="4" y="4" width="332" height="322" rx="14"/><text x="14" y="22">projective · straight lines</text></g>
  <g data-region="affine"><rect x="16" y="32" width="308" height="286" rx="12"/><text x="26" y="50">affine · parallel lines</text></g>
  <g data-region="similarity"><rect x="28" y="86" width="208" height="214" rx="10"/><text x="38" y="104">similarity · angles</text></g>
  <g data-region="rigid"><rect x="40" y="114" width="184" height="156" rx="8"/><text x="50" y="132">rigid · lengths</text></g>
  <g data-region="identity"><rect x="140" y="200" width="76" height="52" rx="6"/><text x="178" y="220" text-anchor="middle">identity</text></g>
  <rect class="band" x="132" y="60" width="184" height="250" rx="10"/>
  <rect class="band-chip" rx="3"/>
  <text class="band-label" x="308" y="78" text-anchor="end">linear · origin fixed</text>
  <g class="marker-g" display="none"><circle class="marker" r="7"/><text class="marker-label" dx="11" dy="5">M</text></g>
</svg>`;
// Where the "M" marker goes: [kind][isLinear ? 1 : 0] -> x, y inside the right region.
const SPOTS = {
  identity: [[154, 238], [154, 238]],
  rigid: [[70, 200], [170, 160]],
  similarity: [[60, 285], [170, 285]],
  linear: [[270, 200], [270, 200]],
  affine: [[60, 72], [270, 200]],
  projective: [[290, 18], [290, 18]],
};
const CHAIN = ['identity', 'rigid', 'similarity', 'affine', 'projective'];
// The picture's text size in SVG units, and the least CSS px it may render at.
const NESTED_FONT = 14, NESTED_MIN_PX = 12;

export async function mount(container, { core, params = new URLSearchParams() } = {}) {
  const root = document.createElement('section');
  root.className = 'figure figure-classify';
  root.setAttribute('aria-labelledby', 'classify-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="classify-title">Classify: what does M preserve?</h1>
      <p class="lead">Each class keeps less than the one inside it: rigid motions keep lengths, similarities keep
        angles, affine maps keep parallel lines, projective maps keep only straight lines. Linear maps are the
        ones that leave the origin where it is (no translation).</p>
    </header>
    <div class="classify-layout">
      <div class="side">
        <div class="slot-m"></div>
        <div class="presets" role="group" aria-label="Example matrices"></div>
        <div class="readout"><div class="math-m"></div></div>
      </div>
      <div class="classify-main">
        <figure class="panel">
          <figcaption><h2>The plane deformed by M</h2></figcaption>
          <div class="plot-slot"></div>
          <p class="caption"><span class="swatch sw-orig"></span> unit square and circle
            <span class="swatch sw-final" style="--hue:${BLUE}"></span> their images under M · grid: the plane deformed by M</p>
        </figure>
        <div class="side">
          <section class="readout class-readout" aria-live="polite" aria-labelledby="class-heading">
            <h2 id="class-heading">Class</h2>
            <p class="class-name"></p>
            <p class="summary"></p>
            <ul class="props" aria-label="Preserved properties"></ul>
          </section>
          <figure class="panel nested-panel">
            <figcaption><h2>Where M falls</h2></figcaption>
            ${SVG}
          </figure>
          <section class="readout decomp-panel"><h2>Decomposition of the linear part</h2>
            <button type="button" class="decomp-open" aria-expanded="false">Show the decompositions step by step</button></section>
        </div>
      </div>
    </div>`;
  container.appendChild(root);
  const el = (s) => root.querySelector(s);
  let decomp = null;   // the decompositions figure, once opened

  const editor = createMatrixEditor(el('.slot-m'), {
    core, name: 'M', title: 'M', value: evalTransform(core, DEFAULT_M).matrix, onChange: update,
  });
  editor.setExpression(params.get('m') || DEFAULT_M, { silent: true });
  addPresetButtons(el('.presets'), PRESETS, editor);
  const plot = createPlot(el('.plot-slot'), core, { label: '', className: 'plot-classify' });
  const svg = el('svg.nested');
  // the band label's white chip: the text's box plus a margin (measured once the SVG is laid out)
  function fitChip() {
    const t = svg.querySelector('.band-label'), chip = svg.querySelector('.band-chip');
    let b;
    try { b = t.getBBox(); } catch (e) { return; }
    if (!b || !b.width) return;
    chip.setAttribute('x', b.x - 4); chip.setAttribute('y', b.y - 2);
    chip.setAttribute('width', b.width + 8); chip.setAttribute('height', b.height + 4);
  }
  // words at least NESTED_MIN_PX CSS px: text grows (in SVG units) when the picture is drawn smaller
  function fitNestedText() {
    const w = svg.getBoundingClientRect().width;
    if (!w) return;
    const units = Math.max(NESTED_FONT, (NESTED_MIN_PX * 340) / w);
    svg.style.setProperty('--nested-font', `${units.toFixed(2)}px`);
    fitChip();
  }
  const nestedObserver = new ResizeObserver(fitNestedText);
  nestedObserver.observe(svg);

  function highlight(c) {
    const kind = c.kind;
    root.dataset.kind = kind;
    // the class it falls in is "falls"; the classes containing it are "contains"
    const chainKind = kind === 'linear' ? 'affine' : kind;
    const at = CHAIN.indexOf(chainKind);
    svg.querySelectorAll('[data-region]').forEach((g) => {
      const i = CHAIN.indexOf(g.dataset.region);
      g.classList.toggle('falls', at >= 0 && i === at);
      g.classList.toggle('contains', at >= 0 && i > at);
      g.setAttribute('aria-current', at >= 0 && i === at ? 'true' : 'false');
    });
    svg.querySelector('.band').classList.toggle('on', !!c.isLinear && c.invertible);
    const marker = svg.querySelector('.marker-g');
    const spot = SPOTS[kind];
    marker.setAttribute('display', spot ? 'inline' : 'none');
    if (spot) {
      const [x, y] = spot[c.isLinear ? 1 : 0];
      marker.setAttribute('transform', `translate(${x} ${y})`);
    }
    svg.querySelector('desc').textContent = spot
      ? `M falls in the ${kind} class${c.isLinear && kind !== 'linear' ? ' and is also linear' : ''}.`
      : 'M is not invertible, so it is in none of these groups.';
  }

  function update() {
    const M = editor.getMatrix();
    const c = classify(core, M);
    el('.math-m').innerHTML = matrixToMathML(M, { label: 'M' });
    const name = c.kind === 'degenerate' ? 'degenerate (not invertible)' : c.kind;
    el('.class-name').textContent = `${name[0].toUpperCase()}${name.slice(1)}${c.reflection && c.invertible ? ', with a reflection (det < 0)' : ''}`;
    el('.summary').textContent = c.summary;
    const props = el('.props');
    props.replaceChildren();
    if (c.invertible) {
      for (const p of PROPERTIES) {
        const li = document.createElement('li');
        const yes = c.preserves.includes(p);
        li.className = yes ? 'yes' : 'no';
        li.textContent = p;
        li.setAttribute('aria-label', `${p}: ${yes ? 'preserved' : 'not preserved'}`);
        props.appendChild(li);
      }
      for (const p of c.preserves) {
        if (PROPERTIES.includes(p) || p === 'every point') continue;
        const li = document.createElement('li');
        li.className = 'yes';
        li.textContent = p;
        props.appendChild(li);
      }
    }
    highlight(c);

    if (decomp) decomp.update(M, c);

    const circle = circlePoints(0.5, 0.5, 0.5, 72);
    const view = fitBounds([...mapPoints(core, IDENTITY, UNIT_SQUARE), ...mapPoints(core, M, UNIT_SQUARE),
      ...mapPoints(core, M, circle)], { minSize: 3 });
    plot.canvas.setAttribute('aria-label', `The grid, a unit square and a circle deformed by M (${c.kind}).`);
    plot.draw((p) => {
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addGrid(M, 12, 1, `${BLUE}38`, 1);
      p.addAxes('#3b4350', 1.25);
      p.addPolygon(IDENTITY, UNIT_SQUARE, '#5c667518', '#5c6675', 1.5, true);
      p.addPolygon(IDENTITY, circle, '', '#5c6675', 1.25, true);
      p.addPolygon(M, UNIT_SQUARE, `${BLUE}33`, BLUE, 2.5, false);
      for (const piece of LETTER_F) p.addPolygon(M, piece, BLUE, '', 0, false);
      p.addPolygon(M, circle, '', '#1b8f6a', 2, false);
      return [];
    }, { view, fit: true });
  }

  // the decompositions (SVD, polar, eigen) are a figure of their own, fetched when asked for
  const open = el('.decomp-open');
  async function openDecomp(mode) {
    open.hidden = true;
    open.setAttribute('aria-expanded', 'true');
    const m = await import('./decompose-figure.js');
    decomp = m.mountDecomposition(el('.decomp-panel'), { core, mode });
    update();
  }
  open.addEventListener('click', () => openDecomp());
  update();
  if (params.has('decomp')) await openDecomp(params.get('decomp'));
  return { editor, unmount() { nestedObserver.disconnect(); plot.destroy(); if (decomp) decomp.destroy(); root.remove(); } };
}
