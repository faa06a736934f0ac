// decompose3d_test.cpp — the polar decomposition A = R S of a 4x4's linear part, its scale factors and
// translation: R S recomposes to A, R is orthogonal (a reflection flagged when det < 0), scale-free.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "decompose3d.hpp"
#include "report3d.hpp"

namespace t_decompose3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
double diff3(const Mat3& a, const Mat3& b) {
    double d = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(at(a, r, c) - at(b, r, c)));
    return d;
}
double norm3(const Mat3& a) {
    double d = 0;
    for (double v : to_rows(a)) d = std::max(d, std::fabs(v));
    return d;
}
void expect_valid(const Decomposition3& d, const Mat3& a, double eps) {
    EXPECT_LE(diff3(d.polar_r * d.polar_s, a), eps * std::max(1.0, norm3(a)));              // recomposes
    EXPECT_LE(diff3(glm::transpose(d.polar_r) * d.polar_r, Mat3(1.0)), 1e-14);             // orthogonal
    EXPECT_EQ(d.reflection, det3(d.polar_r) < 0);
    EXPECT_NEAR(std::fabs(det3(d.polar_r)), 1.0, 1e-14);
    EXPECT_LE(diff3(d.polar_s, glm::transpose(d.polar_s)), 0.0);                           // exactly symmetric
    EXPECT_GE(d.scale_factors[0], d.scale_factors[1]);
    EXPECT_GE(d.scale_factors[1], d.scale_factors[2]);
    EXPECT_GE(d.scale_factors[2], 0.0);
    for (double v : to_rows(d.polar_s)) EXPECT_FALSE(!std::isfinite(v) || (v == 0 && std::signbit(v)));
}
}  // namespace

TEST(Decompose3d, ScaleThenRotate) {
    const Mat4 m = translate3(4, 5, 6) * rotate_z(Angle::deg(30)) * scale3(1, 2, 3);
    auto d = decompose(m);
    ASSERT_TRUE(d) << d.error();
    expect_valid(*d, linear_part(m), 1e-15);
    EXPECT_NEAR(d->scale_factors[0], 3, 1e-15);
    EXPECT_NEAR(d->scale_factors[1], 2, 1e-15);
    EXPECT_NEAR(d->scale_factors[2], 1, 1e-15);
    EXPECT_LE(diff3(d->polar_r, linear_part(rotate_z(Angle::deg(30)))), 1e-15);
    EXPECT_LE(diff3(d->polar_s, linear_part(scale3(1, 2, 3))), 1e-15);
    EXPECT_FALSE(d->reflection);
    EXPECT_EQ(d->translation, Vec3(4, 5, 6));
    EXPECT_NEAR(d->rotation.angle_deg, 30, 1e-12);  // R's angle and axis
    EXPECT_NEAR(d->rotation.axis.z, 1, 1e-15);
    // U diag V^T is A too
    Mat3 sig(0.0);
    for (int i = 0; i < 3; ++i) set(sig, i, i, d->scale_factors[i]);
    EXPECT_LE(diff3(d->svd_u * sig * glm::transpose(d->svd_v), linear_part(m)), 1e-14);
}

TEST(Decompose3d, ReflectionIsFlagged) {
    const Mat4 m = rotate_x(Angle::deg(20)) * scale3(2, 1, -1);
    auto d = decompose(m);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->reflection);
    EXPECT_NEAR(det3(d->polar_r), -1.0, 1e-14);
    expect_valid(*d, linear_part(m), 1e-15);
    // -R is the rotation named: Rodrigues of (angle, axis) gives it back
    EXPECT_LE(diff3(rodrigues(Angle::deg(d->rotation.angle_deg), d->rotation.axis), d->polar_r * -1.0), 1e-14);
    auto j = decomposition_report(m);
    ASSERT_TRUE(j);
    EXPECT_EQ((*j)["polar"]["reflection"], true);
    ASSERT_EQ((*j)["polar"]["R"].size(), 3u);
    ASSERT_EQ((*j)["scale_factors"].size(), 3u);
    EXPECT_NEAR((*j)["scale_factors"][0].get<double>(), 2, 1e-15);
    ASSERT_EQ((*j)["polar"]["axis"].size(), 3u);
    EXPECT_NEAR((*j)["polar"]["rotation_deg"].get<double>(), d->rotation.angle_deg, 0);
}

TEST(Decompose3d, RandomMapsRecomposeAndAreScaleFree) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int n = 0; n < 200; ++n) {
        Mat3 a(1.0);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) set(a, r, c, u(rng));
        const Mat4 m = from_linear(a, Vec3(u(rng), u(rng), u(rng)));
        auto d = decompose(m);
        ASSERT_TRUE(d);
        expect_valid(*d, a, 1e-14);
        EXPECT_EQ(d->reflection, det3(a) < 0);
        const Mat3 rot = rodrigues(Angle::deg(d->rotation.angle_deg), d->rotation.axis);
        EXPECT_LE(diff3(rot, d->polar_r * (d->reflection ? -1.0 : 1.0)), 1e-12) << n;
        for (double k : {1e-200, 1e200, -3.0}) {
            auto dk = decompose(m * k);  // divided by m33 first: the same decomposition
            ASSERT_TRUE(dk) << k;
            EXPECT_LE(diff3(dk->polar_r, d->polar_r), 1e-12) << n << " k=" << k;
            EXPECT_LE(diff3(dk->polar_s, d->polar_s), 1e-12 * norm3(d->polar_s)) << n << " k=" << k;
            EXPECT_NEAR(dk->translation.x, d->translation.x, 1e-12);
        }
    }
}

TEST(Decompose3d, SingularAndHugeAndTiny) {
    auto flat = decompose(scale3(2, 3, 0));
    ASSERT_TRUE(flat);
    EXPECT_FALSE(flat->reflection);  // a singular A gets a rotation R
    EXPECT_NEAR(det3(flat->polar_r), 1.0, 1e-15);
    expect_valid(*flat, linear_part(scale3(2, 3, 0)), 1e-15);
    EXPECT_EQ(flat->scale_factors[2], 0.0);
    auto line = decompose(from_linear(from_rows({1, 2, 3, 2, 4, 6, 0, 0, 0})));
    ASSERT_TRUE(line);
    expect_valid(*line, from_rows({1, 2, 3, 2, 4, 6, 0, 0, 0}), 1e-14);
    auto zero = decompose(from_linear(Mat3(0.0)));
    ASSERT_TRUE(zero);
    EXPECT_EQ(zero->scale_factors[0], 0.0);
    auto tiny = decompose(scale3(1e-300, 2e-300, 3e-300));
    ASSERT_TRUE(tiny);
    EXPECT_NEAR(tiny->scale_factors[0] / 3e-300, 1, 1e-15);
    auto big = decompose(scale3(1e300));
    ASSERT_TRUE(big);
    EXPECT_NEAR(big->scale_factors[2] / 1e300, 1, 1e-15);
    Mat4 bad(1.0);
    set(bad, 2, 3, NAN);
    auto b = decompose(bad);
    ASSERT_FALSE(b);
    EXPECT_EQ(b.code(), Errc::Invalid);
    // m33 tiny next to the rest: not divided (no overflow), every number finite
    Mat4 over = scale3(1e300);
    set(over, 3, 3, 1e-10);
    auto o = decompose(over);
    ASSERT_TRUE(o);
    EXPECT_TRUE(std::isfinite(o->scale_factors[0]));
}
}  // namespace t_decompose3d_test
