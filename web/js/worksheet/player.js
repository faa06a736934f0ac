// player.js — the worksheet player, mounted by the router (app.js) for `#ws=…`.
//
//   #ws=index                      the list of worksheets (list.js)
//   #ws=<id>[&step=<n>][&seed=<s>] worksheet <id> at step n (1-based) in variant s (1 = the lecture's numbers)
//
// The worksheet file's text is fetched from worksheets/<file> (relative URL) and handed to the wasm core
// on every call (src/web/bindings_worksheet.cpp: wsLoad, wsInstantiate, wsCheck, wsHints, wsSolution — JSON
// strings in and out). The core substitutes the variant's numbers, checks answers, flags wrong cells,
// names the mistake and builds the worked solution; the player only shows things and keeps the
// student's progress (progress.js). The folder:
//   player.js    routing, the page frame (title, variant, tools, step list), progress, print
//   step.js      one step on the screen; answers/*.js one module per answer kind (matrix, point,
//                choice, ifs, manipulate); feedback.js the verdict as the core says it; solution.js the
//                worked solution; ifs-preview.js the seeded IFS picture
//   list.js      the list of worksheets and the progress import; progress.js storage; print.js the paper
//                version; embed.js the iframe messages; figures.js the figures a step may name; dom.js helpers
//   space3d.js   a sheet with "space": "3d" (index.json says so per entry, else the sheet's text): its
//                wsLoad/wsInstantiate/wsCheck/wsHints/wsSolution go to the 3D module (transformlab3d) and
//                its rotation answers (answers/rotation.js) are fetched with it; a 2D sheet never loads either
//
// Section index
//   1. Imports
//   2. mount(): routing between the list and one worksheet; link problems (bad id/step/seed)
//   3. One worksheet: layout, step list, variant, tools (reset, export/import, print, embed code)
//   4. Going to a step; keeping what is typed
//   5. Print (figures captured as pictures; the paper layout is print.js)
import { h, vh, isInt, parseJson, coreError, renderSegments, fetchText } from './dom.js';
import * as progress from './progress.js';
import { fitToWorksheet } from './progress-decode.js';
import { notifyResize, embedCodeBox } from './embed.js';
import { buildPrintView, capturePrintFigures, fillPrintFigure, missingPrintFigure } from './print.js';
import { STEP_FIGURES } from './figures.js';
import { ID_RE, loadIndex, mountList, importControl } from './list.js';
import { StepView } from './step.js';

// ---- 2. mount -----------------------------------------------------------------------------------
export async function mount(container, { core, params, embed = false, student = false }) {
  const id = (params.get('ws') || '').trim();
  const root = h('div', { class: 'ws-root' });
  container.append(root);
  if (id === '' || id === 'index') {
    await mountList(root, core, embed);
    notifyResize();
    return { unmount() { root.remove(); } };
  }
  let index = [];
  let indexError = '';
  try { index = await loadIndex(); } catch (e) { indexError = e.message; }
  const entry = index.find((w) => w.id === id);
  if (!entry) {
    const known = index.map((w) => w.id).join(', ');
    root.append(h('div', { class: 'ws-problem', role: 'alert' },
      h('h1', { text: 'Worksheet not found' }),
      h('p', { text: ID_RE.test(id)
        ? `There is no worksheet called “${id}”.` + (known ? ` Known worksheets: ${known}.` : '')
        : `“${id}” is not a worksheet id: ids use lower-case letters, digits and dashes, e.g. #ws=composition.` }),
      indexError ? h('p', { text: `The list of worksheets could not be read: ${indexError}` }) : null,
      h('p', {}, h('a', { href: '#ws=index', text: 'Open the list of worksheets' }))));
    notifyResize();
    return { unmount() { root.remove(); } };
  }
  let text;
  try { text = await fetchText(`worksheets/${entry.file}`); } catch (e) {
    root.append(h('div', { class: 'ws-problem', role: 'alert' },
      h('h1', { text: 'Worksheet could not be loaded' }),
      h('p', { text: `The file of worksheet “${id}” could not be read: ${e.message}.` }),
      h('p', {}, h('a', { href: '#ws=index', text: 'Open the list of worksheets' }))));
    return { unmount() { root.remove(); } };
  }
  // the module that checks the sheet: the 2D core, or for a 3D sheet the 3D module (fetched only then)
  let wsCore = core;
  let answers = null;
  if (sheetSpace(entry, text) === '3d') {
    try {
      const m = await import('./space3d.js');
      [wsCore, answers] = await Promise.all([m.loadWorksheetCore3d(), m.answers3d()]);
    } catch (e) {
      root.append(h('div', { class: 'ws-problem', role: 'alert' },
        h('h1', { text: 'Worksheet could not be loaded' }),
        h('p', { text: `Worksheet “${id}” is 3D and the 3D module could not be loaded: ${e.message}.` }),
        h('p', {}, h('a', { href: '#ws=index', text: 'Open the list of worksheets' }))));
      notifyResize();
      return { unmount() { root.remove(); } };
    }
  }
  const player = new Player(root, { core, wsCore, answers, id, text, params, embed, student, index });
  player.start();
  notifyResize();
  return { unmount() { player.destroy(); root.remove(); } };
}

