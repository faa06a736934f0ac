// wasm.js — loads the C++ core (transformlab.mjs + .wasm) once; every figure awaits the same module.
// The module is handed out behind a guard (Proxy) over its functions and the objects its classes make:
// a call that throws a trap (isCoreTrap) marks the instance dead and core-recovery.js (fetched then) loads a fresh one
// and re-shows the view; the error still reaches the caller. Later calls into the dead instance throw
// CoreStoppedError, except delete()/destroy() of its objects, which do nothing (clean unmounting).
// transformlab.mjs is imported when the 2D core is first asked for, so the 3D views (wasm3d.js imports
// guard from here) do not fetch the 2D module's loader.

// A call into an instance discarded after a trap.
export class CoreStoppedError extends Error {
  constructor() {
    super('the lab’s core was restarted after an internal error; this object belonged to the old one');
    this.name = 'CoreStoppedError';
  }
}

// An error from a call into the core after which the instance cannot be trusted.
export function isCoreTrap(err) {
  return err instanceof WebAssembly.RuntimeError || err instanceof RangeError;
}

let modulePromise = null;

const CLEANUP = new Set(['delete', 'destroy']);

// wasm3d.js: the 3D module's own drop (forget it) and load
export function guard(raw, drop = () => { modulePromise = null; }, load = loadCore) {
  const state = { dead: false };
  const trapped = (err) => {
    if (!state.dead && isCoreTrap(err)) {
      state.dead = true;
      drop();   // nobody gets this instance any more
      // the recovery (snapshot, fresh module, view mounted again) is fetched only when a trap happens
      import('./core-recovery.js').then((m) => m.recoverFromTrap(err, load));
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

// The embind module (core bindings and the renderer); the 2D core's numbers are read through core.js.
export function loadCore() {
  if (!modulePromise) {
    const p = import('../transformlab.mjs').then((m) => m.default()).then(guard);
    p.catch(() => { if (modulePromise === p) modulePromise = null; });   // a failed load is tried again next time
    modulePromise = p;
  }
  return modulePromise;
}
