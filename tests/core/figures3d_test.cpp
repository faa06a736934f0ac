// figures3d_test.cpp — the numbers the Rodrigues and interpolation figures show (figures3d.hpp), checked
// against values worked by hand: a quarter turn about z, a turn about the diagonal, the two ways round.
#include <gtest/gtest.h>

#include <cmath>

#include "figures3d.hpp"

namespace t_figures3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using nlohmann::json;

namespace {
void expect_rows(const json& rows, const std::array<double, 9>& want, double tol = 1e-12) {
    ASSERT_TRUE(rows.is_array()) << rows.dump();
    ASSERT_EQ(rows.size(), 3u);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(rows[r][c].get<double>(), want[3 * r + c], tol) << "entry " << r << "," << c << " of " << rows.dump();
}
void expect_vec(const json& v, double x, double y, double z, double tol = 1e-12) {
    ASSERT_TRUE(v.is_array() && v.size() == 3) << v.dump();
    EXPECT_NEAR(v[0].get<double>(), x, tol) << v.dump();
    EXPECT_NEAR(v[1].get<double>(), y, tol) << v.dump();
    EXPECT_NEAR(v[2].get<double>(), z, tol) << v.dump();
}
const double h = std::sqrt(0.5);
}  // namespace

TEST(Figures3d, RodriguesQuarterTurnAboutZ) {
    const json j = rodrigues_figure(Vec3(0, 0, 2), 90, Vec3(1, 0, 1));
    ASSERT_FALSE(j.contains("error")) << j.dump();
    expect_vec(j["k"], 0, 0, 1);                         // typed (0, 0, 2), shown unit
    expect_vec(j["k_given"], 0, 0, 2);
    expect_rows(j["terms"]["cos"], {0, 0, 0, 0, 0, 0, 0, 0, 0});
    expect_rows(j["terms"]["axis"], {0, 0, 0, 0, 0, 0, 0, 0, 1});
    expect_rows(j["terms"]["cross"], {0, -1, 0, 1, 0, 0, 0, 0, 0});
    expect_rows(j["R"], {0, -1, 0, 1, 0, 0, 0, 0, 1});
    expect_rows(j["sum"], {0, -1, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_LT(j["sum_minus_R"].get<double>(), 1e-12);
    EXPECT_NEAR(j["k_dot_v"].get<double>(), 1, 1e-12);
    expect_vec(j["cos_v"], 0, 0, 0);
    expect_vec(j["axis_v"], 0, 0, 1);                    // the part along k stays
    expect_vec(j["cross_v"], 0, 1, 0);                   // k x v = z x (x + z) = y
    expect_vec(j["Rv"], 0, 1, 1);
    expect_vec(j["vec_sum"], 0, 1, 1);
    EXPECT_NEAR(j["det"].get<double>(), 1, 1e-12);
}

TEST(Figures3d, RodriguesAboutTheDiagonalPermutesTheAxes) {
    // 120 degrees about (1, 1, 1) takes x to y, y to z, z to x
    const json j = rodrigues_figure(Vec3(1, 1, 1), 120, Vec3(1, 0, 0));
    ASSERT_FALSE(j.contains("error")) << j.dump();
    expect_rows(j["R"], {0, 0, 1, 1, 0, 0, 0, 1, 0}, 1e-12);
    expect_vec(j["Rv"], 0, 1, 0, 1e-12);
    const double c = -0.5, s = std::sqrt(3.0) / 2, k = 1 / std::sqrt(3.0);
    expect_rows(j["terms"]["cos"], {c, 0, 0, 0, c, 0, 0, 0, c}, 1e-12);
    const double a = (1 - c) / 3;
    expect_rows(j["terms"]["axis"], {a, a, a, a, a, a, a, a, a}, 1e-12);
    expect_rows(j["terms"]["cross"], {0, -s * k, s * k, s * k, 0, -s * k, -s * k, s * k, 0}, 1e-12);
    EXPECT_LT(j["sum_minus_R"].get<double>(), 1e-12);
}

TEST(Figures3d, RodriguesBadInputNamesTheField) {
    const json zero = rodrigues_figure(Vec3(0, 0, 0), 30, Vec3(1, 0, 0));
    ASSERT_TRUE(zero.contains("error")) << zero.dump();
    EXPECT_EQ(zero["field"], "k");
    EXPECT_EQ(zero["code"], "invalid");
    const json big = rodrigues_figure(Vec3(1, 0, 0), 30, Vec3(1e9, 0, 0));
    EXPECT_EQ(big["field"], "v");
    EXPECT_EQ(big["code"], "range");
    const json ang = rodrigues_figure(Vec3(1, 0, 0), std::nan(""), Vec3(1, 0, 0));
    EXPECT_EQ(ang["field"], "alpha");
    const json inf = rodrigues_figure(Vec3(INFINITY, 0, 0), 30, Vec3(1, 0, 0));
    EXPECT_EQ(inf["field"], "k");
}

TEST(Figures3d, SlerpHalfwayToAQuarterTurn) {
    const json j = slerp_figure(R"({"order":"XYZ","from":{"euler":[0,0,0]},"to":{"euler":[0,0,90]},"t":0.5,"axis":0})");
    ASSERT_FALSE(j.contains("error")) << j.dump();
    EXPECT_NEAR(j["angle"].get<double>(), 90, 1e-9);
    EXPECT_TRUE(j["short_way"].get<bool>());
    EXPECT_NEAR(j["arc_kept"].get<double>(), 90, 1e-9);
    expect_rows(j["slerp"]["matrix"], {h, -h, 0, h, h, 0, 0, 0, 1}, 1e-12);           // Rz(45)
    expect_rows(j["euler"]["matrix"], {h, -h, 0, h, h, 0, 0, 0, 1}, 1e-12);           // one angle moves: the same
    expect_rows(j["mlerp"]["matrix"], {0.5, -0.5, 0, 0.5, 0.5, 0, 0, 0, 1}, 1e-12);   // entrywise: squashed
    EXPECT_NEAR(j["mlerp"]["det"].get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(j["mlerp"]["columns"][0].get<double>(), h, 1e-12);
    EXPECT_NEAR(j["mlerp"]["columns"][2].get<double>(), 1, 1e-12);
    EXPECT_FALSE(j["mlerp"]["rotation"].get<bool>());
    ASSERT_EQ(j["paths"]["slerp"].size(), static_cast<size_t>(kPathSamples + 1));
    expect_vec(j["paths"]["slerp"][0], 1, 0, 0);
    expect_vec(j["paths"]["slerp"][kPathSamples], 0, 1, 0, 1e-12);
    // the matrix-lerp tip goes through the sphere's inside: halfway it is at (0.5, 0.5, 0)
    expect_vec(j["paths"]["mlerp"][kPathSamples / 2], 0.5, 0.5, 0, 1e-12);
}

TEST(Figures3d, SlerpTheOtherQuaternionGoesTheLongWay) {
    const json j = slerp_figure(R"({"order":"XYZ","from":{"quat":[1,0,0,0]},"to":{"euler":[0,0,90]},"t":0.5,"flip":true})");
    ASSERT_FALSE(j.contains("error")) << j.dump();
    EXPECT_FALSE(j["short_way"].get<bool>());
    EXPECT_NEAR(j["angle"].get<double>(), 90, 1e-9);       // the same two orientations
    EXPECT_NEAR(j["arc_kept"].get<double>(), 270, 1e-9);   // keeping -q: three quarters round
    expect_rows(j["slerp"]["matrix"], {h, -h, 0, h, h, 0, 0, 0, 1}, 1e-12);          // slerp still short
    expect_rows(j["slerp_long"]["matrix"], {-h, h, 0, -h, -h, 0, 0, 0, 1}, 1e-12);   // Rz(-135): halfway the long way round
}

TEST(Figures3d, SlerpEulerDiffersFromSlerpWhenTwoAnglesMove) {
    const json j = slerp_figure(R"({"order":"XYZ","from":{"euler":[0,0,0]},"to":{"euler":[90,90,0]},"t":0.5})");
    ASSERT_FALSE(j.contains("error")) << j.dump();
    double diff = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(j["euler"]["matrix"][r][c].get<double>() - j["slerp"]["matrix"][r][c].get<double>()));
    EXPECT_GT(diff, 0.05);
}

TEST(Figures3d, SlerpBadRequestNamesTheField) {
    EXPECT_EQ(slerp_figure("not json")["field"], "request");
    EXPECT_EQ(slerp_figure(R"({"order":"XYY","from":{"euler":[0,0,0]},"to":{"euler":[0,0,0]}})")["field"], "order");
    EXPECT_EQ(slerp_figure(R"({"from":{"quat":[0,0,0,0]},"to":{"euler":[0,0,0]}})")["field"], "from");
    EXPECT_EQ(slerp_figure(R"({"from":{"euler":[0,0,0]},"to":{"euler":[0,1e9,0]}})")["field"], "to");
    EXPECT_EQ(slerp_figure(R"({"from":{"euler":[0,0,0]},"to":{"euler":[0,0,0]},"t":2})")["field"], "t");
    EXPECT_EQ(slerp_figure(R"({"from":{"euler":[0,0,0]},"to":{"euler":[0,0,0]},"axis":5})")["field"], "axis");
    EXPECT_TRUE(slerp_figure(R"({"from":{"euler":[0,0,0]},"to":{"quat":[1,0,0]}})").contains("error"));
}
}  // namespace t_figures3d_test