// "3d" when index.json's entry says so, else when the sheet's own top-level "space" does ("2d" otherwise:
// a sheet that is not JSON goes to the 2D core, which names the problem).
function sheetSpace(entry, text) {
  if (entry && entry.space) return entry.space;
  try { const doc = JSON.parse(text); return doc && doc.space === '3d' ? '3d' : '2d'; } catch (e) { return '2d'; }
}

// ---- 3. One worksheet ------------------------------------------------------------------------------
// The one-column layout of worksheet.css (the step list above the step).
const NARROW = '(max-width: 800px)';

class Player {
  // core: the 2D module (figures, number cells); wsCore: the module that checks this sheet (core, or the
  // 3D module for a 3D sheet); answers: the extra answer kinds of a 3D sheet ({kind: module}) or null
  constructor(root, { core, wsCore = core, answers = null, id, text, params, embed, student = false, index }) {
    Object.assign(this, { root, core, wsCore, answers, id, text, embed, student, index });
    this.space = answers ? '3d' : '2d';
    this.params = params;
    this.view = null;              // the StepView of the step shown
    this.disposers = [];
    this.printImages = new Map();  // step index -> [dataURL] captured figures
    // On a phone the variant bar + tools and the step list start folded (the step is what the student
    // came for); opening or closing one is kept while the page is shown.
    const narrow = typeof matchMedia === 'function' && matchMedia(NARROW).matches;
    this.open = { tools: !narrow, steps: !narrow };
  }

  // Read the link, the stored progress and the worksheet; show the step or a clear message.
  start() {
    const loaded = parseJson(this.wsCore.wsLoad(this.text));
    if (!loaded.ok) {
      this.root.append(h('div', { class: 'ws-problem', role: 'alert' },
        h('h1', { text: 'This worksheet file has problems' }),
        h('p', { text: `worksheets/${this.id}: ${coreError(loaded)}` }),
        h('p', {}, h('a', { href: '#ws=index', text: 'Open the list of worksheets' }))));
      return;
    }
    this.count = loaded.steps;
    const notes = [];
    this.unreadable = false;
    this.rec = progress.loadProgress(this.id, (m, { unreadable } = {}) => {
      notes.push(m);
      if (unreadable) this.unreadable = true;
    }) || progress.emptyProgress(this.id, 1);
    const fitted = fitToWorksheet(this.rec, this.count);
    this.rec = fitted.value;
    notes.push(...fitted.notes);
    const problem = progress.storageProblem();
    if (problem) notes.push(problem);
    if (!this.unreadable && progress.unreadableData(this.id) !== null) {
      this.unreadable = true;
      notes.push(`Earlier saved progress of “${this.id}” could not be read; it is kept until you download or discard it.`);
    }

    // seed from the link (wins over stored progress: an instructor's link names the variant)
    if (this.params.has('seed')) {
      const s = this.params.get('seed').trim();
      if (isInt(s) && Number(s) >= 1 && Number(s) <= 4294967295) this.rec.seed = Number(s);
      else notes.push(`“${s}” is not a variant number (use a whole number of at least 1, e.g. seed=2); showing variant ${this.rec.seed}.`);
    }
    if (!this.instantiate(this.rec.seed)) {
      const bad = this.rec.seed;
      notes.push(`Variant ${bad} cannot be made (${this.instError}); showing variant 1.`);
      this.rec.seed = 1;
      if (!this.instantiate(1)) {
        this.root.append(h('div', { class: 'ws-problem', role: 'alert' },
          h('h1', { text: 'This worksheet cannot be shown' }), h('p', { text: this.instError })));
        return;
      }
    }
    let step = Math.min(this.rec.step || 0, this.count - 1);
    if (this.params.has('step')) {
      const s = this.params.get('step').trim();
      if (isInt(s) && Number(s) >= 1 && Number(s) <= this.count) step = Number(s) - 1;
      else notes.push(`There is no step “${s}” in this worksheet: it has steps 1 to ${this.count}. Showing step ${step + 1}.`);
    }
    this.buildLayout();
    this.setNotice(notes.join(' '), true);
    if (this.unreadable) this.offerUnreadable();
    this.go(step, { focus: false, replace: true });
    const before = () => this.preparePrintSync();
    window.addEventListener('beforeprint', before);
    this.disposers.push(() => window.removeEventListener('beforeprint', before));
  }

