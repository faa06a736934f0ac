// step.js — one step of a worksheet on the screen: title, prompt, figure, "try this", the answer input
// of the step's kind (answers/*.js), Check, the feedback (feedback.js), hints, the worked solution,
// "solve it another way" and the pager. The player (player.js) makes one StepView per step shown.
//
// Section index
//   1. Answer kinds
//   2. StepView: render()
//   3. The figure of the step (mounted, captured for print)
//   4. check(): ask the core, keep the attempt, show the verdict
//   5. Solved: the explanation and "solve it another way"
//   6. Hints and the worked solution
//   7. The feedback live region
import { h, vh, renderSegments, segmentsText, parseJson, coreError, demoteHeadings } from './dom.js';
import { matrixToMathML } from '../mathml.js';
import { postProgress, notifyResize, newTabLinks } from './embed.js';
import { fillPrintFigure } from './print.js';
import { STEP_FIGURES } from './figures.js';
import { readVerdict, addsAttempt, offers, feedbackNodes } from './feedback.js';
import { renderSolution } from './solution.js';
import * as matrixAnswer from './answers/matrix.js';
import * as pointAnswer from './answers/point.js';
import * as choiceAnswer from './answers/choice.js';
import * as ifsAnswer from './answers/ifs.js';
import * as manipulateAnswer from './answers/manipulate.js';

// ---- 1. Answer kinds ----------------------------------------------------------------------------------
// Each builds its input into the form and returns { collect(), empty(answer), mark?(verdict, res), clear?(), destroy?() }.
const ANSWERS = {
  matrix: matrixAnswer,
  expression: matrixAnswer,
  point: pointAnswer,
  choice: choiceAnswer,
  ifs: ifsAnswer,
  manipulate: manipulateAnswer,
};
const NO_ANSWER = { collect: () => ({}), empty: () => '' };

export function hintCount(st) { return typeof st.hints === 'number' ? st.hints : Array.isArray(st.hints) ? st.hints.length : 0; }

// ---- 2. StepView -----------------------------------------------------------------------------------------
export class StepView {
  // player: the Player (ws, count, core, text, rec, stepRec(), save(), renderStepList(), go(), caches)
  constructor(player, index) {
    this.p = player;
    this.i = index;
    this.st = player.ws.steps[index];
    this.figureHandle = null;
    this.figureToken = 0;
    this.answer = NO_ANSWER;
  }

  get rec() { return this.p.stepRec(this.i); }

