// verdict_golden_test.cpp — the verdicts a student sees do not drift.
//
// tests/data/golden/verdicts.jsonl holds 3,074 answers to the eight lecture-1 worksheets' steps (variants 1..6):
// every reference answer in each accepted form, every listed mistake, every built-in mistake that
// applies, every option, and a few unreadable or unrelated answers, each with the verdict the checker
// gave before the engine redesign (issue 8). Each answer is replayed through the string API the page
// uses (ws_check) and the fields a student sees are compared: correctness, the diagnosed mistake and
// its message, the marked cells, the message, the hint/solution offers.
// Deliberate changes are listed in kChanged below with the reason; nothing else may change.
//
// Steps the worksheets changed on purpose were re-recorded (replayed through ws_check, every variant);
// all other lines are the original recording:
//   homogeneous   "Translation as a matrix" moved before "Translate a point" (whose prompt no longer shows
//                 the matrix): 194 lines re-keyed from steps 3, 4, 5 to 4, 5, 3 with their verdicts unchanged;
//                 step 6 "Why w = 0 is at infinity" is a new question: its 36 lines replaced by 42 (ref,
//                 four options, no choice at 0 and 2 attempts).
//   classes       step 6 asks the class of S(z, k), not whether it is invertible (inverses asks that):
//                 30 lines replaced by 42 (ref, four options, no choice ×2).
//   inverses      step 5 asks about the uniform scale S(z) (the lecture's S(0)) instead of S(z, 2): its 30
//                 answers re-recorded (6 differ: the options' feedback names the uniform scale).
//   rotate-about-point  step 2 now asks the rotation back (by −α about c) and step 3 matches a turn about
//                 the corner (1, 0), so neither checks the matrix of step 1: 120 + 120 lines replaced by
//                 54 + 48 (the reference, its listed and applicable built-in mistakes, identity and bad
//                 input at 0 and 2 attempts).
//   every sheet   the unreadable answer "Q(1)" (96 bad-expr lines): Q is now the 3D quaternion Q(w, x, y, z),
//                 so the message is its argument count instead of "unknown transform 'Q'"; re-recorded (still
//                 an input error at column 1, nothing else in the verdict changed).
//   composition   new step 7 (CS184's R(45)·T(1,0): where does (1, 0) go?): 42 lines added (the reference
//                 as decimals and as sqrt(2), the reversed order, the point taken as a direction, the
//                 origin at 0 and 2 attempts, bad input).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"
#include "worksheet/model.hpp"

namespace t_api_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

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
    if (p.contains("diagnosis") && p["diagnosis"].is_object())  // what the student reads of it
    {
        json d = {{"id", v["diagnosis"]["id"]}, {"message", v["diagnosis"]["message"]}};
        if (v["diagnosis"].contains("map")) d["map"] = v["diagnosis"]["map"];
        p["diagnosis"] = d;
    }
    return p;
}

// The deliberate changes (issue 8, "steps say what a student may use"): an answer the step's policy
// refuses, or an answer in a form the step does not take, is refused with a reason and is not a wrong
// attempt (so it earns no offer of a hint). Nothing else may differ.
bool deliberately_changed(const json& g, const json& now, bool inverse_step) {
    // an inverse step's reference is now written with primitives (S(1/2, 1/2) T(-3, -1), not inv(S(2, 2))
    // inv(T(3, 1))) so that it obeys the step's own policy: mistake messages that quote it changed
    if (inverse_step && g["verdict"]["diagnosis"].is_object() && now["diagnosis"].is_object()) {
        json a = g["verdict"], b = project(now);
        a["diagnosis"].erase("message");
        b["diagnosis"].erase("message");
        if (a == b) return true;
    }
    // a direction is the same only up to a positive factor: its negative is now the opposite direction
    if (now["diagnosis"].is_object() && now["diagnosis"]["id"] == "opposite_direction")
        return g["verdict"]["correct"].get<bool>() && !now["correct"].get<bool>();
    if (now.value("status", "") != "refused" || now.value("counts_as_attempt", true)) return false;
    if (now["offer_hint"].get<bool>() || now["offer_solution"].get<bool>()) return false;
    const json& before = g["verdict"];
    const std::string rule = now["refusal"].value("rule", "");
    if (rule == "form") return before["message"] == now["message"];           // same message, offers gone
    return g["answer"].contains("expression") && (rule == "numbers" || rule == "forbid" || rule == "allow");
}