  instantiate(seed) {
    const res = parseJson(this.wsCore.wsInstantiate(this.text, seed));
    if (!res.ok) { this.instError = coreError(res); return false; }
    this.ws = res;
    this.count = res.steps.length;
    this.hintCache = new Map();
    this.solutionCache = new Map();
    return true;
  }

  // The core's hints and worked solution of step i in this variant (asked once per variant).
  hintsFor(i) {
    if (!this.hintCache.has(i)) this.hintCache.set(i, parseJson(this.wsCore.wsHints(this.text, this.rec.seed, i)));
    return this.hintCache.get(i);
  }

  solutionFor(i) {
    if (!this.solutionCache.has(i)) this.solutionCache.set(i, parseJson(this.wsCore.wsSolution(this.text, this.rec.seed, i)));
    return this.solutionCache.get(i);
  }

  destroy() {
    if (this.saveTimer) { clearTimeout(this.saveTimer); this.flushAnswer(); }
    if (this.view) this.view.destroy();
    this.disposers.forEach((d) => d());
  }

  stepRec(i) {
    const key = String(i);
    let s = this.rec.steps[key];
    if (!s) { s = { attempts: 0, correct: false, completed: false, hints: 0, solution: false, seed: this.rec.seed }; this.rec.steps[key] = s; }
    if (s.seed !== this.rec.seed) {  // answers and attempts belong to one variant; completion stays
      Object.assign(s, { answer: undefined, attempts: 0, correct: false, hints: 0, solution: false, seed: this.rec.seed });
    }
    return s;
  }

  save() {
    const msg = progress.saveProgress(this.rec);
    if (msg) this.setNotice(msg, true);
  }

  hashFor(i, seed = this.rec.seed) { return `#ws=${this.id}&step=${i + 1}&seed=${seed}`; }

  setNotice(text, alertish = false) {
    this.notice.textContent = text || '';
    this.notice.hidden = !text;
    this.notice.classList.toggle('ws-notice-warn', !!alertish);
  }

