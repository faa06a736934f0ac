// projection_figure_test.cpp — the numbers of #fig=projection: P(d) and Pa(d) for one d, the box's images by
// the lecture's formulas, d = ∞ giving Po (and no picture for P(d)), bad d and point refused with the field.
#include <gtest/gtest.h>

#include <cmath>

#include "viewing/projection_figure.hpp"
#include "viewing_test_util.hpp"

namespace t_projection_figure_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl::viewing;
using namespace tl::viewing::vtest;
using nlohmann::json;

namespace {
}  // namespace

TEST(ProjectionFigure, SimpleAndAlternateFollowTheLectureFormulas) {
    for (double d : {0.5, 1.0, 2.5, 7.0, 1000.0}) {
        const json j = projection_figure(d, false, 7);
        ASSERT_FALSE(j.contains("error")) << j;
        expect_clean(j);
        EXPECT_EQ(j["simple"]["matrix"][3], json::array({0, 0, 1 / d, 0}));
        EXPECT_EQ(j["alternate"]["matrix"][2], json::array({0, 0, 0, 0}));
        EXPECT_EQ(j["alternate"]["matrix"][3], json::array({0, 0, 1 / d, 1}));
        EXPECT_EQ(j["alternate"]["name"], "Pa(d)");
        EXPECT_DOUBLE_EQ(j["pa_minus_po"].get<double>(), 1 / d);
        ASSERT_EQ(j["scene"]["points"].size(), 8u);
        ASSERT_EQ(j["scene"]["edges"].size(), 12u);
        for (int i = 0; i < 8; ++i) {
            const double x = j["scene"]["points"][i][0], y = j["scene"]["points"][i][1], z = j["scene"]["points"][i][2];
            const json& s = j["simple"]["image"][i];
            EXPECT_NEAR(s[0].get<double>(), d * x / z, 1e-12);
            EXPECT_NEAR(s[1].get<double>(), d * y / z, 1e-12);
            EXPECT_NEAR(s[2].get<double>(), d, 1e-12);
            const json& a = j["alternate"]["image"][i];
            EXPECT_NEAR(a[0].get<double>(), x / (z / d + 1), 1e-12);
            EXPECT_NEAR(a[1].get<double>(), y / (z / d + 1), 1e-12);
            EXPECT_EQ(a[2].get<double>(), 0);
        }
        const json& p = j["point"];
        EXPECT_EQ(p["object"], json::array({1.5, 1.0, 4.0}));
        EXPECT_NEAR(p["simple"]["image"][0].get<double>(), d * 1.5 / 4, 1e-12);
        EXPECT_NEAR(p["simple"]["clip"][3].get<double>(), 4 / d, 1e-12);
        EXPECT_EQ(j["alternate"]["eye"], json::array({0, 0, -d}));
    }
}

TEST(ProjectionFigure, AtInfinityPaIsPoAndPHasNoPicture) {
    const json j = projection_figure(0, true, 0);
    ASSERT_FALSE(j.contains("error")) << j;
    expect_clean(j);
    EXPECT_TRUE(j["d"].is_null());
    EXPECT_EQ(j["alternate"]["name"], "Po");
    EXPECT_EQ(j["alternate"]["matrix"], json::parse("[[1,0,0,0],[0,1,0,0],[0,0,0,0],[0,0,0,1]]"));
    EXPECT_TRUE(j["alternate"]["eye"].is_null());
    for (int i = 0; i < 8; ++i) {   // orthographic: (x, y, z) -> (x, y, 0)
        EXPECT_EQ(j["alternate"]["image"][i][0], j["scene"]["points"][i][0]);
        EXPECT_EQ(j["alternate"]["image"][i][1], j["scene"]["points"][i][1]);
    }
    EXPECT_TRUE(j["simple"]["image"].is_null());
    EXPECT_TRUE(j["point"]["simple"]["image"].is_null());
    EXPECT_EQ(j["pa_minus_po"], 0);
    // a large d is close to the limit
    const json big = projection_figure(kProjectionFigureMaxD, false, 0);
    for (int i = 0; i < 8; ++i)
        EXPECT_NEAR(big["alternate"]["image"][i][0].get<double>(), j["alternate"]["image"][i][0].get<double>(), 0.01);
}

TEST(ProjectionFigure, BadDAndPointAreRefusedNamingTheField) {
    for (double d : {0.0, -1.0, kProjectionFigureMaxD * 1.01, std::nan(""), HUGE_VAL}) {
        const json j = projection_figure(d, false, 0);
        ASSERT_TRUE(j.contains("error")) << d;
        EXPECT_EQ(j["field"], "d");
        EXPECT_EQ(j["code"], "range");
        expect_clean(j);
    }
    for (int p : {-1, 8}) {
        const json j = projection_figure(1, false, p);
        ASSERT_TRUE(j.contains("error"));
        EXPECT_EQ(j["field"], "point");
    }
}

TEST(DepthFigure, TheCurveIsTheNdcDepthAndTheOrderIsKept) {
    const json j = depth_figure(1, 100, 60, 61);
    ASSERT_FALSE(j.contains("error")) << j;
    expect_clean(j);
    ASSERT_EQ(j["curve"].size(), static_cast<std::size_t>(kDepthFigureSamples));
    EXPECT_DOUBLE_EQ(j["curve"][0][1].get<double>(), -1);   // near -> -1
    EXPECT_NEAR(j["curve"][kDepthFigureSamples - 1][1].get<double>(), 1, 1e-12);   // far -> 1
    EXPECT_NEAR(j["curve"][kDepthFigureSamples - 1][2].get<double>(), 1, 1e-12);
    for (int i = 1; i < kDepthFigureSamples; ++i) {   // monotonic: the order of depths is kept
        EXPECT_GT(j["curve"][i][1].get<double>(), j["curve"][i - 1][1].get<double>());
        const double dist = j["curve"][i][0];   // z_ndc = (f + n)/(f - n) - 2 f n / ((f - n) dist)
        EXPECT_NEAR(j["curve"][i][1].get<double>(), 101.0 / 99 - 200.0 / (99 * dist), 1e-12);
    }
    EXPECT_TRUE(j["order_kept"]);
    EXPECT_LT(j["a"]["z_ndc"].get<double>(), j["b"]["z_ndc"].get<double>());
    // precision is lost toward far: one 24-bit step is longer at b than near the eye
    EXPECT_GT(j["b"]["eye_step_24bit"].get<double>(), depth_figure(1, 100, 2, 3)["a"]["eye_step_24bit"].get<double>() * 100);
}

TEST(DepthFigure, BadNearFarAndPointsAreRefusedNamingTheField) {
    EXPECT_EQ(depth_figure(0, 10, 1, 2)["field"], "near");
    EXPECT_EQ(depth_figure(-1, 10, 1, 2)["field"], "near");
    EXPECT_EQ(depth_figure(2, 2, 2, 2)["field"], "far");
    EXPECT_EQ(depth_figure(1, kDepthFigureMaxFar + 1, 2, 3)["field"], "far");
    EXPECT_EQ(depth_figure(1, 10, 0.5, 2)["field"], "a");
    EXPECT_EQ(depth_figure(1, 10, 2, 11)["field"], "b");
    EXPECT_EQ(depth_figure(1, 10, std::nan(""), 2)["code"], "range");
}
}  // namespace t_projection_figure_test