  render(area) {
    const { i, st, p } = this;
    const s = this.rec;
    area.replaceChildren();
    this.title = h('h2', { id: 'ws-step-title', tabindex: '-1', class: 'ws-step-title', 'data-skip-target': true },
      `Step ${i + 1} of ${p.count}: ${st.title || ''}`,
      s.completed ? h('span', { class: 'ws-tick', 'aria-hidden': 'true', text: ' ✓' }) : null,
      s.completed ? vh(' (completed)') : null);
    area.append(this.title);
    area.append(renderSegments(h('div', { class: 'ws-prompt' }), st.prompt || st.prompt_text || ''));

    // Order: the answer comes before the figure (its cells would otherwise be dozens of Tab stops before
    // the step's own button), except in a "manipulate" step, whose answer IS the figure above it.
    let figureBox = null;
    if (st.figure && st.figure.figure) {
      this.figureEl = h('div', { class: 'ws-figure', 'data-figure': st.figure.figure });
      figureBox = this.figureEl;
    }
    let triesBox = null;
    if (Array.isArray(st.tries) && st.tries.length) {
      const ul = h('ul', { class: 'ws-tries' });
      for (const t of st.tries) ul.append(renderSegments(h('li'), typeof t === 'string' ? [{ text: t }] : t));
      triesBox = h('div', { class: 'ws-tries-box' }, h('h3', { text: 'Try this' }), ul);
    }
    const figureFirst = st.kind === 'manipulate';
    if (figureFirst) area.append(...[figureBox, triesBox].filter(Boolean));
    else if (triesBox) area.append(triesBox);
    if (figureBox) this.mountFigure(figureBox, st.figure);

    // the answer form
    const form = h('form', { class: 'ws-answer', 'aria-label': `Your answer to step ${i + 1}`, novalidate: true });
    const kind = (p.answers && p.answers[st.kind]) || ANSWERS[st.kind];
    this.answer = kind ? kind.build(form, {
      step: st, saved: s.answer || {}, core: p.core, index: i, space: p.space,
      check: () => this.check(), scheduleSave: () => p.scheduleSave(), figure: () => this.figureHandle,
    }) : NO_ANSWER;
    const actions = h('div', { class: 'ws-actions' });
    if (st.kind === 'explore') {
      actions.append(h('button', { type: 'submit', class: 'ws-primary', text: s.completed ? 'Done ✓ — explored' : 'I have tried these: mark as done' }));
    } else {
      actions.append(h('button', { type: 'submit', class: 'ws-primary', text: 'Check' }));
      this.hintButton = h('button', { type: 'button', class: 'ws-hint-button', onclick: () => this.showHint() });
      this.solutionButton = h('button', { type: 'button', class: 'ws-solution-button', text: 'Show the worked solution',
        onclick: () => this.showSolution(true) });
      actions.append(this.hintButton, this.solutionButton);
    }
    form.append(actions);
    form.addEventListener('submit', (e) => { e.preventDefault(); this.check(); });
    form.addEventListener('input', (e) => { this.edited(e.target); p.scheduleSave(); });
    form.addEventListener('change', () => p.scheduleSave());
    area.append(form);

    this.feedback = h('div', { class: 'ws-feedback', role: 'status', 'aria-live': 'polite', 'aria-atomic': 'true', id: 'ws-feedback', 'aria-label': 'Feedback' });
    area.append(this.feedback);
    this.hintBox = h('div', { class: 'ws-hints', hidden: true });
    this.solutionBox = h('div', { class: 'ws-solution', hidden: true });
    this.otherBox = h('div', { class: 'ws-other', hidden: true });
    area.append(this.hintBox, this.solutionBox, this.otherBox);
    if (!figureFirst && figureBox) area.append(figureBox);

    const last = i === p.count - 1;
    const pager = h('div', { class: 'ws-pager' },
      h('button', { type: 'button', text: '← Previous step', disabled: i === 0, onclick: () => p.go(i - 1) }),
      h('button', { type: 'button', text: last ? 'Back to the list of worksheets' : 'Next step →',
        onclick: () => { if (last) location.hash = '#ws=index'; else p.go(i + 1); } }));
    if (p.embed && last) pager.lastChild.hidden = true;
    area.append(pager);

    this.updateHintButton();
    if (s.hints > 0) this.renderHints();
    if (s.solution) this.showSolution(false);
    // a step solved earlier in this variant: show its verdict again (not counted as an attempt)
    if (s.correct && s.answer && st.kind !== 'explore') this.check({ replay: true });
    else if (s.completed && st.kind === 'explore') this.say([h('strong', { text: 'Done.' }), ' Go on with the next step when you are ready.'], 'good');
  }

  collect() { return this.answer.collect(); }

  destroy() {
    this.unmountFigure();
    if (this.answer.destroy) this.answer.destroy();
  }

  // ---- 3. The figure -------------------------------------------------------------------------------------
  unmountFigure() {
    if (this.figureHandle && this.figureHandle.unmount) { try { this.figureHandle.unmount(); } catch (e) { console.warn(e); } }
    this.figureHandle = null;
    this.figureToken += 1;
  }

