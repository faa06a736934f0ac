// model.js — the editable IFS of the 2D lab and its undo/redo history. No DOM and no core: the maps
// are plain {a, b, c, d, e, f, p} objects (x′ = a·x + b·y + e, y′ = c·x + d·y + f), handed to the core
// as flat Fractint rows.
//
//   const m = new IfsModel();
//   m.name, m.source, m.mode ('given' | 'equal' | 'det'), m.maps   the model being edited (mutable);
//                                  source: 'library' or the file it was imported from
//   m.bbox                         the attractor's bounding box {xmin, xmax, ymin, ymax} estimated when the
//                                  IFS was loaded or re-framed (the overlay's reference box), or null
//   m.rows(maps?)                  flat rows, 7 numbers per map (a b c d e f p)
//   m.load(name, rows, source)     replace the maps from flat rows
//   m.accept() / m.good()          remember the model the core accepted / that model ({name, mode, maps}) or null
//   m.hasGood                      whether the core has accepted a model yet (something is drawn)
//   m.beginEdit() … m.endEdit()    one undoable step (a drag, a typed value, a button); nothing when unchanged
//   m.undo() / m.redo()            true when the model changed
//   m.canUndo / m.canRedo
export const COEFFS = ['a', 'b', 'c', 'd', 'e', 'f', 'p'];
const MAX_UNDO = 200;

export class IfsModel {
  constructor() {
    this.name = 'untitled';
    this.source = '';
    this.mode = 'given';
    this.maps = [];
    this.bbox = null;
    this._good = null;                 // snapshot of the last model the core accepted (what is drawn)
    this._undo = [];
    this._redo = [];
    this._pending = null;              // snapshot before an edit in progress
  }

  snapshot() { return JSON.stringify({ name: this.name, source: this.source, mode: this.mode, maps: this.maps, bbox: this.bbox }); }
  restore(s) { const o = JSON.parse(s); this.name = o.name; this.source = o.source || ''; this.mode = o.mode; this.maps = o.maps; this.bbox = o.bbox || null; }
  rows(maps = this.maps) { return maps.flatMap((m) => COEFFS.map((k) => m[k])); }

  load(name, rows, source = '') {
    this.name = name;
    this.source = source;
    this.maps = [];
    this.bbox = null;
    for (let i = 0; i < rows.length; i += COEFFS.length) {
      const m = {};
      COEFFS.forEach((k, j) => { m[k] = rows[i + j]; });
      this.maps.push(m);
    }
  }

  accept() { this._good = this.snapshot(); }
  good() { return this._good === null ? null : JSON.parse(this._good); }
  get hasGood() { return this._good !== null; }

  beginEdit() { if (this._pending === null) this._pending = this.snapshot(); }
  endEdit() {
    if (this._pending === null) return;
    if (this._pending !== this.snapshot()) {
      this._undo.push(this._pending);
      if (this._undo.length > MAX_UNDO) this._undo.shift();
      this._redo.length = 0;
    }
    this._pending = null;
  }
  undo() { return this._step(this._undo, this._redo); }
  redo() { return this._step(this._redo, this._undo); }
  get canUndo() { return this._undo.length > 0; }
  get canRedo() { return this._redo.length > 0; }

  _step(from, to) {
    this.endEdit();
    if (!from.length) return false;
    to.push(this.snapshot());
    this.restore(from.pop());
    return true;
  }
}