  // The page frame: title, variant bar, tools, step list, the step area and the print view.
  buildLayout() {
    const ws = this.ws;
    this.root.replaceChildren();
    this.root.classList.add('ws-player');
    const head = h('header', { class: 'ws-head' });
    // keyboard: the first stop of the worksheet jumps over its tools and step list to the step
    head.append(h('a', { href: '#ws-step-title', class: 'ws-skip ws-noprint', text: 'Skip to the step', onclick: (e) => {
      e.preventDefault();  // a hash link would change the route
      if (this.view) this.view.title.focus();
    } }));
    if (!this.embed) head.append(h('p', { class: 'ws-crumb ws-noprint' }, h('a', { href: '#ws=index', text: '← All worksheets' })));
    this.titleEl = h('h1', { class: 'ws-title', text: ws.title });
    head.append(this.titleEl, h('p', { class: 'ws-section', text: ws.section ? `Follows ${ws.section}` : '' }));
    if (ws.intro && ws.intro.length) head.append(renderSegments(h('div', { class: 'ws-intro' }), ws.intro));

    // variant bar
    this.variantLabel = h('span', { class: 'ws-variant-label' });
    const vInput = h('input', { type: 'number', min: '1', step: '1', id: 'ws-variant-input', class: 'ws-variant-input', inputmode: 'numeric' });
    this.variantInput = vInput;
    const vForm = h('form', { class: 'ws-variant ws-noprint', 'aria-label': 'Variant', novalidate: true },
      this.variantLabel,
      h('label', { for: 'ws-variant-input', text: 'Variant number' }), vInput,
      h('button', { type: 'submit', text: 'Use this variant' }),
      h('button', { type: 'button', text: 'New random variant', onclick: () => {
        let n;
        do { n = 2 + Math.floor(Math.random() * 9998); } while (n === this.rec.seed);
        this.changeVariant(n);
      } }),
      h('button', { type: 'button', text: 'Lecture numbers', onclick: () => this.changeVariant(1) }));
    vForm.addEventListener('submit', (e) => {
      e.preventDefault();
      const v = vInput.value.trim();
      if (!isInt(v) || Number(v) < 1 || Number(v) > 4294967295) {
        this.setNotice(`“${v}” is not a variant number: type a whole number of at least 1.`, true);
        vInput.setAttribute('aria-invalid', 'true');
        vInput.focus();
        return;
      }
      vInput.removeAttribute('aria-invalid');
      this.changeVariant(Number(v));
    });
    // the variant bar and the tools fold into one disclosure (folded at first on a phone)
    this.toolsSummary = h('summary', { class: 'ws-fold-summary' });
    const fold = h('details', { class: 'ws-fold ws-noprint', open: this.open.tools }, this.toolsSummary, vForm);
    fold.addEventListener('toggle', () => { this.open.tools = fold.open; notifyResize(); });
    head.append(fold);

    // tools
    const imp = importControl((ids, msg) => {
      if (!ids.includes(this.id)) { this.setNotice(msg); return; }
      // the imported answer wins over the one on screen: drop the pending save and the step view
      // before anything collects what is typed (go() flushes the view it replaces)
      clearTimeout(this.saveTimer);
      this.saveTimer = null;
      if (this.view) { this.view.destroy(); this.view = null; }
      const notes = [];
      const rec = progress.loadProgress(this.id, (m) => notes.push(m));
      if (rec) {
        const fitted = fitToWorksheet(rec, this.count);
        this.rec = fitted.value;
        notes.push(...fitted.notes);
      }
      this.instantiate(this.rec.seed) || (this.rec.seed = 1, this.instantiate(1));
      this.buildLayout();
      this.go(Math.min(this.rec.step || 0, this.count - 1), { focus: false });
      this.setNotice([msg, ...notes].join(' '), notes.length > 0);
    });
    this.importStatus = imp.status;
    const embedBox = h('div', { class: 'ws-embed-box', hidden: true });
    // student=1 in an embed: no Import progress, Reset progress or Copy embed code (the instructor's)
    const instructor = !this.student;
    const tools = h('div', { class: 'ws-tools', role: 'group', 'aria-label': 'Worksheet tools' },
      h('button', { type: 'button', text: 'Print for pair work', onclick: () => this.print() }),
      h('button', { type: 'button', text: 'Export progress', onclick: () => {
        this.flushAnswer();
        progress.downloadJson(progress.exportDocument([this.id]), `transformlab-progress-${this.id}.json`);
        this.setNotice(`Your progress on “${this.ws.title}” was saved as transformlab-progress-${this.id}.json.`);
      } }),
      instructor ? [imp.button, imp.input] : null,
      instructor ? h('button', { type: 'button', text: 'Reset progress', onclick: () => this.askReset() }) : null,
      instructor ? h('button', { type: 'button', text: 'Copy embed code', onclick: () => this.copyEmbed(embedBox) }) : null);
    fold.append(tools);
    head.append(imp.status, embedBox);
    this.resetBox = h('div', { class: 'ws-reset-box ws-noprint', hidden: true });
    head.append(this.resetBox);
    this.notice = h('p', { class: 'ws-notice', role: 'status', hidden: true });
    head.append(this.notice);

    // steps nav + step area
    this.stepList = h('ol', { class: 'ws-step-list' });
    this.progressLine = h('p', { class: 'ws-progress-line' });
    this.stepsSummary = h('summary', { class: 'ws-fold-summary ws-steps-title' });
    this.stepsFold = h('details', { class: 'ws-steps-fold', open: this.open.steps }, this.stepsSummary, this.stepList, this.progressLine);
    this.stepsFold.addEventListener('toggle', () => { this.open.steps = this.stepsFold.open; notifyResize(); });
    const nav = h('nav', { class: 'ws-steps ws-noprint', 'aria-label': 'Steps' }, this.stepsFold);
    this.stepArea = h('section', { class: 'ws-step', 'aria-labelledby': 'ws-step-title' });
    const body = h('div', { class: 'ws-body ws-screen' }, nav, this.stepArea);
    this.printView = h('section', { class: 'ws-print', 'aria-label': 'Printable worksheet' });
    this.root.append(head, body, this.printView);
    this.updateVariantBar();
    this.renderStepList();
    buildPrintView(this.printView, this.ws, { renderSegments, images: this.printImages });
  }