  async mountFigure(el, fig) {
    const token = this.figureToken;
    const name = fig.figure;
    const url = STEP_FIGURES[name];
    if (!url) { el.append(h('p', { class: 'ws-figure-missing', text: `(The figure “${name}” of this step is not part of this build.)` })); return; }
    try {
      const mod = await import(url);
      if (token !== this.figureToken) return;
      const params = new URLSearchParams();
      params.set('fig', name === 'ifs-target' ? 'ifs' : name);
      for (const [k, v] of Object.entries(fig)) {
        if (k === 'figure') continue;
        params.set(k, typeof v === 'object' ? JSON.stringify(v) : String(v));
      }
      if (name === 'ifs-target' && fig.target && !fig.entry) params.set('entry', String(fig.target));  // the IFS lab shows the target
      const saved = this.rec.answer;
      const value = saved && Array.isArray(saved.matrix) && saved.matrix.length === 3 ? saved.matrix.flat() : null;
      const opts = { core: this.p.core, params, embed: true, worksheet: true, value };
      // a 3D sheet's step figures (step-figure3d.js): the 3D module, the step, and its figure's numbers
      if (this.p.space === '3d' && typeof this.p.wsCore.wsFigure3d === 'function') {
        Object.assign(opts, { core3d: this.p.wsCore, step: this.st, data: parseJson(this.p.wsCore.wsFigure3d(this.p.text, this.p.rec.seed, this.i)) });
      }
      const handle = await mod.mount(el, opts);
      if (token !== this.figureToken) { if (handle && handle.unmount) handle.unmount(); return; }
      demoteHeadings(el);
      newTabLinks(el);  // "Link to this figure" must not replace the worksheet
      this.figureHandle = handle || null;
      if (this.lastVerdict && handle && handle.showAnswer) handle.showAnswer(this.lastVerdict);
      const rec = this.rec;
      if (this.st.kind === 'manipulate' && rec.correct && rec.answer) this.check({ replay: true });
      // a static copy for the print view once it has drawn
      requestAnimationFrame(() => requestAnimationFrame(() => {
        if (token === this.figureToken) this.captureFigure();
      }));
      notifyResize();
    } catch (e) {
      console.warn(e);
      el.append(h('p', { class: 'ws-figure-missing', text: `(The figure “${name}” could not be shown: ${e.message}.)` }));
    }
  }

  captureFigure() {
    if (!this.figureEl) return;
    // a WebGL figure keeps no drawing buffer between frames: it draws and copies itself in one go
    if (this.figureHandle && this.figureHandle.snapshot) {
      const shot = this.figureHandle.snapshot();
      if (shot.length) { this.p.printImages.set(this.i, shot); fillPrintFigure(this.p.printView, this.i, shot); }
      return;
    }
    const imgs = [];
    for (const c of this.figureEl.querySelectorAll('canvas')) {
      try { if (c.width && c.height) imgs.push(c.toDataURL('image/png')); } catch (e) { /* tainted or lost */ }
    }
    if (imgs.length) { this.p.printImages.set(this.i, imgs); fillPrintFigure(this.p.printView, this.i, imgs); }
  }

  // ---- 4. Check ----------------------------------------------------------------------------------------------
  // An edit after a verdict that was not "correct": the edited cell loses its mark and the feedback,
  // which speaks of the answer as it was, goes (once; the next Check says what the new answer is).
  // After any Check, a figure's drawn answer is cleared (with a note) on the first edit.
  edited(target) {
    if (this.answer.edited) this.answer.edited(target);
    // a step figure that draws the checked answer (the 3D step figures) clears it: it no longer is what the
    // cells say, and the figure says so until the next Check draws the new answer
    if (this.lastVerdict) {
      this.lastVerdict = null;
      if (this.figureHandle && this.figureHandle.clearAnswer) this.figureHandle.clearAnswer('You changed your answer after Check: Check again to draw it beside the target.');
    }
    if (!this.staleOnEdit) return;
    this.staleOnEdit = false;
    this.feedback.className = 'ws-feedback';
    delete this.feedback.dataset.status;
    delete this.feedback.dataset.rule;
    delete this.feedback.dataset.mistake;
    this.feedback.replaceChildren();
    this.sayToken = (this.sayToken || 0) + 1;  // a fill still waiting for its frame is dropped
    notifyResize();
  }