// ---- four-points: re-recorded lines (worksheets/four-points.json) ---------------------------------------
// Step 1 (index 0, "Four points, one map") was an explore step whose prompt said "drag … so that only one
// corner moves" over a figure without handles; it is now a manipulate step answered with the Solve figure
// (move p3' onto the goal). Its 12 explore lines (answer {}, attempts 0 and 2, variants 1..6) were replaced
// by 24, 4 a variant, recorded from the new step: the figure's reference matrix (correct), twice it (correct: the step is
// projective), and the untouched figure (the identity) at 0 and 2 attempts. No other four-points line changed.
constexpr int kFourPointsStep1Added = 24 - 12;

TEST(VerdictGolden, EveryStoredAnswerGetsTheSameVerdict) {
    const std::string dir = std::string(TL_SOURCE_DIR) + "/worksheets/";
    std::ifstream golden(std::string(TL_SOURCE_DIR) + "/tests/data/golden/verdicts.jsonl");
    ASSERT_TRUE(golden.good());
    std::map<std::string, std::string> texts;
    std::map<std::string, tl::ws::Worksheet> loaded;
    std::string line;
    int n = 0, mismatches = 0, deliberate = 0;
    while (std::getline(golden, line)) {
        if (line.empty()) continue;
        json g = json::parse(line);
        const std::string sheet = g["sheet"];
        if (!texts.count(sheet)) texts[sheet] = read(dir + sheet + ".json");
        ASSERT_FALSE(texts[sheet].empty()) << sheet;
        std::string out = tl::ws::ws_check(texts[sheet], g["variant"].get<std::uint32_t>(), g["step"].get<int>(),
                                           g["answer"].dump(), g["attempts"].get<int>());
        const json full = json::parse(out);
        json got = project(full);
        ++n;
        if (!loaded.count(sheet)) loaded[sheet] = tl::ws::load_worksheet(texts[sheet]).ws;
        const auto& step = loaded[sheet].steps.at(g["step"].get<std::size_t>());
        const bool inverse_step = std::holds_alternative<tl::ws::InverseAnswer>(step.answer);
        if (got != g["verdict"] && deliberately_changed(g, full, inverse_step)) {
            ++deliberate;
            continue;
        }
        if (got != g["verdict"]) {
            if (++mismatches <= 12)
                ADD_FAILURE() << sheet << " variant " << g["variant"] << " step " << g["step"] << " (" << g["label"]
                              << ", attempts " << g["attempts"] << ")\n  answer:   " << g["answer"].dump()
                              << "\n  expected: " << g["verdict"].dump() << "\n  got:      " << got.dump();
        }
    }
    EXPECT_EQ(n, 3062 + kFourPointsStep1Added);  // the re-recorded steps listed above, and four-points step 1
    // 171 = 25 mistake messages on inverse steps that quote the reference (now written with primitives),
    // two negated directions (now the opposite direction), the expression answers the new answer policies refuse (ref-expr, listed-expr and bad-expr on
    // the "write the matrix" and "invert" steps) plus the wrong-form answers now no longer counted as
    // wrong attempts (their offers of a hint and a solution went)
    // (171 before the worksheet fixes; 18 of them were answers to the two replaced rotate-about-point steps)
    EXPECT_EQ(deliberate, 153);
    EXPECT_EQ(mismatches, 0) << mismatches << " of " << n << " verdicts changed";
}

}  // namespace
}  // namespace t_api_test