  // Stored progress that could not be read is kept until the student chooses: download it or discard it.
  offerUnreadable() {
    const box = h('div', { class: 'ws-unreadable-box ws-noprint', role: 'group', 'aria-label': 'Unreadable saved progress' });
    box.append(
      h('button', { type: 'button', text: 'Download the unreadable data', onclick: () => {
        const t = progress.unreadableData(this.id);
        if (t === null) { this.setNotice('The unreadable data is no longer there.', true); box.remove(); return; }
        progress.downloadText(t, `transformlab-unreadable-${this.id}.json`);
        this.setNotice(`The unreadable data was saved as transformlab-unreadable-${this.id}.json; it stays here until you discard it.`);
      } }),
      h('button', { type: 'button', class: 'ws-danger', text: 'Discard it', onclick: () => {
        progress.discardUnreadable(this.id);
        box.remove();
        this.save();
        this.setNotice('The unreadable saved progress was discarded; your progress is saved again from now on.');
      } }));
    this.notice.after(box);
  }

  updateVariantBar() {
    const n = this.rec.seed;
    this.variantLabel.replaceChildren(h('strong', { text: `Variant ${n}` }),
      n === 1 ? (this.ws.lecture_numbers ? ' (the lecture’s numbers)' : '') : ' (numbers drawn for this variant)');
    this.toolsSummary.replaceChildren(h('strong', { text: `Variant ${n}` }), ' · change it, print, export');
    this.variantInput.value = String(n);
  }

