// wasm3d.js — loads the 3D core (transformlab3d.mjs + .wasm: the rotation bindings, the Plot3D renderer,
// the worksheet engine with its 3D space) once, only when a 3D view or a 3D worksheet opens; the 2D
// figures never import this file. The module is handed out behind the same trap guard as the 2D one
// (wasm.js guard): a trap marks the instance dead, the next loadCore3d() makes a fresh one, and
// core-recovery.js shows the view again; calls into the dead instance throw CoreStoppedError.
import createTransformlab3d from '../transformlab3d.mjs';
import { guard } from './wasm.js';

export { CoreStoppedError, isCoreTrap } from './wasm.js';

let modulePromise = null;

export function loadCore3d() {
  if (!modulePromise) {
    const p = createTransformlab3d().then((raw) => guard(raw, () => { modulePromise = null; }, loadCore3d));
    p.catch(() => { if (modulePromise === p) modulePromise = null; });   // a failed load is tried again next time
    modulePromise = p;
  }
  return modulePromise;
}
