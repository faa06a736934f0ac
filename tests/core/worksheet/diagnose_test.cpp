// diagnose_test.cpp — naming the mistake: every built-in mistake diagnosed as itself (each with its own test), the author's own, equivalent mistakes listed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/diagnose.hpp"
#include "ws_test_util.hpp"

namespace t_diagnose_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Diagnosis, Transpose) {
    Worksheet ws = one_step(matrix_step("M(1,2,3,4,5,6)"));
    json r = check_step(ws, 1, 0, cells({{"1", "4", "0"}, {"2", "5", "0"}, {"3", "6", "1"}}));
    EXPECT_EQ(diag(r), "transpose");
    EXPECT_NE(diag_msg(r).find("transpose"), std::string::npos);
}

TEST(Diagnosis, InverseInsteadOfTheTransform) {
    Worksheet ws = one_step(matrix_step("T(3,1) S(2,2)"));
    json r = check_step(ws, 1, 0, of_expr("inv(T(3,1) S(2,2))"));
    EXPECT_EQ(diag(r), "inverse");
    EXPECT_NE(diag_msg(r).find("inverse"), std::string::npos);
}

TEST(Diagnosis, DegreesTakenAsRadians) {
    Worksheet ws = one_step(matrix_step("R(30)"));
    // cos(30 rad), sin(30 rad): a calculator in radian mode
    std::string c = std::to_string(std::cos(30.0)), s = std::to_string(std::sin(30.0));
    json r = check_step(ws, 1, 0, cells({{c, "-" + s, "0"}, {s, c, "0"}, {"0", "0", "1"}}));
    EXPECT_EQ(diag(r), "degrees_radians");
    EXPECT_NE(diag_msg(r).find("radian"), std::string::npos);
}

TEST(Diagnosis, RadiansTakenAsDegrees) {
    Worksheet ws = one_step(matrix_step("R(pi/6 rad)", {{"answer_policy", "expression"}}));
    json r = check_step(ws, 1, 0, {{"expression", "R(pi/6)"}});  // pi/6 read as degrees
    EXPECT_EQ(diag(r), "degrees_radians");
    EXPECT_NE(diag_msg(r).find("given in radians"), std::string::npos) << diag_msg(r);
}

TEST(Diagnosis, RotationInTheWrongDirection) {
    Worksheet ws = one_step(matrix_step("T(1,2) R(30)"));
    json r = check_step(ws, 1, 0, of_expr("T(1,2) R(-30)"));
    EXPECT_EQ(diag(r), "wrong_direction");
    EXPECT_NE(diag_msg(r).find("counter-clockwise"), std::string::npos);
}

TEST(Diagnosis, TranslationInTheBottomRow) {
    Worksheet ws = one_step(matrix_step("T(3,1) R(90)"));
    // row-vector convention: the linear part as is, the translation in the bottom row
    json r = check_step(ws, 1, 0, cells({{"0", "-1", "0"}, {"1", "0", "0"}, {"3", "1", "1"}}));
    EXPECT_EQ(diag(r), "row_vector");
    EXPECT_NE(diag_msg(r).find("bottom row"), std::string::npos);
}

TEST(Diagnosis, MissingOrWrongHomogeneousRow) {
    Worksheet ws = one_step(matrix_step("T(3,1) S(2,2)"));
    json missing = check_step(ws, 1, 0, cells({{"2", "0", "3"}, {"0", "2", "1"}, {"0", "0", "0"}}));
    EXPECT_EQ(diag(missing), "homogeneous_row");
    EXPECT_NE(diag_msg(missing).find("missing"), std::string::npos);
    json wrong = check_step(ws, 1, 0, cells({{"2", "0", "3"}, {"0", "2", "1"}, {"1", "1", "1"}}));
    EXPECT_EQ(diag(wrong), "homogeneous_row");
    EXPECT_NE(diag_msg(wrong).find("0 0 1"), std::string::npos);
    EXPECT_EQ(wrong["wrong_cells"], json::parse("[[2,0],[2,1]]"));
}

TEST(Diagnosis, SignErrorNamesTheCell) {
    Worksheet ws = one_step(matrix_step("T(3,1) S(2,2)"));
    json r = check_step(ws, 1, 0, cells({{"2", "0", "-3"}, {"0", "2", "1"}, {"0", "0", "1"}}));
    EXPECT_EQ(diag(r), "sign_error");
    EXPECT_NE(diag_msg(r).find("row 1, column 3"), std::string::npos) << diag_msg(r);
    EXPECT_EQ(r["wrong_cells"], json::parse("[[0,2]]"));
}

TEST(Diagnosis, MissingFactor) {
    Worksheet ws = one_step(matrix_step("T(1,1) R(90) S(2,3)"));
    json r = check_step(ws, 1, 0, of_expr("T(1,1) S(2,3)"));
    EXPECT_EQ(diag(r), "missing_factor");
    EXPECT_NE(diag_msg(r).find("R(90)"), std::string::npos) << diag_msg(r);
}

TEST(Diagnosis, CustomMistakeWithItsOwnMessage) {
    json step = matrix_step("T(cx,cy) R(90) T(-cx,-cy)",
                            {{"answer_policy", "expression"},
                             {"mistakes", json::array({{{"id", "about_origin"}, {"answer", "R(90)"},
                                                        {"message", "You turned about the origin, not ({{cx}}, {{cy}})."}}})}});
    Worksheet ws = one_step(step, json::array({{{"name", "cx"}, {"lecture", 1}}, {{"name", "cy"}, {"lecture", 2}}}));
    json r = check_step(ws, 1, 0, {{"expression", "R(90)"}});
    EXPECT_EQ(diag(r), "about_origin");
    EXPECT_EQ(diag_msg(r), "You turned about the origin, not (1, 2).");
}

TEST(Diagnosis, EquivalentMistakesAreAllListed) {
    // for a pure rotation, the wrong direction IS the inverse: the specific message is shown, the other listed
    Worksheet ws = one_step(matrix_step("R(30)"));
    json r = check_step(ws, 1, 0, of_expr("R(-30)"));
    EXPECT_EQ(diag(r), "wrong_direction");
    EXPECT_NE(std::find(r["also"].begin(), r["also"].end(), "inverse"), r["also"].end()) << r.dump();
}

TEST(Diagnosis, UnknownWrongAnswerHasNoDiagnosis) {
    Worksheet ws = lecture_ts();
    json r = check_step(ws, 1, 0, cells({{"7", "1", "3"}, {"0", "5", "1"}, {"0", "0", "1"}}));
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_TRUE(r["diagnosis"].is_null());
    EXPECT_EQ(r["wrong_cells"].size(), 3u);
}
}  // namespace t_diagnose_test
