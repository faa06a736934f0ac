// check_test.cpp — checking one answer: the lecture example in both forms, points, choices, IFS coverage, unreadable input, offers that follow the attempts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/api.hpp"
#include "ws_test_util.hpp"

namespace t_check_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Checker, StepToleranceIsUsed) {
    Worksheet ws = one_step(matrix_step("R(30)", {{"tolerance", {{"abs", 0.05}, {"rel", 0}}}}));
    json r = check_step(ws, 1, 0, cells({{"0.85", "-0.5", "0"}, {"0.5", "0.85", "0"}, {"0", "0", "1"}}));
    EXPECT_TRUE(r["correct"].get<bool>());
    Worksheet strict = one_step(matrix_step("R(30)"));
    json r2 = check_step(strict, 1, 0, cells({{"0.85", "-0.5", "0"}, {"0.5", "0.85", "0"}, {"0", "0", "1"}}));
    EXPECT_FALSE(r2["correct"].get<bool>());
    EXPECT_EQ(r2["wrong_cells"], json::parse("[[0,0],[1,1]]"));
}

TEST(Checker, NonProjectiveMultipleIsDiagnosedAsScaled) {
    Worksheet ws = one_step(matrix_step("T(3,1)"));
    json r = check_step(ws, 1, 0, cells({{"2", "0", "6"}, {"0", "2", "2"}, {"0", "0", "2"}}));
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_EQ(diag(r), "scaled");
    EXPECT_NE(diag_msg(r).find("2 times"), std::string::npos) << diag_msg(r);
}

// ---- the lecture's example and the reversed order -------------------------------------------------
TEST(Checker, LectureTSIsCorrectInBothForms) {
    Worksheet ws = lecture_ts({{"answer_policy", "expression"}});  // a step that takes expressions as well
    json r = check_step(ws, 1, 0, cells({{"2", "0", "3"}, {"0", "2", "1"}, {"0", "0", "1"}}));
    EXPECT_TRUE(r["correct"].get<bool>());
    // "solve it another way": the other form is offered
    ASSERT_TRUE(r["other_way"].is_object());
    EXPECT_EQ(r["other_way"]["form"], "expression");
    EXPECT_EQ(r["other_way"]["text"], "T(3, 1) S(2, 2)");
    json e = check_step(ws, 1, 0, {{"expression", "T(3,1) S(2,2)"}});
    EXPECT_TRUE(e["correct"].get<bool>());
    EXPECT_EQ(e["other_way"]["form"], "matrix");
    EXPECT_EQ(e["other_way"]["matrix"], json::parse("[[2,0,3],[0,2,1],[0,0,1]]"));
}

TEST(Checker, ReversedOrderSaysWhichIsAppliedFirst) {
    Worksheet ws = lecture_ts({{"answer_policy", "expression"}});
    json r = check_step(ws, 1, 0, cells({{"2", "0", "6"}, {"0", "2", "2"}, {"0", "0", "1"}}));  // ST
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_EQ(diag(r), "reversed_order");
    std::string m = diag_msg(r);
    EXPECT_NE(m.find("reversed"), std::string::npos) << m;
    EXPECT_NE(m.find("translates by (3, 1) first"), std::string::npos) << m;   // what the student did
    EXPECT_NE(m.find("the scale S(2, 2) first"), std::string::npos) << m;      // what is asked
    EXPECT_EQ(r["wrong_cells"], json::parse("[[0,2],[1,2]]"));
    EXPECT_EQ(check_step(ws, 1, 0, {{"expression", "S(2,2) T(3,1)"}})["diagnosis"]["id"], "reversed_order");
}

// ---- one test per diagnosis ------------------------------------------------------------------------
TEST(PointCheck, LectureCornerImages) {
    Worksheet ts = point_ws("T(3,1) S(2,2)", json::array({1, 1}));
    EXPECT_TRUE(check_step(ts, 1, 0, {{"point", {"5", "3"}}})["correct"].get<bool>());
    json wrong = check_step(ts, 1, 0, {{"point", {"8", "4"}}});  // the ST image
    EXPECT_EQ(diag(wrong), "reversed_order");
    Worksheet st = point_ws("S(2,2) T(3,1)", json::array({1, 1}));
    EXPECT_TRUE(check_step(st, 1, 0, {{"point", {8, 4}}})["correct"].get<bool>());
}

