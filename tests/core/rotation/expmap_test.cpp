// expmap_test.cpp — the exponential map: exp is Rodrigues' formula, log(exp(r)) = r, and the shells
// θ = 0, tiny θ, θ = 180 and just below it answered right, never NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "numbers.hpp"
#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "rotation_test_util.hpp"
#include "transform3d.hpp"

namespace t_expmap_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using tl::test::kSamples;
using tl::test::max_diff;
using tl::test::RandomRotations;

namespace {
using tl::kPi;

// R = cos a I + (1 - cos a) k k^T + sin a [k]x, written out with the standard library's sin/cos
Mat3 rodrigues_ref(double deg, Vec3 k) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    const Mat3 kkT = glm::outerProduct(k, k);
    const Mat3 kx = from_rows({0, -k.z, k.y, k.z, 0, -k.x, -k.y, k.x, 0});
    return c * Mat3(1.0) + (1 - c) * kkT + s * kx;
}
}  // namespace

TEST(ExpMap, ExpIsRodrigues) {
    EXPECT_EQ(max_diff(exp_map(Vec3(0.0)), Mat3(1.0)), 0.0);
    EXPECT_EQ(max_diff(exp_map(Vec3(0, 0, 90)), from_rows({0, -1, 0, 1, 0, 0, 0, 0, 1})), 0.0);   // Rz(90), exact
    EXPECT_EQ(max_diff(exp_map(Vec3(180, 0, 0)), from_rows({1, 0, 0, 0, -1, 0, 0, 0, -1})), 0.0);
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Vec3 k = rr.unit_vector();
        const double deg = rr.uniform(-400, 400);
        const Mat3 m = exp_map(k * deg);
        ASSERT_LT(max_diff(m, rodrigues_ref(deg, k)), 1e-14) << n;
        // the same rotation as the quaternion of that axis and angle
        ASSERT_LT(max_diff(m, to_matrix(quat_axis_angle(k, Angle::deg(deg)))), 1e-14) << n;
        // a rotation: orthonormal, det 1
        ASSERT_LT(max_diff(glm::transpose(m) * m, Mat3(1.0)), 1e-14);
        ASSERT_NEAR(glm::determinant(m), 1.0, 1e-14);
    }
}

TEST(ExpMap, LogOfExpIsTheRotationVector) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Vec3 k = rr.unit_vector();
        const double deg = rr.uniform(1e-3, 179.999);
        const AxisAngle aa = log_map(exp_map(k * deg));
        ASSERT_FALSE(aa.at_zero);
        ASSERT_FALSE(aa.at_pi);
        ASSERT_NEAR(aa.angle_deg, deg, 1e-11) << n;
        ASSERT_LT(glm::length(aa.axis - k), 1e-11) << n << " at " << deg;
        ASSERT_LT(glm::length(aa.rotation_vector_deg - k * deg), 1e-10) << n;
        ASSERT_NEAR(glm::length(aa.axis), 1.0, 1e-15);
    }
}

TEST(ExpMap, LogOfRandomRotationsReproducesThem) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Mat3 m = rr.matrix();
        const AxisAngle aa = log_map(m);
        ASSERT_GE(aa.angle_deg, 0.0);
        ASSERT_LE(aa.angle_deg, 180.0);
        ASSERT_LT(max_diff(exp_map(aa.rotation_vector_deg), m), 1e-14) << n;
    }
}

TEST(ExpMap, ZeroAngle) {
    const AxisAngle aa = log_map(Mat3(1.0));
    EXPECT_TRUE(aa.at_zero);
    EXPECT_FALSE(aa.at_pi);
    EXPECT_EQ(aa.angle_deg, 0.0);
    EXPECT_EQ(aa.axis, Vec3(1, 0, 0));
    EXPECT_EQ(aa.rotation_vector_deg, Vec3(0.0));
    // a product that comes back to the identity up to rounding
    const Mat3 m = exp_map(Vec3(10, 20, 30)) * exp_map(Vec3(-10, -20, -30));
    const AxisAngle bb = log_map(m);
    EXPECT_TRUE(finite3(bb.axis));
    EXPECT_LT(bb.angle_deg, 1e-12);
}

TEST(ExpMap, TinyAngleKeepsItsAxisAndDigits) {
    RandomRotations rr(21);
    for (int n = 0; n < 200; ++n) {
        const Vec3 k = rr.unit_vector();
        for (double deg : {1e-8, 1e-6, 3e-10}) {
            const AxisAngle aa = log_map(exp_map(k * deg));
            ASSERT_FALSE(aa.at_zero);
            ASSERT_NEAR(aa.angle_deg / deg, 1.0, 1e-7) << deg;
            ASSERT_LT(glm::length(aa.axis - k), 1e-6) << deg;
            ASSERT_TRUE(finite3(aa.rotation_vector_deg));
        }
    }
    // acos((tr - 1)/2) would give 0 (or 1.2e-6) here; atan2 keeps the angle
    const AxisAngle aa = log_map(exp_map(Vec3(0, 1e-8, 0)));
    EXPECT_NEAR(aa.angle_deg, 1e-8, 1e-20);
    EXPECT_NEAR(aa.axis.y, 1.0, 1e-15);
}

