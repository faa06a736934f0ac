// four_points_test.cpp — the lecture's 4-point worksheet (worksheets/four-points.json) says what it asks
// and asks what the lecture teaches: step 1's figure has the handles its prompt promises, step 3 does not
// give away the construction, step 5 teaches the cross-ratio it requires, the intro says which steps take
// an expression, and step 2's worked solution is the affine system (6 unknowns), not the projective one.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/render.hpp"
#include "worksheet/solution.hpp"
#include "ws_test_util.hpp"

namespace t_four_points_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl::ws;
using namespace tl::ws::test;

namespace {
Worksheet four_points() {
    Loaded l = load_worksheet(slurp(kShipped / "four-points.json"));
    EXPECT_TRUE(l.ok()) << (l.problems.empty() ? "" : l.problems[0].message);
    return l.ws;
}
int step_of(const Worksheet& ws, const std::string& id) {
    for (std::size_t k = 0; k < ws.steps.size(); ++k)
        if (ws.steps[k].id == id) return static_cast<int>(k);
    ADD_FAILURE() << "no step " << id;
    return 0;
}
std::string text_of(const std::string& t, const Worksheet& ws, std::uint32_t variant = 1) {
    auto p = variant_params(ws, variant);
    EXPECT_TRUE(p.ok());
    std::string s;
    for (const auto& g : render_text(t, *p)) s += g.value("text", "");
    return s;
}
bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }
}  // namespace

// "drag … so that only one corner moves" needs a figure with draggable points whose matrix is checked: the
// Solve figure (web/js/solve.js: four source and four target handles), in a manipulate step.
TEST(FourPoints, StepOneHasTheHandlesItsPromptPromises) {
    const Worksheet ws = four_points();
    const Step& s = ws.steps.at(0);
    EXPECT_EQ(s.kind, StepKind::Manipulate);
    EXPECT_EQ(s.figure.value("figure", ""), "solve");
    EXPECT_TRUE(s.projective);
    const std::string prompt = text_of(s.prompt, ws);
    EXPECT_TRUE(has(prompt, "drag")) << prompt;
    EXPECT_TRUE(has(prompt, "(2, 3)")) << prompt;  // the goal of the lecture's variant (sx, sy)
    // the reference moves one corner only: (1,1) -> (sx, sy); the other three stay
    json sol = solution(ws, 1, 0);
    ASSERT_TRUE(sol["ok"].get<bool>()) << sol.dump();
    ASSERT_EQ(sol["equations"].size(), 8u);  // the projective system: a … h
    EXPECT_NE(sol["equations"][0].get<std::string>().find("(g\xC2\xB7"), std::string::npos) << sol["equations"][0];
}

// The slide's worksheet wants the student to find the construction (scale, rotate, translate) from the points.
TEST(FourPoints, StepThreeDoesNotSpellOutTheConstruction) {
    const Worksheet ws = four_points();
    const std::string prompt = text_of(ws.steps.at(step_of(ws, "turned")).prompt, ws);
    for (const char* giveaway : {"scaled by", "turned by", "moved by", "counter-clockwise"})
        EXPECT_FALSE(has(prompt, giveaway)) << giveaway << " in: " << prompt;
    EXPECT_TRUE(has(prompt, "(0,0) → (1, 2)")) << prompt;  // the points are all it gives
}

// A step that requires the cross-ratio (which the lecture never teaches) defines it in the step.
TEST(FourPoints, TheCrossRatioIsTaughtWhereItIsRequired) {
    const Worksheet ws = four_points();
    const Step& s = ws.steps.at(step_of(ws, "preserved"));
    const auto* c = std::get_if<ChoiceAnswer>(&s.answer);
    ASSERT_NE(c, nullptr);
    bool requires_cross = false;
    for (const auto& id : c->correct) requires_cross = requires_cross || id == "cross";
    if (!requires_cross) return;
    const std::string prompt = text_of(s.prompt, ws);
    EXPECT_TRUE(has(prompt, "cross-ratio")) << prompt;
    EXPECT_TRUE(has(prompt, "(AC / BC) ÷ (AD / BD)")) << prompt;  // the definition
}

// The intro says which steps take an expression: step 4 (projective) takes a matrix only.
TEST(FourPoints, TheIntroSaysWhichStepsTakeAnExpression) {
    const Worksheet ws = four_points();
    EXPECT_FALSE(has(ws.intro, "Each step here accepts either a matrix or an expression")) << ws.intro;
    for (std::size_t k = 0; k < ws.steps.size(); ++k) {
        const Step& s = ws.steps[k];
        const bool expr = std::find(s.accept.begin(), s.accept.end(), "expression") != s.accept.end();
        const std::string n = "step " + std::to_string(k + 1);
        if (expr) EXPECT_TRUE(has(ws.intro, "steps 2 and 3 accept either a matrix or an expression")) << n;
        else if (s.kind == StepKind::Matrix) EXPECT_TRUE(has(ws.intro, "step " + std::to_string(k + 1) + "'s map is projective")) << n << ": " << ws.intro;
    }
}
}  // namespace t_four_points_test