  check({ replay = false } = {}) {
    const { i, st, p } = this;
    const s = this.rec;
    const answer = this.collect();
    if (this.answer.clear) this.answer.clear();
    if (answer.missing && replay) return;  // a manipulate step replays once its figure is mounted
    if (st.kind !== 'explore' && !replay) {
      const empty = this.answer.empty(answer);
      if (empty) { this.say([empty], 'note'); this.staleOnEdit = true; return; }
    }
    const wrongBefore = Math.max(0, s.attempts - (s.correct ? 1 : 0));
    const payload = Object.assign({}, answer);
    delete payload.form;
    const res = parseJson(p.wsCore.wsCheck(p.text, p.rec.seed, i, JSON.stringify(payload), wrongBefore));
    if (!res.ok) { this.say([`This answer could not be checked: ${coreError(res)}`], 'bad'); return; }
    const v = readVerdict(res);
    // a figure that draws the answer beside the target (the 3D step figures) gets the core's reading of it
    if (res.value && (res.status === 'correct' || res.status === 'wrong')) {
      this.lastVerdict = res;
      if (this.figureHandle && this.figureHandle.showAnswer) this.figureHandle.showAnswer(res);
    }
    // a saved `correct` (from storage or an imported file) is only trusted when the core agrees again
    if (replay && s.correct && !v.solved) { s.correct = false; p.save(); }
    if (!replay && addsAttempt(v)) {
      s.attempts += 1;
      s.answer = answer;
      s.correct = v.solved;
      if (v.solved) s.completed = true;
      p.save();
      postProgress({ worksheet: p.id, step: i + 1, correct: v.solved, attempts: s.attempts });
    }
    const wrongCells = this.answer.mark ? this.answer.mark(v, res) : '';
    const parts = { wrongCells };
    if (v.solved) {
      parts.why = st.kind === 'explore' ? null : this.explanation();
      parts.next = i < p.count - 1 ? 'Go on with “Next step”.' : 'That was the last step of this worksheet.';
    } else {
      parts.offer = offers(v, { hintsShown: s.hints, hintCount: hintCount(st), solutionShown: !!s.solution });
      parts.wrongCount = Math.max(0, s.attempts - (s.correct ? 1 : 0));
      parts.nextHint = s.hints + 1;
      parts.onHint = () => this.showHint();
      parts.onSolution = () => this.showSolution(true);
    }
    const { nodes, tone } = feedbackNodes(v, parts);
    this.say(nodes, tone, { status: v.status, rule: v.refusal && v.refusal.rule, mistake: v.diagnosis && v.diagnosis.id });
    this.staleOnEdit = !v.solved;
    if (v.solved) this.showSolved(res, replay);
    p.renderStepList();
    this.updateHintButton();
  }

  // ---- 5. Solved ------------------------------------------------------------------------------------------------
  // The step's explanation (the "text" of its worked solution), or null.
  explanation() {
    const sol = this.p.solutionFor(this.i);
    if (sol.ok && Array.isArray(sol.text) && segmentsText(sol.text).trim()) return renderSegments(h('span', { class: 'ws-why' }), sol.text);
    return null;
  }

