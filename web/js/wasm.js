// wasm.js — loads the C++ core (transformlab.mjs + .wasm) once; every figure awaits the same module.
import createTransformlab from '../transformlab.mjs';

let modulePromise = null;

// The embind module: core bindings (transforms, expressions, IFS, worksheets) and the renderer.
// The 2D core's numbers are read through core.js (JSON from the core).
export function loadCore() {
  if (!modulePromise) modulePromise = createTransformlab();
  return modulePromise;
}
