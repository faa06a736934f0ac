// core-json.js — the one place where the core's structured results become JS objects. The bindings
// (src/web/bindings_*.cpp) return JSON text built and unit-tested by the C++ core (snake_case keys,
// never NaN: null); bulk buffers (histograms, pixels) come as typed-array views instead.
//   fromCore(text)  the parsed object; a failure is { ok: false, error, code, column }
export function fromCore(text) {
  return JSON.parse(text);
}
