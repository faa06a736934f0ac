// matrix.js — the answer of a "matrix" or "expression" step: a grid of cells (the matrix editor), a
// transform expression, or a choice between the two when the step accepts both.
//
// Section index
//   1. build(form, ctx) -> { collect, empty, mark, clear, edited }
//   2. Empty cells (before the core is asked), marks from the verdict (wrong or unreadable cells)
import { h } from '../dom.js';
import { createMatrixEditor } from '../../matrix-editor.js';

// ---- 1. The input -------------------------------------------------------------------------------------
// ctx: { step, saved, core, index (0-based step), check() }
// space '3d': the 4x4 homogeneous matrix by default, or the 3x3 rotation matrix (size 3, no homogeneous row)
export function build(form, { step: st, saved, core, index, check, space = '2d' }) {
  const is3d = space === '3d';
  const size = st.size || (is3d ? 4 : 3);
  const accept = Array.isArray(st.accept) && st.accept.length ? st.accept : [st.kind === 'expression' ? 'expression' : 'matrix'];
  const forms = accept.filter((f) => f === 'matrix' || f === 'expression');
  let formNow = saved.form && forms.includes(saved.form) ? saved.form : forms[0];
  const matrixBox = h('div', { class: 'ws-matrix-answer' });
  const exprId = `ws-expr-${index}`;
  const exprInput = h('input', { type: 'text', id: exprId, class: 'ws-expr-input', autocomplete: 'off', spellcheck: 'false',
    placeholder: is3d ? 'e.g. T(1,2,3) Rz(30)' : 'e.g. T(1,2) R(30)' });
  const exprBox = h('div', { class: 'ws-expr-answer' },
    h('label', { for: exprId, text: 'Your answer as a transform expression' }), exprInput,
    h('p', { class: 'ws-help', text: is3d
      ? 'Write primitives such as T(tx,ty,tz), Rx(degrees), Ry(degrees), Rz(degrees), S(sx,sy,sz); the rightmost is applied first.'
      : 'Write primitives such as T(tx,ty), R(degrees), S(sx,sy), H(shx,shy); the rightmost is applied first.' }));
  const show = () => { matrixBox.hidden = formNow !== 'matrix'; exprBox.hidden = formNow !== 'expression'; };
  if (forms.length > 1) {
    const group = h('fieldset', { class: 'ws-forms' }, h('legend', { text: 'Answer with' }));
    for (const f of forms) {
      const rid = `ws-form-${index}-${f}`;
      const r = h('input', { type: 'radio', name: `ws-form-${index}`, id: rid, value: f, checked: f === formNow });
      r.addEventListener('change', () => { formNow = f; show(); });
      group.append(h('span', { class: 'ws-radio' }, r, h('label', { for: rid, text: f === 'matrix' ? 'the matrix (cells)' : 'a transform expression' })));
    }
    form.append(group);
  }
  form.append(matrixBox, exprBox);
  let editor = null;
  if (forms.includes('matrix')) {
    editor = createMatrixEditor(matrixBox, { core, name: 'Answer', title: is3d && size === 3 ? 'Your rotation matrix (3×3)' : is3d ? 'Your matrix (4×4)' : 'Your matrix',
      size, showExpression: false });
    // a 3D sheet's 3x3 rotation matrix has no homogeneous row: its last row is not shaded
    if (is3d && size === 3) for (const c of editor.element.querySelectorAll('.me-cell-w')) c.classList.remove('me-cell-w');
    const cells = Array.isArray(saved.cells) ? saved.cells : null;
    for (let r = 0; r < size; r++) {
      for (let c = 0; c < size; c++) {
        const input = editor.cell(r, c);
        input.value = cells && cells[r] && cells[r][c] !== undefined ? String(cells[r][c]) : '';
        input.placeholder = '?';
      }
    }
    if (cells) for (let r = 0; r < size; r++) for (let c = 0; c < size; c++) editor.cell(r, c).dispatchEvent(new Event('input', { bubbles: false }));
    matrixBox.append(h('p', { class: 'ws-help', text: 'Type each entry (fractions such as 1/2, sqrt(2)/2 or cos(45) are fine). Arrow keys or Enter move between cells; Enter in the last cell, or Ctrl+Enter, checks.' }));
  }
  if (saved.expression) exprInput.value = saved.expression;
  show();
  // Enter in a cell moves down in the editor; in the last cell (bottom right) it checks, and so does
  // Ctrl+Enter anywhere
  const lastCell = () => (editor ? editor.cell(size - 1, size - 1) : null);
  matrixBox.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' || e.altKey || e.shiftKey) return;
    if (e.ctrlKey || e.metaKey || e.target === lastCell()) { e.preventDefault(); check(); }
  });

  const collect = () => {
    if (formNow === 'expression') return { form: 'expression', expression: exprInput.value.trim() };
    const cells = [];
    for (let r = 0; r < size; r++) { const row = []; for (let c = 0; c < size; c++) row.push(editor.cell(r, c).value.trim()); cells.push(row); }
    return { form: 'matrix', cells };
  };

  // ---- 2. Before and after the check ------------------------------------------------------------------
  const pairs = (list) => list.map((c) => (Array.isArray(c) ? c : [c.row, c.col]));
  const empty = (answer) => {
    if (answer.form === 'expression' && !answer.expression) return 'Type a transform expression first, e.g. T(3,1) S(2,2).';
    if (!answer.cells) return '';
    const blank = [];
    answer.cells.forEach((row, r) => row.forEach((v, c) => { if (v === '') blank.push([r, c]); }));
    if (!blank.length) return '';
    if (editor) { editor.markCells(blank, { kind: 'wrong', message: 'empty' }); markInvalid(); }
    const first = blank[0];
    return `Fill in every cell first: ${blank.length} ${blank.length === 1 ? 'is' : 'are'} empty (the first is row ${first[0] + 1}, column ${first[1] + 1}). This did not count as an attempt.`;
  };
  // Marks the cells the verdict names; returns a line naming the wrong ones ('' when none).
  const mark = (v, res) => {
    if (!editor) return '';
    editor.clearMarks();
    if (v.status === 'input_error' && v.cellErrors.length) {
      editor.markCells(pairs(v.cellErrors), { kind: 'wrong', message: 'cannot be read' });
      markInvalid();
      return '';
    }
    const wrong = v.solved || !Array.isArray(res.wrong_cells) ? [] : pairs(res.wrong_cells);
    if (!wrong.length) return '';
    editor.markCells(wrong, { kind: 'wrong' });
    markInvalid();
    return `Wrong cells: ${wrong.map(([r, c]) => `row ${r + 1} column ${c + 1}`).join(', ')}.`;
  };
  // A cell marked wrong by the verdict is aria-invalid too (the editor sets and clears aria-invalid for
  // cells it cannot read, so ours are kept apart in data-ws-wrong and set again after each of its updates).
  const cellList = () => { const l = []; for (let r = 0; r < size; r++) for (let c = 0; c < size; c++) l.push(editor.cell(r, c)); return l; };
  function markInvalid() {
    if (!editor) return;
    for (const cell of cellList()) {
      if (cell.classList.contains('me-mark-wrong')) { cell.dataset.wsWrong = '1'; cell.setAttribute('aria-invalid', 'true'); }
    }
  }
  const clear = () => {
    if (!editor) return;
    for (const cell of cellList()) {
      if (cell.dataset.wsWrong) { delete cell.dataset.wsWrong; if (!cell.hasAttribute('aria-describedby')) cell.removeAttribute('aria-invalid'); }
    }
    editor.clearMarks();
  };
  // The student edits a cell after a verdict: that cell is no longer "wrong" (the others stay marked).
  const edited = (target) => {
    if (!editor) return;
    const cells = cellList();
    const i = cells.indexOf(target);
    if (i >= 0 && target.classList.contains('me-mark-wrong')) {
      target.classList.remove('me-mark-wrong');
      delete target.dataset.wsWrong;
      target.setAttribute('aria-label', `Answer, row ${Math.floor(i / size) + 1}, column ${(i % size) + 1}`);
      if (!target.hasAttribute('aria-describedby')) target.removeAttribute('aria-invalid');
    }
    for (const cell of cells) if (cell.dataset.wsWrong) cell.setAttribute('aria-invalid', 'true');
  };
  return { collect, empty, mark, clear, edited };
}