TEST(ExpMap, HalfTurnExactly) {
    RandomRotations rr(22);
    for (int n = 0; n < 500; ++n) {
        const Vec3 k = rr.unit_vector();
        const AxisAngle aa = log_map(exp_map(k * 180.0));
        ASSERT_TRUE(finite3(aa.axis));
        ASSERT_NEAR(aa.angle_deg, 180.0, 1e-12);
        // the axis up to sign: k and -k are the same half turn
        ASSERT_LT(std::min(glm::length(aa.axis - k), glm::length(aa.axis + k)), 1e-14) << n;
        ASSERT_LT(max_diff(exp_map(aa.rotation_vector_deg), exp_map(k * 180.0)), 1e-14);
        if (aa.at_pi) {
            // the sign fixed: the largest component positive
            const Vec3 a = aa.axis;
            const double big = std::fabs(a.x) >= std::fabs(a.y) && std::fabs(a.x) >= std::fabs(a.z) ? a.x
                               : std::fabs(a.y) >= std::fabs(a.z) ? a.y : a.z;
            ASSERT_GT(big, 0.0);
            ASSERT_EQ(aa.angle_deg, 180.0);
        }
    }
    // the diagonal half turns: exactly at pi, the axis's sign fixed
    const AxisAngle x = log_map(from_rows({1, 0, 0, 0, -1, 0, 0, 0, -1}));
    EXPECT_TRUE(x.at_pi);
    EXPECT_EQ(x.angle_deg, 180.0);
    EXPECT_EQ(x.axis, Vec3(1, 0, 0));
    const AxisAngle neg = log_map(exp_map(Vec3(0, 0, -180)));
    EXPECT_TRUE(neg.at_pi);
    EXPECT_EQ(neg.axis, Vec3(0, 0, 1));
    EXPECT_EQ(neg.rotation_vector_deg, Vec3(0, 0, 180));
    const double h = std::sqrt(0.5);
    const AxisAngle d = log_map(exp_map(Vec3(-h, -h, 0) * 180.0));
    EXPECT_TRUE(d.at_pi);
    EXPECT_NEAR(d.axis.x, h, 1e-15);
    EXPECT_NEAR(d.axis.y, h, 1e-15);
}

TEST(ExpMap, JustBelowAHalfTurnKeepsTheSign) {
    RandomRotations rr(23);
    for (int n = 0; n < 500; ++n) {
        const Vec3 k = rr.unit_vector();
        for (double deg : {180.0 - 1e-7, 179.9, 180.0 - 1e-5}) {
            const AxisAngle aa = log_map(exp_map(k * deg));
            ASSERT_FALSE(aa.at_pi);
            ASSERT_NEAR(aa.angle_deg, deg, 1e-10) << deg;
            ASSERT_LT(glm::length(aa.axis - k), 1e-12) << n << " at " << deg;   // with its sign
        }
    }
}

TEST(ExpMap, NoNaNFromMatricesALittleOffARotation) {
    RandomRotations rr(24);
    for (int n = 0; n < kSamples; ++n) {
        const Vec3 k = rr.unit_vector();
        const double deg = n % 3 == 0 ? 180.0 : (n % 3 == 1 ? 0.0 : rr.uniform(0, 180));
        Mat3 m = exp_map(k * deg);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) set(m, r, c, at(m, r, c) * (1 + rr.uniform(-1e-9, 1e-9)) + rr.uniform(-1e-12, 1e-12));
        const AxisAngle aa = log_map(m);
        ASSERT_TRUE(finite3(aa.axis) && finite3(aa.rotation_vector_deg) && std::isfinite(aa.angle_deg));
        ASSERT_NEAR(glm::length(aa.axis), 1.0, 1e-12);
        ASSERT_LT(max_diff(exp_map(aa.rotation_vector_deg), m), 1e-8) << n;
    }
    for (const Mat3& m : {Mat3(0.0), Mat3(-1.0), Mat3(3.0), from_rows({1, 1, 1, 1, 1, 1, 1, 1, 1}),
                          from_rows({NAN, 0, 0, 0, 1, 0, 0, 0, 1}), from_rows({-1 - 1e-12, 0, 0, 0, -1, 0, 0, 0, 1 + 1e-9})}) {
        const AxisAngle aa = log_map(m);
        ASSERT_TRUE(finite3(aa.axis) && finite3(aa.rotation_vector_deg) && std::isfinite(aa.angle_deg));
    }
    EXPECT_EQ(max_diff(exp_map(Vec3(NAN, 0, 0)), Mat3(1.0)), 0.0);
    EXPECT_EQ(max_diff(exp_map(Vec3(1e-320, 0, 0)), exp_map(Vec3(1e-320, 0, 0))), 0.0);
    EXPECT_TRUE(std::isfinite(at(exp_map(Vec3(1e300, 1e300, 0)), 0, 0)));
}

// One rotation, two spellings: the exponential map and Euler's coordinate rotations agree with the 4x4
// engine's Rodrigues and Rx/Ry/Rz (transform3d.hpp).
TEST(ExpMap, AgreesWithTheFourByFourEngine) {
    RandomRotations rr(25);
    for (int n = 0; n < kSamples; ++n) {
        const Vec3 k = rr.unit_vector();
        const double deg = n % 4 == 0 ? 15.0 * (n % 25) : rr.uniform(-360, 360);
        // (Angle::deg(d).degrees() is d within a few ulps: 1e-15 apart at 300 degrees)
        ASSERT_LT(max_diff(exp_map(k * deg), rodrigues(Angle::deg(deg), k)), 5e-15) << deg;
        const Mat3 axes[3] = {linear_part(rotate_x(Angle::deg(deg))), linear_part(rotate_y(Angle::deg(deg))),
                              linear_part(rotate_z(Angle::deg(deg)))};
        for (int a = 0; a < 3; ++a)
            ASSERT_LT(max_diff(euler_to_matrix(EulerOrder{{a, (a + 1) % 3, a}, true}, {deg, 0, 0}), axes[a]), 1e-15) << deg;
    }
}
}  // namespace t_expmap_test
