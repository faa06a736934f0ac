// bindings_worksheet.cpp — embind bindings of the worksheet core for the player (web/js/worksheet/).
//
// Design: the player keeps the worksheet file's text (fetched from worksheets/<file>) and passes it
// back on every call; the core parses it each time (files are a few KB, parsing takes well under a
// millisecond) so no C++ object lifetimes cross into JavaScript and nothing can leak. Everything is
// JSON strings in and out, exactly the ws_* API documented in src/core/worksheet/api.hpp (verdicts: verdict.hpp):
//
//   wsLoad(text)                                   -> {"ok":true,"id","title","section","steps"} | {"ok":false,"errors":[{line,message}]}
//   wsInstantiate(text, variant)                   -> the variant (texts substituted, figures, no answers)
//   wsCheck(text, variant, step, answerJson, wrongAttempts) -> verdict, wrong cells, diagnosis, other way
//   wsHints(text, variant, step)                   -> {"ok":true,"hints":[…],"hint_segments":[…]}
//   wsSolution(text, variant, step)                -> the worked solution (products entry by entry)
//
// step is 0-based here (the URL and the UI count from 1). variant arrives as a JS number: anything that
// is not a whole number in 1..2^32-1 is answered with an error JSON instead of being converted silently.
#include <emscripten/bind.h>

#include <cmath>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"

namespace {

// The error JSON used when an argument from JavaScript is unusable ("errors" for load/instantiate
// style answers and "error" for check style ones, so the player reads both the same way).
std::string arg_error(const std::string& message) {
    nlohmann::json j = {{"ok", false}, {"error", message}, {"errors", nlohmann::json::array({{{"line", 0}, {"message", message}}})}};
    return j.dump();
}

// A variant number from JavaScript: a whole number >= 1 that fits in 32 bits.
bool read_variant(double v, std::uint32_t& out) {
    if (!std::isfinite(v) || v < 1 || v > 4294967295.0 || std::floor(v) != v) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
}

bool read_step(double s, int& out) {
    if (!std::isfinite(s) || s < 0 || s > 100000 || std::floor(s) != s) return false;
    out = static_cast<int>(s);
    return true;
}

std::string load(const std::string& text) { return tl::ws::ws_load(text); }

std::string instantiate(const std::string& text, double variant) {
    std::uint32_t v = 0;
    if (!read_variant(variant, v)) return arg_error("variant must be a whole number of at least 1");
    return tl::ws::ws_instantiate(text, v);
}

std::string check(const std::string& text, double variant, double step, const std::string& answer, double attempts) {
    std::uint32_t v = 0;
    int s = 0;
    if (!read_variant(variant, v)) return arg_error("variant must be a whole number of at least 1");
    if (!read_step(step, s)) return arg_error("step must be a whole number of at least 0");
    int a = (std::isfinite(attempts) && attempts > 0) ? static_cast<int>(std::fmin(attempts, 1e6)) : 0;
    return tl::ws::ws_check(text, v, s, answer, a);
}

std::string hints(const std::string& text, double variant, double step) {
    std::uint32_t v = 0;
    int s = 0;
    if (!read_variant(variant, v)) return arg_error("variant must be a whole number of at least 1");
    if (!read_step(step, s)) return arg_error("step must be a whole number of at least 0");
    return tl::ws::ws_hints(text, v, s);
}

std::string solution(const std::string& text, double variant, double step) {
    std::uint32_t v = 0;
    int s = 0;
    if (!read_variant(variant, v)) return arg_error("variant must be a whole number of at least 1");
    if (!read_step(step, s)) return arg_error("step must be a whole number of at least 0");
    return tl::ws::ws_solution(text, v, s);
}

}  // namespace

EMSCRIPTEN_BINDINGS(tl_worksheet) {
    emscripten::function("wsLoad", &load);
    emscripten::function("wsInstantiate", &instantiate);
    emscripten::function("wsCheck", &check);
    emscripten::function("wsHints", &hints);
    emscripten::function("wsSolution", &solution);
}
