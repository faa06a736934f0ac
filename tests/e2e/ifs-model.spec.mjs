// ifs-model.spec.mjs — the 2D lab's editable model and its undo/redo history (web/js/ifs/model.js), run
// in Node: the module has no DOM and no core, so its rules are checked here directly; the browser tests
// (ifs.spec.mjs, keyboard.spec.mjs) check the same history through the page.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { IfsModel, COEFFS } from '../../web/js/ifs/model.js';

const SIERPINSKI = [0.5, 0, 0, 0.5, 0, 0, 1, 0.5, 0, 0, 0.5, 0.5, 0, 1, 0.5, 0, 0, 0.5, 0.25, 0.5, 1];

test('rows and load are inverse: 7 numbers per map in Fractint order', () => {
  const m = new IfsModel();
  m.load('sierpinski', SIERPINSKI);
  assert.equal(m.maps.length, 3);
  assert.deepEqual(m.maps[2], { a: 0.5, b: 0, c: 0, d: 0.5, e: 0.25, f: 0.5, p: 1 });
  assert.deepEqual(m.rows(), SIERPINSKI);
  assert.deepEqual(COEFFS, ['a', 'b', 'c', 'd', 'e', 'f', 'p']);
});

test('one edit is one undo step; an edit that changes nothing is none', () => {
  const m = new IfsModel();
  m.load('s', SIERPINSKI);
  assert.equal(m.canUndo, false);
  m.beginEdit();
  m.endEdit();
  assert.equal(m.canUndo, false, 'unchanged: no step');
  // a drag: many changes between begin and end, one step
  m.beginEdit();
  for (let k = 1; k <= 5; k++) { m.beginEdit(); m.maps[0] = { ...m.maps[0], e: k / 10 }; }
  m.endEdit();
  assert.equal(m.canUndo, true);
  assert.equal(m.undo(), true);
  assert.equal(m.maps[0].e, 0, 'back before the whole drag');
  assert.equal(m.canUndo, false);
  assert.equal(m.canRedo, true);
  assert.equal(m.redo(), true);
  assert.equal(m.maps[0].e, 0.5);
  assert.equal(m.undo(), true);
  assert.equal(m.undo(), false, 'nothing more to undo');
});

test('a new edit clears redo; undo during an edit first closes it', () => {
  const m = new IfsModel();
  m.load('s', SIERPINSKI);
  m.beginEdit(); m.mode = 'equal'; m.endEdit();
  m.undo();
  assert.equal(m.mode, 'given');
  m.beginEdit(); m.maps.pop(); m.endEdit();
  assert.equal(m.canRedo, false, 'the new edit dropped the redo step');
  m.beginEdit(); m.name = 'renamed';          // still open
  assert.equal(m.undo(), true);
  assert.equal(m.name, 's', 'the open edit was closed and undone');
  assert.equal(m.maps.length, 2);
  m.undo();
  assert.equal(m.maps.length, 3);
});

test('the accepted model is a copy: later edits do not change it', () => {
  const m = new IfsModel();
  assert.equal(m.hasGood, false);
  assert.equal(m.good(), null);
  m.load('s', SIERPINSKI);
  m.accept();
  m.maps[1].e = 9;
  assert.equal(m.hasGood, true);
  assert.equal(m.good().maps[1].e, 0.5);
  assert.equal(m.good().name, 's');
});

test('the history keeps the last 200 steps', () => {
  const m = new IfsModel();
  m.load('s', SIERPINSKI);
  for (let k = 1; k <= 205; k++) { m.beginEdit(); m.maps[0] = { ...m.maps[0], f: k }; m.endEdit(); }
  let n = 0;
  while (m.undo()) n++;
  assert.equal(n, 200);
  assert.equal(m.maps[0].f, 5, 'the oldest five steps were dropped');
});