  renderStepList() {
    this.stepList.replaceChildren();
    let done = 0;
    this.ws.steps.forEach((st, i) => {
      const s = this.rec.steps[String(i)];
      const completed = !!(s && s.completed);
      if (completed) done++;
      const a = h('a', { href: this.hashFor(i), class: 'ws-step-link' },
        h('span', { class: 'ws-step-num', text: `${i + 1}.` }), ' ',
        h('span', { class: 'ws-step-name', text: st.title || `Step ${i + 1}` }),
        completed ? h('span', { class: 'ws-tick', 'aria-hidden': 'true', text: ' ✓' }) : null,
        completed ? vh(' (completed)') : null);
      if (i === this.cur) a.setAttribute('aria-current', 'step');
      a.addEventListener('click', (e) => {
        if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey) return;
        e.preventDefault();
        // on a phone the list folds again once a step is picked: the step is right below it
        if (matchMedia(NARROW).matches) { this.stepsFold.open = false; this.open.steps = false; }
        this.go(i);
      });
      this.stepList.append(h('li', { class: completed ? 'ws-done' : '' }, a));
    });
    this.progressLine.textContent = `${done} of ${this.count} steps completed`;
    const cur = this.cur === undefined ? 0 : this.cur;
    this.stepsSummary.replaceChildren(h('span', { class: 'ws-steps-word', text: 'Steps' }),
      ` · step ${cur + 1} of ${this.count}, ${done} completed`);
  }

  changeVariant(n) {
    this.flushAnswer();
    const before = this.rec.seed;
    if (!this.instantiate(n)) {
      this.setNotice(`Variant ${n} cannot be made (${this.instError}); you stay on variant ${before}.`, true);
      this.instantiate(before);
      return;
    }
    this.rec.seed = n;
    this.save();
    this.printImages.clear();
    this.buildLayout();
    this.go(this.cur, { focus: false });
    this.setNotice(`Now on variant ${n}${n === 1 && this.ws.lecture_numbers ? ' (the lecture’s numbers)' : ''}: the numbers in every step changed; steps you completed stay ticked.`);
    this.variantInput.focus();
  }

  askReset() {
    const box = this.resetBox;
    box.hidden = false;
    box.replaceChildren(
      h('p', { text: `Erase your answers, attempts and ticks on “${this.ws.title}”? This cannot be undone (export your progress first to keep a copy).` }),
      h('button', { type: 'button', class: 'ws-danger', text: 'Yes, reset this worksheet', onclick: () => {
        progress.clearProgress(this.id);
        this.rec = progress.emptyProgress(this.id, this.rec.seed);
        this.save();
        box.hidden = true;
        this.renderStepList();
        this.go(0, { focus: false });
        this.setNotice('Progress reset: every step is open again.');
        this.titleEl.setAttribute('tabindex', '-1');
        this.titleEl.focus();
      } }),
      h('button', { type: 'button', text: 'Cancel', onclick: () => { box.hidden = true; } }));
    box.querySelector('button').focus();
  }

  copyEmbed(box) {
    return embedCodeBox(box, { title: `transformlab worksheet: ${this.ws.title}`, studentOption: true, idPrefix: 'ws-embed' });
  }

  // ---- 4. Going to a step ----------------------------------------------------------------------------
  go(i, { focus = true, replace = true } = {}) {
    if (i < 0 || i >= this.count) return;
    this.flushAnswer();
    if (this.view) this.view.destroy();
    this.cur = i;
    this.rec.step = i;
    this.save();
    const hash = this.hashFor(i);
    if (location.hash !== hash) {
      if (replace) history.replaceState(null, '', hash); else history.pushState(null, '', hash);
    }
    this.renderStepList();
    this.view = new StepView(this, i);
    this.view.render(this.stepArea);
    if (focus) this.view.title.focus();
    notifyResize();
  }

  scheduleSave() {
    clearTimeout(this.saveTimer);
    this.saveTimer = setTimeout(() => this.flushAnswer(), 300);
  }

  // Store what is typed now (so a reload shows it), without checking it.
  flushAnswer() {
    clearTimeout(this.saveTimer);
    this.saveTimer = null;
    if (!this.view || this.cur === undefined || !this.ws) return;
    const st = this.ws.steps[this.cur];
    if (!st || st.kind === 'explore') return;
    const s = this.stepRec(this.cur);
    const a = this.view.collect();
    if (JSON.stringify(a) !== JSON.stringify(s.answer)) {
      s.answer = a;
      if (s.correct) s.correct = false;  // edited after a right answer: check again
      this.save();
    }
  }

  // ---- 5. Print --------------------------------------------------------------------------------------
  preparePrintSync() {
    if (this.view) this.view.captureFigure();
  }

  async print() {
    this.preparePrintSync();
    this.setNotice('Preparing the printable worksheet (drawing the figures)…');
    // a 3D sheet's figures are drawn by the 3D module from the core's numbers of the step (as on screen)
    const options = (i) => (this.space === '3d' && typeof this.wsCore.wsFigure3d === 'function'
      ? { core3d: this.wsCore, step: this.ws.steps[i], data: parseJson(this.wsCore.wsFigure3d(this.text, this.rec.seed, i)) } : {});
    await capturePrintFigures(this.ws, this.core, STEP_FIGURES, this.printImages, (i, imgs) => fillPrintFigure(this.printView, i, imgs),
      { options, onMissing: (i) => missingPrintFigure(this.printView, i) });
    this.setNotice('');
    window.print();
  }
}