  showSolved(res, replay) {
    const ow = res.other_way;
    if (ow) {
      const box = this.otherBox;
      box.hidden = false;
      box.replaceChildren(h('h3', { text: 'Solve it another way' }));
      // the other answer form: a matrix is shown as MathML; an expression only when the author's
      // text (which usually spells it out with its reading) is missing
      if (ow.form === 'matrix' && (ow.mathml || Array.isArray(ow.matrix))) {
        const p = h('p', {}, 'The same transform as one matrix: ');
        p.append(h('span', { class: 'ws-math', html: ow.mathml || matrixToMathML(ow.matrix, { display: 'inline' }) }));
        box.append(p);
      } else if (ow.form === 'expression' && ow.text && !ow.explanation) {
        box.append(h('p', {}, 'As a product of primitives (the rightmost is applied first): ', h('code', { text: ow.text })));
      }
      if (ow.explanation) box.append(renderSegments(h('p'), ow.explanation));
      if (ow.segments) box.append(renderSegments(h('p'), ow.segments));
      if (box.childNodes.length === 1) box.hidden = true;
    }
    if (!replay && !this.title.querySelector('.ws-tick')) {
      this.title.append(h('span', { class: 'ws-tick', 'aria-hidden': 'true', text: ' ✓' }), vh(' (completed)'));
    }
  }

  // ---- 6. Hints and the worked solution -------------------------------------------------------------------------
  updateHintButton() {
    if (!this.hintButton) return;
    const s = this.rec;
    const n = hintCount(this.st);
    if (n === 0) { this.hintButton.hidden = true; return; }
    this.hintButton.hidden = false;
    this.hintButton.disabled = s.hints >= n;
    this.hintButton.textContent = s.hints >= n ? `All ${n} hints shown` : `Hint (${s.hints + 1} of ${n})`;
  }

  showHint() {
    const s = this.rec;
    if (s.hints < hintCount(this.st)) { s.hints += 1; this.p.save(); }
    this.renderHints();
    this.updateHintButton();
    const last = this.hintBox.querySelector('li:last-child');
    if (last) { last.setAttribute('tabindex', '-1'); last.focus(); }
  }

  renderHints() {
    const res = this.p.hintsFor(this.i);
    const s = this.rec;
    const box = this.hintBox;
    box.hidden = false;
    if (!res.ok) { box.replaceChildren(h('p', { text: `Hints are not available: ${coreError(res)}` })); return; }
    const segs = res.hint_segments || (res.hints || []).map((t) => [{ text: t }]);
    const ol = h('ol');
    segs.slice(0, s.hints).forEach((seg) => ol.append(renderSegments(h('li'), seg)));
    box.replaceChildren(h('h3', { text: 'Hints' }), ol);
    notifyResize();
  }

  showSolution(byRequest) {
    const s = this.rec;
    const res = this.p.solutionFor(this.i);
    const box = this.solutionBox;
    box.hidden = false;
    box.replaceChildren(h('h3', { text: 'Worked solution', tabindex: '-1' }));
    if (!res.ok) { box.append(h('p', { text: `The solution is not available: ${coreError(res)}` })); return; }
    if (byRequest && !s.solution) { s.solution = true; this.p.save(); }
    renderSolution(box, res, { space: this.p.space });
    if (this.solutionButton) this.solutionButton.hidden = true;
    if (byRequest) box.firstChild.focus();
    notifyResize();
  }

  // ---- 7. The live region ------------------------------------------------------------------------------------------
  // Clear first, fill on the next frame, so that the same text is announced again.
  // data-status, data-rule (a refusal's rule) and data-mistake (the diagnosed mistake's id) say on the
  // region what the core's verdict was, for styling and tests (never read from the message text)
  say(nodes, tone = '', { status = '', rule = '', mistake = '' } = {}) {
    const fb = this.feedback;
    fb.className = `ws-feedback ${tone ? `ws-${tone}` : ''}`;
    if (status) fb.dataset.status = status; else delete fb.dataset.status;
    if (rule) fb.dataset.rule = rule; else delete fb.dataset.rule;
    if (mistake) fb.dataset.mistake = String(mistake); else delete fb.dataset.mistake;
    fb.replaceChildren();
    const content = h('div', { class: 'ws-feedback-body' }, ...nodes);
    const token = this.sayToken = (this.sayToken || 0) + 1;
    requestAnimationFrame(() => { if (token === this.sayToken) { fb.replaceChildren(content); notifyResize(); } });
  }
}