TEST(PointCheck, DirectionInsteadOfPoint) {
    Worksheet ws = point_ws("T(3,1) S(2,2)", json::array({1, 1}));
    json r = check_step(ws, 1, 0, {{"point", {"2", "2"}}});  // translation dropped
    EXPECT_EQ(diag(r), "direction_point");
    EXPECT_EQ(r["wrong_coords"], json::parse("[0,1]"));
}

TEST(PointCheck, NotDividedByW) {
    Worksheet ws = point_ws("I", json::array({8, 10, 2}));
    EXPECT_TRUE(check_step(ws, 1, 0, {{"point", {"4", "5"}}})["correct"].get<bool>());
    EXPECT_EQ(diag(check_step(ws, 1, 0, {{"point", {"8", "10"}}})), "no_divide");
}

TEST(PointCheck, HomogeneousUpToScale) {
    Worksheet ws = point_ws("T(3,1)", json::array({1, 2, 0}), true);  // a direction: translation does nothing
    EXPECT_TRUE(check_step(ws, 1, 0, {{"point", {"1", "2", "0"}}})["correct"].get<bool>());
    EXPECT_TRUE(check_step(ws, 1, 0, {{"point", {"2", "4", "0"}}})["correct"].get<bool>());
    EXPECT_FALSE(check_step(ws, 1, 0, {{"point", {"4", "3", "0"}}})["correct"].get<bool>());
}

TEST(PointCheck, SignErrorInOneCoordinate) {
    Worksheet ws = point_ws("T(3,1) S(2,2)", json::array({1, 1}));
    json r = check_step(ws, 1, 0, {{"point", {"5", "-3"}}});
    EXPECT_EQ(diag(r), "sign_error");
    EXPECT_NE(diag_msg(r).find("y coordinate"), std::string::npos);
}

// ---- choice and IFS ----------------------------------------------------------------------------------
TEST(ChoiceCheck, ClassifyAndFeedback) {
    json s = {{"kind", "choice"}, {"title", "c"}, {"prompt", "p"},
              {"options", json::array({{{"id", "rigid"}, {"label", "rigid"}},
                                       {{"id", "similarity"}, {"label", "similarity"}, {"feedback", "More specific?"}}})},
              {"answer", {{"classify", "T(1,2) R(30)"}}}};
    Worksheet ws = one_step(s);
    EXPECT_TRUE(check_step(ws, 1, 0, {{"choice", json::array({"rigid"})}})["correct"].get<bool>());
    json r = check_step(ws, 1, 0, {{"choice", json::array({"similarity"})}});
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_EQ(diag_msg(r), "More specific?");
    EXPECT_EQ(r["wrong_options"], json::parse("[\"similarity\"]"));
}

TEST(ChoiceCheck, MultipleCountsMissingAndWrong) {
    json s = {{"kind", "choice"}, {"title", "c"}, {"prompt", "p"}, {"multiple", true},
              {"options", json::array({{{"id", "lengths"}, {"label", "l"}}, {{"id", "angles"}, {"label", "a"}},
                                       {{"id", "parallel lines"}, {"label", "p"}}, {{"id", "straight lines"}, {"label", "s"}}})},
              {"answer", {{"preserves", "T(1,1) S(2,3)"}}}};
    Worksheet ws = one_step(s);
    EXPECT_TRUE(check_step(ws, 1, 0, {{"choice", {"straight lines", "parallel lines"}}})["correct"].get<bool>());
    json r = check_step(ws, 1, 0, {{"choice", {"angles", "straight lines"}}});
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_EQ(r["missing"], 1);
    EXPECT_EQ(r["wrong_options"], json::parse("[\"angles\"]"));
}

