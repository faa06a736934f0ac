// wasm.js — loads the C++ core (transformlab.mjs + .wasm) once; every figure awaits the same module.
//
// The module handed out is the embind module behind a guard (a Proxy): every call of a module function
// and every object made by one of its classes goes through it. When such a call throws a trap
// (isCoreTrap in core-recovery.js: WebAssembly.RuntimeError, or a RangeError from inside the core), the
// instance is marked dead and core-recovery.js discards it, loads a fresh one (loadCore() then resolves
// with the new module) and re-shows the current view with its inputs. The error is still thrown to the
// caller, which stops what it was doing. A later call into the dead instance throws CoreStoppedError,
// except delete() and destroy() of its objects, which do nothing (their memory went with the instance),
// so a view that is unmounted afterwards cleans up without errors.
import createTransformlab from '../transformlab.mjs';
import { CoreStoppedError, isCoreTrap, recoverFromTrap } from './core-recovery.js';

let modulePromise = null;

const CLEANUP = new Set(['delete', 'destroy']);

// The guarded view of one instance `raw`.
function guard(raw) {
  const state = { dead: false };
  const trapped = (err) => {
    if (!state.dead && isCoreTrap(err)) {
      state.dead = true;
      modulePromise = null;   // nobody gets this instance any more
      recoverFromTrap(err, loadCore);
    }
    return err;
  };
  const call = (fn, self, args) => {
    if (state.dead) throw new CoreStoppedError();
    try {
      return Reflect.apply(fn, self, args);
    } catch (err) {
      throw trapped(err);
    }
  };
  const wrapObject = (obj) => new Proxy(obj, {
    get(target, prop) {
      const v = Reflect.get(target, prop);
      if (typeof v !== 'function') return v;
      if (CLEANUP.has(prop)) return (...args) => (state.dead ? undefined : call(v, target, args));
      return (...args) => call(v, target, args);
    },
  });
  const wrapped = new Map();
  const wrapFunction = (fn) => new Proxy(fn, {
    apply: (target, self, args) => call(target, raw, args),
    construct(target, args) {
      if (state.dead) throw new CoreStoppedError();
      let obj;
      try {
        obj = Reflect.construct(target, args);
      } catch (err) {
        throw trapped(err);
      }
      return wrapObject(obj);
    },
  });
  return new Proxy(raw, {
    get(target, prop) {
      const v = Reflect.get(target, prop);
      if (typeof v !== 'function') return v;
      if (!wrapped.has(prop)) wrapped.set(prop, wrapFunction(v));
      return wrapped.get(prop);
    },
  });
}

// The embind module: core bindings (transforms, expressions, IFS, worksheets) and the renderer.
// The 2D core's numbers are read through core.js (JSON from the core).
export function loadCore() {
  if (!modulePromise) {
    const p = createTransformlab().then(guard);
    p.catch(() => { if (modulePromise === p) modulePromise = null; });   // a failed load is tried again next time
    modulePromise = p;
  }
  return modulePromise;
}
