// check_fuzz.cpp — libFuzzer target for the worksheet checker on arbitrary answers (worksheet/check.hpp,
// api.hpp ws_check) against the real worksheets of worksheets/ (read once at start-up from the source
// tree). Input: byte 0 picks the worksheet, byte 1 the variant (0..7: 0 and 7 are out of range on
// purpose), byte 2 the step (-1..8, out of range included), byte 3 the attempts so far (0..3); the rest
// is the answer JSON as the player would send it. Never a crash, hang or sanitizer report; what holds:
//   - the verdict is a JSON object with a boolean "ok" (an "error" when not ok) and, when ok, a known
//     "status", a boolean "correct" that agrees with it, and a non-empty "message";
//   - wrong cells are 0-based cells of the 3x3 grid, every number in the verdict is finite;
//   - the text route ws_check (file text in, JSON text out) says the same as check_step.
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address,undefined by tests/fuzz/CMakeLists.txt
// (TL_SOURCE_DIR names the source tree).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"
#include "worksheet/check.hpp"
#include "worksheet/model.hpp"
#include "fuzz_check.hpp"

namespace {

using fuzzcheck::check;
using fuzzcheck::check_finite;

using nlohmann::json;

// byte 0 of an input indexes this list (the seeds in check_fuzz_regressions/ were made with it: append only)
const char* const kSheets[] = {"classes", "composition", "four-points", "homogeneous", "ifs",
                               "inverses", "rotate-about-point", "what-is-a-transformation"};
constexpr size_t kSheetCount = sizeof(kSheets) / sizeof(kSheets[0]);

struct Sheet {
    std::string text;
    tl::ws::Worksheet ws;
};
std::vector<Sheet> sheets;



}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    for (const char* name : kSheets) {
        const std::string path = std::string(TL_SOURCE_DIR) + "/worksheets/" + name + ".json";
        std::ifstream in(path, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        tl::ws::Loaded l = tl::ws::load_worksheet(ss.str());
        if (!in || !l.ok()) {
            std::fprintf(stderr, "check_fuzz: cannot load %s\n", path.c_str());
            std::abort();
        }
        sheets.push_back({ss.str(), l.ws});
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 4 || size > 1 << 16) return 0;
    const Sheet& sheet = sheets[data[0] % kSheetCount];
    const std::uint32_t variant = data[1] % 8;
    const int step = static_cast<int>(data[2] % 10) - 1;
    const int attempts = data[3] % 4;
    const std::string answer_text(reinterpret_cast<const char*>(data + 4), size - 4);

    const std::string via_text = tl::ws::ws_check(sheet.text, variant, step, answer_text, attempts);
    json v = json::parse(via_text, nullptr, false);
    check(!v.is_discarded() && v.is_object() && v.contains("ok") && v["ok"].is_boolean());
    json answer = json::parse(answer_text, nullptr, false);
    if (answer.is_discarded()) {
        check(!v["ok"].get<bool>() && v.contains("error"));
        return 0;
    }
    json direct = tl::ws::check_step(sheet.ws, variant, step, answer, attempts);
    check(tl::ws::dump(direct) == via_text);
    check_finite(direct);
    if (!v["ok"].get<bool>()) {
        check(v.contains("error") && v["error"].is_string() && !v["error"].get<std::string>().empty());
        return 0;
    }
    check(v.contains("status") && v["status"].is_string());
    const std::string status = v["status"].get<std::string>();
    check(status == "correct" || status == "wrong" || status == "refused" || status == "input_error" ||
          status == "done");
    check(v.contains("correct") && v["correct"].is_boolean());
    check(v["correct"].get<bool>() == (status == "correct" || status == "done"));
    check(v.contains("message") && v["message"].is_string() && !v["message"].get<std::string>().empty());
    if (v.contains("wrong_cells")) {
        check(v["wrong_cells"].is_array());
        for (const auto& c : v["wrong_cells"]) {
            check(c.is_array() && c.size() == 2 && c[0].is_number_integer() && c[1].is_number_integer());
            check(c[0].get<int>() >= 0 && c[0].get<int>() < 3 && c[1].get<int>() >= 0 && c[1].get<int>() < 3);
        }
    }
    return 0;
}
