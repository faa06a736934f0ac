// worksheet_fuzz.cpp — libFuzzer target for the worksheet loader and its templating (worksheet/model.hpp,
// render.hpp, api.hpp): any bytes as a worksheet file give either a loaded worksheet or problems with a
// message, never a crash, hang or sanitizer report. A worksheet that loads goes on: variants 1 and 2 are
// instantiated, every step's hints and worked solution are rendered. The same bytes are also rendered as
// a text with {{…}} templates (render_text). validate_worksheet is left out: it runs the checker on
// every answer and mistake (seconds per file under ASan, far too slow to fuzz; check_fuzz covers the
// checker, the CLI tests validate every shipped and broken file).
// What holds:
//   - ws_load / ws_instantiate / ws_hints / ws_solution answer valid JSON with a boolean "ok" (dump
//     replaces invalid UTF-8), an error or problem list when not ok;
//   - ws_load's "ok" agrees with load_worksheet, and a problem has a line >= 0 and a message;
//   - no number in any answer is NaN or infinite (nlohmann would print null: no null where a number is);
//   - instantiate is deterministic (the same variant twice gives the same JSON).
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address,undefined by tests/fuzz/CMakeLists.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"
#include "worksheet/solution.hpp"
#include "fuzz_check.hpp"

namespace {

using fuzzcheck::check;
using fuzzcheck::check_finite;

using nlohmann::json;



json answer_of(const std::string& text) {
    json j = json::parse(text, nullptr, false);
    check(!j.is_discarded() && j.is_object() && j.contains("ok") && j["ok"].is_boolean());
    if (!j["ok"].get<bool>()) check(j.contains("errors") || j.contains("error"));
    return j;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 1 << 17) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);

    // the text as a template (prompts, hints): segments or an error, never a crash
    const tl::Params params = {{"tx", 3}, {"ty", -1}, {"s", 0.5}, {"a", 30}};
    std::string err;
    json segs = tl::ws::render_text(text, params, &err);
    check_finite(segs);

    tl::ws::Loaded l = tl::ws::load_worksheet(text);
    json loaded = answer_of(tl::ws::ws_load(text));
    check(loaded["ok"].get<bool>() == l.ok());
    for (const auto& p : l.problems) check(p.line >= 0 && !p.message.empty() && !tl::ws::problem_text(p).empty());
    if (!l.ok()) return 0;
    check_finite(loaded);

    const tl::ws::Worksheet& ws = l.ws;
    for (std::uint32_t variant = 1; variant <= 2; ++variant) {
        json inst = tl::ws::instantiate(ws, variant);
        check_finite(inst);
        check(tl::ws::instantiate(ws, variant) == inst);
        answer_of(tl::ws::ws_instantiate(text, variant));
        for (int step = 0; step < static_cast<int>(ws.steps.size()); ++step) {
            check_finite(tl::ws::hints(ws, variant, step));
            check_finite(tl::ws::solution(ws, variant, step));
        }
    }
    // out-of-range steps and variant 0 are answered, not crashed on
    answer_of(tl::ws::ws_hints(text, 1, static_cast<int>(ws.steps.size())));
    answer_of(tl::ws::ws_solution(text, 0, -1));
    return 0;
}
