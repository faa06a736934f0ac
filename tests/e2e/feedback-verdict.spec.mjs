// feedback-verdict.spec.mjs — web/js/worksheet/feedback.js reads a verdict by its fields: the status,
// whether it counts as an attempt and which help to offer come from the verdict (the fields the core's
// verdict carries: status, headline, detail, counts_as_attempt, offer_hint, offer_solution,
// hints_unlocked, refusal), and a verdict without them (today's core) is read from correct,
// input_error and message. Plain Node: readVerdict and offers need no DOM.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const file = path.join(process.env.TL_SOURCE_DIR || path.resolve('../..'), 'web', 'js', 'worksheet', 'feedback.js');
const load = () => import(pathToFileURL(file).href);

test('a refused answer is shown with its message and is not an attempt', async () => {
  const f = await load();
  const v = f.readVerdict({ ok: true, correct: false, status: 'refused', headline: 'Not accepted here',
    detail: 'This step asks you to compute the inverse yourself: write the entries as numbers.',
    message: 'Not accepted here — This step asks you to compute the inverse yourself: write the entries as numbers.',
    counts_as_attempt: false, offer_hint: false, offer_solution: false, hints_unlocked: 0,
    refusal: { rule: 'numbers', message: 'This step asks you to compute the inverse yourself: write the entries as numbers.' } });
  assert.equal(v.status, 'refused');
  assert.equal(v.solved, false);
  assert.equal(f.addsAttempt(v), false);
  assert.equal(v.headline, 'Not accepted here');
  assert.equal(v.refusal.rule, 'numbers');
  assert.deepEqual(f.offers(v, { hintsShown: 0, hintCount: 3 }), { hint: false, solution: false });
});

test('hints are offered as far as the verdict unlocks them, the solution when it offers it', async () => {
  const f = await load();
  const v = f.readVerdict({ ok: true, correct: false, status: 'wrong', headline: 'Not yet', detail: '2 cells are wrong (marked).',
    counts_as_attempt: true, offer_hint: true, offer_solution: true, hints_unlocked: 1 });
  assert.equal(f.addsAttempt(v), true);
  assert.deepEqual(f.offers(v, { hintsShown: 0, hintCount: 3 }), { hint: true, solution: true });
  assert.deepEqual(f.offers(v, { hintsShown: 1, hintCount: 3, solutionShown: true }), { hint: false, solution: false },
    'the one unlocked hint is open already');
  const none = f.readVerdict({ ok: true, correct: false, status: 'wrong', counts_as_attempt: true, offer_hint: false, offer_solution: false, hints_unlocked: 3 });
  assert.deepEqual(f.offers(none, { hintsShown: 0, hintCount: 3 }), { hint: false, solution: false }, 'no offer without the core\'s');
});

test('a verdict of today\'s core (no status) is read from correct, input_error and message', async () => {
  const f = await load();
  const wrong = f.readVerdict({ ok: true, correct: false, message: 'Not yet — 2 cells are wrong (marked).', offer_hint: true, offer_solution: false });
  assert.equal(wrong.status, 'wrong');
  assert.equal(wrong.headline, null, 'the message is not split');
  assert.equal(wrong.message, 'Not yet — 2 cells are wrong (marked).');
  assert.equal(f.addsAttempt(wrong), true);
  assert.deepEqual(f.offers(wrong, { hintsShown: 0, hintCount: 2 }), { hint: true, solution: false });
  const unreadable = f.readVerdict({ ok: true, correct: false, input_error: true, message: 'the expression is empty', cell_errors: [] });
  assert.equal(unreadable.status, 'input_error');
  assert.equal(f.addsAttempt(unreadable), false);
  const right = f.readVerdict({ ok: true, correct: true, message: 'Correct.' });
  assert.equal(right.status, 'correct');
  assert.equal(f.addsAttempt(right), true, 'a right check is one of the attempts (right + wrong)');
  assert.equal(f.readVerdict({ ok: true, correct: true, form: 'explore', message: 'Done.' }).status, 'done');
});
