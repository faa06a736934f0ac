// compare_test.cpp — tolerant comparisons: absolute and relative tolerance, cells typed as arithmetic, up to a non-zero factor, directions up to a positive factor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/compare.hpp"
#include "ws_test_util.hpp"

namespace t_compare_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Checker, ToleranceAbsoluteAndRelative) {
    Tolerance t{1e-3, 1e-3};
    EXPECT_TRUE(close(0.7071, std::sqrt(2.0) / 2, t));     // 4 decimals are enough
    EXPECT_FALSE(close(0.71, std::sqrt(2.0) / 2, t));      // 2 are not
    EXPECT_TRUE(close(1000.9, 1000, t));                   // rel part: 1e-3 + 1e-3 * 1000
    EXPECT_FALSE(close(1002.1, 1000, t));
    EXPECT_FALSE(close(NAN, 0, t));
}

TEST(Checker, CellsAcceptFractionsAndFunctions) {
    Worksheet ws = one_step(matrix_step("R(45) S(1, 0.5)"));
    json r = check_step(ws, 1, 0, cells({{"sqrt(2)/2", "-cos(45)/2", "0"}, {"sin(45)", "1/(2*sqrt(2))", "0"}, {"0", "0", "1"}}));
    EXPECT_TRUE(r["correct"].get<bool>()) << r.dump();
}

TEST(Checker, ProjectiveAnswersUpToScale) {
    json step = matrix_step("[1 0 0; 0 1 0; 0.5 0 1]", {{"projective", true}});
    Worksheet ws = one_step(step);
    EXPECT_TRUE(check_step(ws, 1, 0, cells({{"2", "0", "0"}, {"0", "2", "0"}, {"1", "0", "2"}}))["correct"].get<bool>());
    EXPECT_TRUE(check_step(ws, 1, 0, cells({{"-3", "0", "0"}, {"0", "-3", "0"}, {"-1.5", "0", "-3"}}))["correct"].get<bool>());
    json zero = check_step(ws, 1, 0, cells({{"0", "0", "0"}, {"0", "0", "0"}, {"0", "0", "0"}}));
    EXPECT_FALSE(zero["correct"].get<bool>());  // the zero matrix is no multiple
    json off = check_step(ws, 1, 0, cells({{"2", "0", "0"}, {"0", "2", "0"}, {"1", "0", "3"}}));
    EXPECT_FALSE(off["correct"].get<bool>());
    EXPECT_FALSE(off["wrong_cells"].empty());
}


TEST(Compare, ADirectionIsTheSameOnlyUpToAPositiveFactor) {
    const Tolerance tol;
    EXPECT_TRUE(same_direction(Vec3(2, 4, 0), Vec3(1, 2, 0), tol));
    EXPECT_FALSE(same_direction(Vec3(-1, -2, 0), Vec3(1, 2, 0), tol));
    EXPECT_FALSE(same_direction(Vec3(1, 2, 1), Vec3(1, 2, 0), tol));   // a point is not a direction
    EXPECT_FALSE(same_direction(Vec3(0, 0, 0), Vec3(1, 2, 0), tol));
    // a point stays equal up to any non-zero factor
    EXPECT_TRUE(same_point(Vec3(-2, -4, -2), Vec3(1, 2, 1), tol, true));
}

TEST(Compare, TheOppositeDirectionIsDiagnosed) {
    Worksheet ws = point_ws("T(3,1)", json::array({1, 2, 0}), true);
    json r = check_step(ws, 1, 0, {{"point", {"-1", "-2", "0"}}});
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_EQ(diag(r), "opposite_direction");
    EXPECT_NE(diag_msg(r).find("positive factor"), std::string::npos) << diag_msg(r);
    EXPECT_TRUE(check_step(ws, 1, 0, {{"point", {"2", "4", "0"}}})["correct"].get<bool>());
}
}  // namespace t_compare_test
