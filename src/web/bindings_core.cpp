// bindings_core.cpp — embind bindings of the 2D transform core (src/core/report2d.hpp: tl::api2d).
//
// Design note (the result convention of every binding file)
//   * Structured results cross as JSON TEXT produced by the core: each function here returns the string of
//     a tl::api2d function, which builds it with nlohmann::json from the same report functions the native
//     tool's --json prints (transform_report, classify_report, image_report, decomposition_report,
//     solve_report, error_json in report2d.cpp, tested natively in tests/core/report2d_test.cpp). Bulk
//     buffers (point clouds, histograms, meshes) cross as typed-array views instead (bindings_ifs.cpp).
//     Why: one JSON shape per answer for the CLI and the page, tested without a browser; no embind value
//     types or emscripten::val building in C++, so the binding is marshalling only; errors are data
//     ({"error", "code", "column"}), never exceptions (catching is off in wasm).
//   * Arguments cross as JSON text too (a matrix: an array of 9 numbers, rows first; pairs:
//     [[x, y, u, v], ...]); plain numbers stay numbers.
//   * Keys: the JSON keeps the CLI's snake_case keys and nested rows (`matrix[0][2]` is the x translation).
//     The page reads them through web/js/core.js, which JSON.parses and maps them, in ONE place, to the
//     camelCase objects the figures have always used ({ ok, matrix: [9 numbers], error, column }, isRigid,
//     atInfinity, polarQ, ...). So the mapping is in core.js, not here.
//
// API (module functions; all return JSON text except formatNumber and normalizeTransform)
//   evalTransform(text)  evalNumber(text)  det(M)  compose(first, then)  invert(M)  applyHomogeneous(M, x, y, w)
//   classify(M)  decompose(M)  solve(pairs)                            M, first, then, pairs: JSON text
//   normalizeTransform(text) -> canonical spelling ("" when it does not parse)
//   formatNumber(x)          -> shortest round-tripping decimal (the machine spelling used in expressions)
//   debugTrap()              TEST HOOK, not for the page: executes a wasm trap (__builtin_trap, the
//                            "unreachable" instruction), so the browser tests can check that the page
//                            recovers from a trap in the core (web/js/core-recovery.js) now that no known
//                            input causes one. It reads and changes no state.
#include <emscripten/bind.h>

#include <string>

#include "expr.hpp"
#include "report2d.hpp"

namespace {

std::string normalizeTransform(const std::string& text) { return tl::normalize_transform(text); }
std::string formatNumber(double v) { return tl::format_number(v); }
[[noreturn]] void debugTrap() { __builtin_trap(); }

}  // namespace

EMSCRIPTEN_BINDINGS(tl_core_2d) {
    emscripten::function("evalTransformJson", &tl::api2d::eval_transform);
    emscripten::function("evalNumberJson", &tl::api2d::eval_number);
    emscripten::function("detJson", &tl::api2d::det);
    emscripten::function("composeJson", &tl::api2d::compose);
    emscripten::function("invertJson", &tl::api2d::invert);
    emscripten::function("applyJson", &tl::api2d::apply);
    emscripten::function("classifyJson", &tl::api2d::classify);
    emscripten::function("decomposeJson", &tl::api2d::decompose);
    emscripten::function("solveJson", &tl::api2d::solve);
    emscripten::function("normalizeTransform", &normalizeTransform);
    emscripten::function("formatNumber", &formatNumber);
    emscripten::function("debugTrap", &debugTrap);  // test hook (see the API list above)
}
