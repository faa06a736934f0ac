// feedback.js — what the core's verdict (wsCheck's answer) says, shown as it says it.
//
// The player never second-guesses the verdict: it reads the verdict's status, headline and detail,
// whether the answer counts as an attempt, whether to offer a hint or the worked solution and how many
// hints are open — it has no constants of its own and never looks inside a message's text. Verdicts
// from an older core (before "status", "headline", "detail", "counts_as_attempt", "hints_unlocked")
// are read from the fields they have: "correct", "input_error", "message".
//
// Section index
//   1. readVerdict(res): the verdict's fields, with the fallbacks for an older core
//   2. offers(verdict, step record): which help the feedback offers
//   3. feedbackNodes(verdict, parts): the nodes of the feedback region, and its tone
import { h } from './dom.js';

// ---- 1. The verdict ------------------------------------------------------------------------------------
// status: "correct" | "wrong" | "refused" | "input_error" | "done"
export function readVerdict(res) {
  const has = (k) => res && Object.prototype.hasOwnProperty.call(res, k) && res[k] !== null && res[k] !== undefined;
  const status = has('status') ? String(res.status)
    : res.input_error ? 'input_error'
      : res.correct ? (res.form === 'explore' ? 'done' : 'correct') : 'wrong';
  const solved = status === 'correct' || status === 'done';
  const diagnosis = res && res.diagnosis && typeof res.diagnosis === 'object' ? res.diagnosis : null;
  return {
    status,
    solved,
    // headline/detail when the core gives them; otherwise the whole message, unsplit
    headline: has('headline') ? String(res.headline) : null,
    detail: has('detail') ? String(res.detail) : '',
    message: has('message') ? String(res.message) : '',
    // an older core: every check that is neither right nor unreadable was counted
    countsAsAttempt: has('counts_as_attempt') ? !!res.counts_as_attempt : status === 'wrong',
    offerHint: !!(res && res.offer_hint),
    offerSolution: !!(res && res.offer_solution),
    hintsUnlocked: has('hints_unlocked') && Number.isInteger(res.hints_unlocked) ? res.hints_unlocked : null,
    diagnosis: diagnosis && diagnosis.message ? diagnosis : null,
    refusal: res && res.refusal && typeof res.refusal === 'object' ? res.refusal : null,
    cellErrors: Array.isArray(res && res.cell_errors) ? res.cell_errors : [],
    mapErrors: Array.isArray(res && res.map_errors) ? res.map_errors : [],
    optionFeedback: res && typeof res.option_feedback === 'string' ? res.option_feedback : '',
  };
}

// Does this check add to the step's attempts (right + wrong checks)?
export const addsAttempt = (v) => v.solved || v.countsAsAttempt;

// ---- 2. Offers -----------------------------------------------------------------------------------------
// { hint, solution }: offer the next hint when the core offers one and an unlocked hint is still closed
// (an older core unlocks all of them with its offer); offer the solution when the core does and it is
// not open yet.
export function offers(v, { hintsShown = 0, hintCount = 0, solutionShown = false } = {}) {
  const unlocked = v.hintsUnlocked !== null ? Math.min(v.hintsUnlocked, hintCount) : hintCount;
  return {
    hint: !v.solved && v.offerHint && hintsShown < unlocked,
    solution: !v.solved && v.offerSolution && !solutionShown,
  };
}

// ---- 3. The feedback region --------------------------------------------------------------------------------
// The verdict line: "<strong>headline</strong> — detail", "<strong>headline</strong>." or the detail
// alone (the core's "message" is exactly this text); an older core's message as it is.
export function verdictLine(v) {
  const line = h('p', { class: 'ws-verdict' });
  if (v.headline !== null) {
    if (v.headline) line.append(h('strong', { class: 'ws-headline', text: v.headline }));
    if (v.headline && v.detail) line.append(' — ');
    if (v.detail) line.append(h('span', { class: 'ws-detail', text: v.detail }));
    else if (v.headline) line.append('.');
  } else if (v.message) {
    line.append(h('span', { class: 'ws-detail', text: v.message }));
  }
  return line.childNodes.length ? line : null;
}

// parts: {
//   why:        nodes explaining a solved step (the worked solution's text), or null
//   next:       what to do after a solved step ("Go on with “Next step”.")
//   wrongCells: a line naming the marked cells, or ''
//   wrongCount: wrong attempts so far (for the hint offer's wording)
//   offer:      offers() result; onHint(), onSolution(), nextHint (1-based number of the hint offered)
// }  -> { nodes, tone: 'good' | 'bad' | 'note' }
export function feedbackNodes(v, parts = {}) {
  const nodes = [];
  const line = verdictLine(v);
  if (line) nodes.push(line);
  if (v.solved) {
    if (parts.why) nodes.push(h('p', { class: 'ws-why-line' }, parts.why));
    if (parts.next) nodes.push(h('p', { class: 'ws-next', text: parts.next }));
    return { nodes, tone: 'good' };
  }
  if (v.status === 'refused' && v.refusal && v.refusal.message && !v.detail && !v.message) {
    nodes.push(h('p', { class: 'ws-refusal', text: v.refusal.message }));
  }
  if (v.status === 'input_error' && v.cellErrors.length > 1) {
    const ul = h('ul', { class: 'ws-cell-errors' });
    for (const c of v.cellErrors) ul.append(h('li', { text: c.message || '' }));
    nodes.push(ul);
  }
  if (v.status === 'wrong' && v.mapErrors.length > 1) {
    const ul = h('ul', { class: 'ws-cell-errors' });
    for (const c of v.mapErrors.slice(1)) ul.append(h('li', { text: c.message || '' }));
    nodes.push(ul);
  }
  if (v.diagnosis) nodes.push(h('p', { class: 'ws-diagnosis', text: v.diagnosis.message }));
  if (v.optionFeedback) nodes.push(h('p', { text: v.optionFeedback }));
  if (parts.wrongCells) nodes.push(h('p', { class: 'ws-wrong-cells', text: parts.wrongCells }));
  if (!v.countsAsAttempt) nodes.push(h('p', { class: 'ws-not-counted', text: 'This did not count as an attempt.' }));
  const offer = parts.offer || {};
  const box = h('p', { class: 'ws-offers' });
  if (offer.hint) {
    const n = parts.wrongCount || 0;
    box.append(`${n} ${n === 1 ? 'try' : 'tries'} so far: a hint may help. `,
      h('button', { type: 'button', class: 'ws-inline', text: `Show hint ${parts.nextHint || 1}`, onclick: parts.onHint }), ' ');
  }
  if (offer.solution) {
    box.append('Stuck? ', h('button', { type: 'button', class: 'ws-inline', text: 'See the worked solution', onclick: parts.onSolution }));
  }
  if (box.childNodes.length) nodes.push(box);
  return { nodes, tone: v.status === 'wrong' ? 'bad' : 'note' };
}
