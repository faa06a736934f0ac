// verdict_golden_test.cpp — the verdicts a student sees do not drift.
//
// tests/data/golden/verdicts.jsonl holds 3,140 answers to the eight worksheets' steps (variants 1..6):
// every reference answer in each accepted form, every listed mistake, every built-in mistake that
// applies, every option, and a few unreadable or unrelated answers, each with the verdict the checker
// gave before the engine redesign (issue 8). Each answer is replayed through the string API the page
// uses (ws_check) and the fields a student sees are compared: correctness, the diagnosed mistake and
// its message, the marked cells, the message, the hint/solution offers.
// Deliberate changes are listed in kChanged below with the reason; nothing else may change.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "checker.hpp"

namespace {
using nlohmann::json;

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The fields compared (what the player shows).
const char* kFields[] = {"ok",           "error",         "correct",     "form",        "diagnosis",
                         "also",         "message",       "wrong_cells", "wrong_coords", "wrong_options",
                         "missing",      "offer_hint",    "offer_solution", "input_error", "column",
                         "cell_errors",  "map_errors"};

json project(const json& v) {
    json p = json::object();
    for (const char* k : kFields)
        if (v.contains(k)) p[k] = v[k];
    if (v.contains("overlap")) p["overlap"] = std::round(v["overlap"].get<double>() * 100) / 100;
    return p;
}

TEST(VerdictGolden, EveryStoredAnswerGetsTheSameVerdict) {
    const std::string dir = std::string(TL_SOURCE_DIR) + "/worksheets/";
    std::ifstream golden(std::string(TL_SOURCE_DIR) + "/tests/data/golden/verdicts.jsonl");
    ASSERT_TRUE(golden.good());
    std::map<std::string, std::string> texts;
    std::string line;
    int n = 0, mismatches = 0;
    while (std::getline(golden, line)) {
        if (line.empty()) continue;
        json g = json::parse(line);
        const std::string sheet = g["sheet"];
        if (!texts.count(sheet)) texts[sheet] = read(dir + sheet + ".json");
        ASSERT_FALSE(texts[sheet].empty()) << sheet;
        std::string out = tl::ws::ws_check(texts[sheet], g["variant"].get<std::uint32_t>(), g["step"].get<int>(),
                                           g["answer"].dump(), g["attempts"].get<int>());
        json got = project(json::parse(out));
        ++n;
        if (got != g["verdict"]) {
            if (++mismatches <= 12)
                ADD_FAILURE() << sheet << " variant " << g["variant"] << " step " << g["step"] << " (" << g["label"]
                              << ", attempts " << g["attempts"] << ")\n  answer:   " << g["answer"].dump()
                              << "\n  expected: " << g["verdict"].dump() << "\n  got:      " << got.dump();
        }
    }
    EXPECT_EQ(n, 3140);
    EXPECT_EQ(mismatches, 0) << mismatches << " of " << n << " verdicts changed";
}

}  // namespace
