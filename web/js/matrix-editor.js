// matrix-editor.js — a reusable n×n matrix editor (3×3 for the 2D figures, 4×4 for 3D) whose cells
// accept number expressions evaluated by the wasm core ("1/2", "sqrt(2)/2", "cos(45)", "-pi/4 rad"),
// optionally settable from a whole transform expression ("T(3,1) S(2,2)").
//
// API
//   import { createMatrixEditor } from './matrix-editor.js';
//   const ed = createMatrixEditor(container, {
//     core,                       // the embind module (needs evalNumber, evalTransform; formatNumber optional)
//     name: 'S',                  // used in cell labels: "S, row 1, column 3" (also the accessible group name)
//     title: 'First: S',          // visible caption (text); default = name
//     size: 3,                    // 3 or 4 (any n ≥ 2 works)
//     value: [9 numbers],         // initial matrix, rows first; default identity
//     expression: 'S(2,2)',       // initial expression (overrides value); needs showExpression
//     showExpression: size === 3, // show the "set from an expression" input
//     evalExpression: (text) => ({ ok, matrix, error, column }),  // default core.evalTransform (2D only)
//     readonly: false,            // cells shown but not editable (still focusable, still labelled)
//     maxAbs: 1e12,               // a cell whose |value| is larger gets a "too large" message
//     onChange(matrix, info) {},  // called ONLY with a fully valid matrix; info = { source: 'cell' |
//                                 //   'expression' | 'set', expression: text or '' , cell: [r, c] }
//     onValidity(errors) {},      // optional: list of { row, col, message } (row/col 1-based; col 0 = expression)
//   });
//   ed.element                    // the root element (already appended to container)
//   ed.getMatrix()                // copy of the last VALID matrix (rows first)
//   ed.setMatrix(rows, { expression = '', silent = false })   // shows rows; onChange unless silent
//   ed.setExpression(text, { silent })  -> result of evalExpression; applies it when ok, shows the error when not
//   ed.getExpression()            // the expression that produced the current matrix ('' after a cell edit)
//   ed.isValid()                  // false while any cell or the expression shows an error
//   ed.errors()                   // current error list (see onValidity)
//   ed.markCells(cells, { kind = 'wrong', message })  // feedback: cells = flat indices or [r, c] (0-based)
//   ed.clearMarks()
//   ed.setReadonly(bool)
//   ed.focusCell(r, c)            // 0-based
//   ed.cell(r, c)                 // the <input> element
//   ed.destroy()
//
// Behaviour: Tab walks every cell then the expression input; arrow keys move between cells (Left/Right when
// the caret is at the edge of the text or the text is selected; Up/Down always); Enter moves down;
// Escape restores the value the cell had when it was focused. A bad cell gets aria-invalid, a red outline and a message
// ("Row 1, column 2: …") directly under its column; the matrix keeps its last valid state. A bad expression
// shows its message under the input with a caret at the column the core names.
import { formatCell } from './display.js';
import { evalTransform, evalNumber } from './core.js';

let editorCount = 0;

// A value shown in a cell: display.js formatCell, the spelling of the MathML matrices (the exact value
// is kept until the cell is edited).
function cellText(core, v) {
  if (Object.is(v, -0)) v = 0;
  return formatCell(v, core && core.formatNumber && Number.isFinite(v) ? core.formatNumber(v) : '');
}

// "column 5: expected …" from the core is about the character position in the text; in a matrix cell
// that would read like a matrix column, so say "character 5".
function cellMessage(error) {
  return String(error || 'not a number').replace(/^column (\d+):\s*/, 'character $1: ');
}