TEST(IfsCheck, SierpinskiByCoverage) {
    json s = {{"kind", "ifs"}, {"title", "i"}, {"prompt", "p"}, {"min_maps", 3}, {"max_maps", 3},
              {"answer", {{"maps", {"S(0.5)", "T(0.5,0) S(0.5)", "T(0.25,0.5) S(0.5)"}}}}};
    Worksheet ws = one_step(s);
    // the same maps in another order and spelling
    json ok = check_step(ws, 1, 0, {{"maps", {"T(0.25,0.5) S(1/2)", "S(0.5)", "S(0.5) T(1,0)"}}});
    EXPECT_TRUE(ok["correct"].get<bool>()) << ok.dump();
    EXPECT_GT(ok["overlap"].get<double>(), 0.9);
    json wrong = check_step(ws, 1, 0, {{"maps", {"S(0.5)", "T(0.5,0) S(0.5)", "T(0.5,0.5) S(0.5)"}}});
    EXPECT_FALSE(wrong["correct"].get<bool>());
    EXPECT_LT(wrong["overlap"].get<double>(), 0.85);
    json grow = check_step(ws, 1, 0, {{"maps", {"S(0.5)", "T(0.5,0) S(0.5)", "S(1.2)"}}});
    EXPECT_EQ(diag(grow), "non_contractive");
    json count = check_step(ws, 1, 0, {{"maps", json::array({"S(0.5)"})}});
    EXPECT_EQ(diag(count), "map_count");
}

// ---- worked solutions ----------------------------------------------------------------------------------
TEST(CheckerInput, UnreadableCellsAreNamed) {
    Worksheet ws = lecture_ts();
    json r = check_step(ws, 1, 0, cells({{"2", "abc", "3"}, {"0", "2", ""}, {"0", "0", "1/0"}}));
    EXPECT_TRUE(r["ok"].get<bool>());
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_TRUE(r["input_error"].get<bool>());
    ASSERT_EQ(r["cell_errors"].size(), 3u);
    EXPECT_EQ(r["cell_errors"][0]["row"], 0);
    EXPECT_EQ(r["cell_errors"][0]["col"], 1);
    EXPECT_EQ(r["cell_errors"][1]["col"], 2);
    EXPECT_EQ(r.dump().find("nan"), std::string::npos);
}

TEST(CheckerInput, BadExpressionGivesColumn) {
    Worksheet ws = lecture_ts({{"answer_policy", "expression"}});
    json r = check_step(ws, 1, 0, {{"expression", "T(3,1) S(2,"}});
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_GT(r["column"].get<int>(), 0);
}

TEST(CheckerInput, StringApiRejectsGarbage) {
    Worksheet ws = lecture_ts();
    std::string text = json({{"id", "t"}, {"title", "t"}, {"section", "t"}, {"steps", {matrix_step("T(3,1)", {{"answer_policy", "expression"}})}}}).dump();
    json bad = json::parse(ws_check(text, 1, 0, "{not json"));
    EXPECT_FALSE(bad["ok"].get<bool>());
    json out_of_range = json::parse(ws_check(text, 1, 7, "{}"));
    EXPECT_FALSE(out_of_range["ok"].get<bool>());
    json wrong_shape = json::parse(ws_check(text, 1, 0, "{\"cells\": [[1,2]]}"));
    EXPECT_FALSE(wrong_shape["correct"].get<bool>());
    json good = json::parse(ws_check(text, 1, 0, "{\"expression\": \"T(3,1)\"}"));
    EXPECT_TRUE(good["correct"].get<bool>());
    json invalid_utf8 = json::parse(ws_check(text, 1, 0, "{\"expression\": \"T(\xC3\x28)\"}", 0), nullptr, false);
    EXPECT_FALSE(invalid_utf8.is_discarded());
}

TEST(CheckerInput, HintAndSolutionOffersFollowAttempts) {
    json step = matrix_step("T(3,1)", {{"hints", {"one", "two"}}});
    Worksheet ws = one_step(step);
    json wrong = cells({{"1", "0", "0"}, {"0", "1", "0"}, {"0", "0", "1"}});
    EXPECT_FALSE(check_step(ws, 1, 0, wrong, 0)["offer_hint"].get<bool>());   // 1st wrong attempt
    EXPECT_TRUE(check_step(ws, 1, 0, wrong, 1)["offer_hint"].get<bool>());    // 2nd (hint_after = 2)
    EXPECT_FALSE(check_step(ws, 1, 0, wrong, 1)["offer_solution"].get<bool>());
    EXPECT_TRUE(check_step(ws, 1, 0, wrong, 2)["offer_solution"].get<bool>());  // 3rd (solution_after = 3)
}
}  // namespace t_check_test
