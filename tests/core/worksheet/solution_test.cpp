// solution_test.cpp — worked solutions: products entry by entry, right to left, point multiplications.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/solution.hpp"
#include "ws_test_util.hpp"

namespace t_solution_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Solution, ProductShownEntryByEntry) {
    Worksheet ws = lecture_ts();
    json s = solution(ws, 1, 0);
    ASSERT_TRUE(s["ok"].get<bool>());
    EXPECT_EQ(s["answer"]["matrix"], json::parse("[[2,0,3],[0,2,1],[0,0,1]]"));
    ASSERT_EQ(s["products"].size(), 1u);
    const json& p = s["products"][0];
    EXPECT_EQ(p["left_label"], "T(3, 1)");
    EXPECT_EQ(p["right_label"], "S(2, 2)");
    ASSERT_EQ(p["entries"].size(), 9u);
    EXPECT_EQ(p["entries"][2]["text"], "1\xC2\xB7" "0 + 0\xC2\xB7" "0 + 3\xC2\xB7" "1 = 3");  // row 1, column 3
    EXPECT_EQ(p["entries"][0]["value"], 2);
}

TEST(Solution, ThreeFactorsRightToLeft) {
    Worksheet ws = one_step(matrix_step("T(1,1) R(90) T(-1,-1)"));
    json s = solution(ws, 1, 0);
    ASSERT_EQ(s["products"].size(), 2u);
    EXPECT_EQ(s["products"][0]["right_label"], "T(-1, -1)");  // applied first
    EXPECT_EQ(s["products"][1]["right_label"], "R(90) T(-1, -1)");
    EXPECT_EQ(s["products"][1]["result"], s["answer"]["matrix"]);
}

TEST(Solution, PointStepShowsTheMultiplication) {
    Worksheet ws = point_ws("T(3,1) S(2,2)", json::array({1, 1}));
    json s = solution(ws, 1, 0);
    EXPECT_EQ(s["answer"]["point"], json::parse("[5,3]"));
    EXPECT_EQ(s["point"]["entries"][0]["text"], "x' = 2\xC2\xB7" "1 + 0\xC2\xB7" "1 + 3\xC2\xB7" "1 = 5");
}

// ---- bad input never crashes, never NaN ---------------------------------------------------------------

// A solve step whose map is affine lists the affine system (a … f, 2 equations a pair) even when it gives
// 4 pairs (four-points step 2: the square onto a rectangle); only a projective step lists a … h.
TEST(Solution, AffineSolveWithFourPairsListsTheAffineSystem) {
    json step = {{"kind", "matrix"}, {"title", "m"}, {"prompt", "p"},
                 {"answer", {{"solve", {{"from", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {"to", {{1, 2}, {3, 2}, {3, 5}, {1, 5}}}}}}}};
    json s = solution(one_step(step), 1, 0);
    ASSERT_TRUE(s["ok"].get<bool>()) << s.dump();
    ASSERT_EQ(s["equations"].size(), 8u);
    for (const auto& e : s["equations"]) EXPECT_EQ(e.get<std::string>().find("g\xC2\xB7"), std::string::npos) << e;
    EXPECT_EQ(s["equations"][2], "a\xC2\xB7" "1 + b\xC2\xB7" "0 + c = 3");
    // the same points in a projective step: the 8-unknown system
    step["projective"] = true;
    json p = solution(one_step(step), 1, 0);
    EXPECT_NE(p["equations"][2].get<std::string>().find("(g\xC2\xB7" "1 + h\xC2\xB7" "0 + 1)"), std::string::npos) << p["equations"][2];
    // the shipped worksheet's step 2 (lecture variant): the affine system
    Loaded l = load_worksheet(slurp(kShipped / "four-points.json"));
    ASSERT_TRUE(l.ok());
    json box = solution(l.ws, 1, 1);
    ASSERT_EQ(box["equations"].size(), 8u);
    for (const auto& e : box["equations"]) EXPECT_EQ(e.get<std::string>().find("g\xC2\xB7"), std::string::npos) << e;
    EXPECT_EQ(box["equations"][0], "a\xC2\xB7" "0 + b\xC2\xB7" "0 + c = 1");
}
}  // namespace t_solution_test
