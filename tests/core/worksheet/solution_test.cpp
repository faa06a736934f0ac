// solution_test.cpp — worked solutions: products entry by entry, right to left, point multiplications.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/solution.hpp"
#include "ws_test_util.hpp"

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