export function createMatrixEditor(container, opts = {}) {
  const core = opts.core;
  const size = opts.size || 3;
  const name = opts.name || 'M';
  const id = `me${++editorCount}`;
  const showExpression = opts.showExpression !== undefined ? opts.showExpression : size === 3;
  const evalExpression = opts.evalExpression || ((text) => evalTransform(core, text));
  let readonly = !!opts.readonly;
  const maxAbs = opts.maxAbs || 1e12;   // larger cell values are refused (their products would overflow)
  let onChange = opts.onChange || (() => {});
  const onValidity = opts.onValidity || (() => {});

  const identity = Array.from({ length: size * size }, (_, i) => (i % (size + 1) === 0 ? 1 : 0));
  let valid = (opts.value && opts.value.length === size * size) ? opts.value.slice() : identity.slice();
  const values = valid.slice();       // per-cell current values (valid ones)
  const cellErrors = new Map();       // index -> message
  const focusValue = [];              // each cell's value when it was focused (Escape goes back to it)
  let exprError = null;               // { message, column }
  let expression = '';

  // ---- DOM -----------------------------------------------------------------------------------
  const root = document.createElement('div');
  root.className = 'matrix-editor';
  root.setAttribute('role', 'group');
  root.dataset.size = String(size);
  const title = document.createElement('div');
  title.className = 'me-title';
  title.id = `${id}-title`;
  title.textContent = opts.title || name;
  root.setAttribute('aria-labelledby', title.id);
  root.appendChild(title);

  const gridWrap = document.createElement('div');
  gridWrap.className = 'me-grid-wrap';
  const grid = document.createElement('div');
  grid.className = 'me-grid';
  grid.style.gridTemplateColumns = `repeat(${size}, var(--me-cell-width, 5.2em))`;
  const cells = [];
  for (let r = 0; r < size; r++) {
    for (let c = 0; c < size; c++) {
      const input = document.createElement('input');
      input.type = 'text';
      input.className = 'me-cell';
      input.id = `${id}-c${r}${c}`;
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.inputMode = 'text';
      input.setAttribute('aria-label', `${name}, row ${r + 1}, column ${c + 1}`);
      input.dataset.row = String(r);
      input.dataset.col = String(c);
      if (r === size - 1) input.classList.add('me-cell-w');   // the homogeneous row, shaded
      grid.appendChild(input);
      cells.push(input);
    }
  }
  gridWrap.appendChild(grid);
  root.appendChild(gridWrap);

  const cellMsgs = document.createElement('div');
  cellMsgs.className = 'me-messages';
  cellMsgs.setAttribute('aria-live', 'polite');
  root.appendChild(cellMsgs);

  let exprInput = null, exprMsg = null;
  if (showExpression) {
    const row = document.createElement('div');
    row.className = 'me-expr';
    const lab = document.createElement('label');
    lab.htmlFor = `${id}-expr`;
    lab.textContent = `${name} from an expression`;
    exprInput = document.createElement('input');
    exprInput.type = 'text';
    exprInput.id = `${id}-expr`;
    exprInput.className = 'me-expr-input';
    exprInput.autocomplete = 'off';
    exprInput.spellcheck = false;
    exprInput.placeholder = 'e.g. T(3,1) S(2,2) or R(30)';
    exprMsg = document.createElement('div');
    exprMsg.className = 'me-expr-msg';
    exprMsg.id = `${id}-expr-msg`;
    exprMsg.setAttribute('aria-live', 'polite');
    exprMsg.hidden = true;
    row.append(lab, exprInput, exprMsg);
    root.appendChild(row);
  }
  container.appendChild(root);

  // ---- state -> DOM ----------------------------------------------------------------------------
  function errorList() {
    const list = [];
    for (const [i, message] of cellErrors) list.push({ row: Math.floor(i / size) + 1, col: (i % size) + 1, message });
    if (exprError) list.push({ row: 0, col: 0, message: exprError.message, column: exprError.column });
    return list;
  }

  function renderCellMessages() {
    cellMsgs.replaceChildren();
    for (const input of cells) { input.removeAttribute('aria-invalid'); input.removeAttribute('aria-describedby'); }
    for (const [i, message] of [...cellErrors].sort((a, b) => a[0] - b[0])) {
      const r = Math.floor(i / size), c = i % size;
      const m = document.createElement('div');
      m.className = 'me-message';
      m.id = `${id}-msg${i}`;
      m.setAttribute('role', 'alert');
      m.style.setProperty('--me-col', String(c));
      m.style.setProperty('--me-size', String(size));
      m.textContent = `Row ${r + 1}, column ${c + 1}: ${message}. The figure keeps the last valid matrix.`;
      cellMsgs.appendChild(m);
      cells[i].setAttribute('aria-invalid', 'true');
      cells[i].setAttribute('aria-describedby', m.id);
    }
    root.classList.toggle('me-has-error', cellErrors.size > 0 || !!exprError);
  }

  function renderExprMessage(text) {
    if (!exprMsg) return;
    exprMsg.replaceChildren();
    if (!exprError) {
      exprMsg.hidden = true;
      exprInput.removeAttribute('aria-invalid');
      exprInput.removeAttribute('aria-describedby');
      return;
    }
    exprMsg.hidden = false;
    exprInput.setAttribute('aria-invalid', 'true');
    exprInput.setAttribute('aria-describedby', exprMsg.id);
    const p = document.createElement('div');
    p.className = 'me-expr-text';
    p.setAttribute('role', 'alert');
    p.textContent = `${exprError.message}. ${name} keeps its last valid value.`;
    exprMsg.appendChild(p);
    if (exprError.column > 0) {
      const pre = document.createElement('pre');
      pre.className = 'me-caret';
      pre.setAttribute('aria-hidden', 'true');
      const col = Math.min(exprError.column, text.length + 1);
      pre.textContent = `${text}\n${' '.repeat(col - 1)}^`;
      exprMsg.appendChild(pre);
    }
  }

  function showValues(rows) {
    rows.forEach((v, i) => {
      values[i] = v;
      cells[i].value = cellText(core, v);
      cells[i].title = String(v);
    });
  }

  function commit(info) {
    if (cellErrors.size > 0) return;
    valid = values.slice();
    onChange(valid.slice(), info);
  }

  function setReadonly(flag) {
    readonly = !!flag;
    for (const input of cells) input.readOnly = readonly;
    if (exprInput) exprInput.readOnly = readonly;
    root.classList.toggle('me-readonly', readonly);
  }

  // ---- events --------------------------------------------------------------------------------------
  function onCellInput(e) {
    const input = e.target;
    const i = cells.indexOf(input);
    const text = input.value.trim();
    let message = null;
    if (text === '') message = 'empty: type a number such as 0, 1/2 or sqrt(2)/2';
    else {
      const r = evalNumber(core, text);
      if (!r.ok) message = cellMessage(r.error);
      else if (Math.abs(r.value) > maxAbs) message = `${text} is too large for this figure: use a number between −${String(maxAbs.toExponential(0)).replace("e+", "e")} and ${String(maxAbs.toExponential(0)).replace("e+", "e")}`;
      else values[i] = r.value;
    }
    if (message) cellErrors.set(i, message); else cellErrors.delete(i);
    input.title = message ? message : String(values[i]);
    renderCellMessages();
    onValidity(errorList());
    if (!message) {
      expression = '';
      if (exprInput && exprInput.value && !exprError) { exprInput.value = ''; }
      commit({ source: 'cell', expression: '', cell: [Math.floor(i / size), i % size] });
    }
  }

  function move(i, dr, dc) {
    const r = Math.floor(i / size), c = i % size;
    const nr = Math.min(size - 1, Math.max(0, r + dr)), nc = Math.min(size - 1, Math.max(0, c + dc));
    const j = nr * size + nc;
    if (j !== i) { cells[j].focus(); cells[j].select(); }
  }

  function onCellKey(e) {
    const input = e.target;
    const i = cells.indexOf(input);
    const allSelected = input.selectionStart === 0 && input.selectionEnd === input.value.length;
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'ArrowUp') { move(i, -1, 0); e.preventDefault(); }
    else if (e.key === 'ArrowDown' || (e.key === 'Enter' && !e.shiftKey)) { move(i, 1, 0); e.preventDefault(); }
    else if (e.key === 'Enter' && e.shiftKey) { move(i, -1, 0); e.preventDefault(); }
    else if (e.key === 'ArrowLeft' && (allSelected || (input.selectionStart === 0 && input.selectionEnd === 0))) { move(i, 0, -1); e.preventDefault(); }
    else if (e.key === 'ArrowRight' && (allSelected || input.selectionStart === input.value.length)) { move(i, 0, 1); e.preventDefault(); }
    else if (e.key === 'Escape' && !readonly) {
      if (focusValue[i] !== undefined) values[i] = focusValue[i];
      input.value = cellText(core, values[i]);
      cellErrors.delete(i);
      renderCellMessages();
      onValidity(errorList());
      input.select();
      commit({ source: 'cell', expression, cell: [Math.floor(i / size), i % size] });
    }
  }

  for (const input of cells) {
    input.addEventListener('input', onCellInput);
    input.addEventListener('keydown', onCellKey);
    input.addEventListener('focus', () => { focusValue[cells.indexOf(input)] = values[cells.indexOf(input)]; input.select(); });
  }

  function applyExpression(text, { silent = false, source = 'expression' } = {}) {
    const t = text.trim();
    if (t === '') { exprError = null; renderExprMessage(text); onValidity(errorList()); return null; }
    let r = evalExpression(t);
    if (r.ok && !r.matrix.every((v) => Math.abs(v) <= maxAbs)) {
      r = { ok: false, error: `the matrix of ${t} has an entry larger than ${String(maxAbs.toExponential(0)).replace("e+", "e")}`, column: -1 };
    }
    if (r.ok) {
      exprError = null;
      cellErrors.clear();
      expression = t;
      showValues(r.matrix);
      renderCellMessages();
      renderExprMessage(text);
      onValidity(errorList());
      valid = values.slice();
      if (!silent) onChange(valid.slice(), { source, expression: t });
    } else {
      exprError = { message: r.error, column: r.column };
      renderExprMessage(text);
      renderCellMessages();
      onValidity(errorList());
    }
    return r;
  }

  if (exprInput) {
    exprInput.addEventListener('input', () => applyExpression(exprInput.value));
    exprInput.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') { exprInput.value = expression; applyExpression(expression, { silent: true }); }
    });
  }

  // ---- initial state ---------------------------------------------------------------------------------
  showValues(valid);
  setReadonly(readonly);
  if (opts.expression && showExpression) {
    exprInput.value = opts.expression;
    applyExpression(opts.expression, { silent: true });
  }

  // ---- public API ------------------------------------------------------------------------------------
  return {
    element: root,
    getMatrix: () => valid.slice(),
    getExpression: () => expression,
    isValid: () => cellErrors.size === 0 && !exprError,
    errors: errorList,
    setMatrix(rows, { expression: expr = '', silent = false } = {}) {
      if (!Array.isArray(rows) || rows.length !== size * size || !rows.every(Number.isFinite)) return false;
      cellErrors.clear();
      exprError = null;
      expression = expr;
      if (exprInput) exprInput.value = expr;
      showValues(rows);
      renderCellMessages();
      renderExprMessage('');
      valid = rows.slice();
      if (!silent) onChange(valid.slice(), { source: 'set', expression: expr });
      return true;
    },
    setExpression(text, { silent = false } = {}) {
      if (exprInput) exprInput.value = text;
      return applyExpression(text, { silent, source: 'set' });
    },
    markCells(list, { kind = 'wrong', message = '' } = {}) {
      this.clearMarks();
      for (const item of list || []) {
        const i = Array.isArray(item) ? item[0] * size + item[1] : item;
        if (!cells[i]) continue;
        cells[i].classList.add(`me-mark-${kind}`);
        cells[i].setAttribute('aria-label', `${name}, row ${Math.floor(i / size) + 1}, column ${(i % size) + 1}` +
          (kind === 'wrong' ? ' (marked wrong)' : ` (marked ${kind})`) + (message ? `: ${message}` : ''));
      }
    },
    clearMarks() {
      cells.forEach((input, i) => {
        input.classList.remove('me-mark-wrong', 'me-mark-right', 'me-mark-hint');
        input.setAttribute('aria-label', `${name}, row ${Math.floor(i / size) + 1}, column ${(i % size) + 1}`);
      });
    },
    setReadonly,
    setOnChange(fn) { onChange = fn || (() => {}); },
    setTitle(text) { title.textContent = text; },
    focusCell(r, c) { const x = cells[r * size + c]; if (x) { x.focus(); x.select(); } },
    cell: (r, c) => cells[r * size + c],
    expressionInput: () => exprInput,
    destroy() { root.remove(); },
  };
}

// Buttons that load an expression into an editor: presets = [[expression, label], …] (the figures' presets).
export function addPresetButtons(container, presets, editor) {
  for (const [expr, label] of presets) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'preset';
    b.textContent = label;
    b.title = expr;
    b.addEventListener('click', () => editor.setExpression(expr));
    container.appendChild(b);
  }
}
