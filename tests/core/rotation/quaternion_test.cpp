// quaternion_test.cpp — unit quaternions: Shepperd's matrix -> quaternion, the Hamilton product, inverse,
// rotate, normalize, the double cover, angle_between and slerp/nlerp; properties over seeded random
// rotations and the exact values at the lecture's angles.
#include <gtest/gtest.h>

#include <cmath>

#include "rotation/detail.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "rotation_test_util.hpp"

namespace t_quaternion_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using tl::test::finiteq;
using tl::test::kSamples;
using tl::test::max_diff;
using tl::test::RandomRotations;

namespace {
double qdiff(const Quat& a, const Quat& b) {
    return std::max(std::max(std::fabs(a.w - b.w), std::fabs(a.x - b.x)), std::max(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
Quat neg(const Quat& q) { return Quat{-q.w, -q.x, -q.y, -q.z}; }
const double kS45 = std::sqrt(0.5);
}  // namespace

TEST(Quaternion, FromXyzwReadsTheScalarLast) {
    const Quat q = from_xyzw({0.1, 0.2, 0.3, 0.9});
    EXPECT_EQ(q.w, 0.9);
    EXPECT_EQ(q.x, 0.1);
    EXPECT_EQ(q.y, 0.2);
    EXPECT_EQ(q.z, 0.3);
}

TEST(Quaternion, AxisAngleAtTheLecturesAngles) {
    const Quat q = quat_axis_angle(Vec3(0, 0, 1), Angle::deg(90));
    EXPECT_NEAR(q.w, kS45, 2e-16);
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
    EXPECT_NEAR(q.z, kS45, 2e-16);
    // Rz(90) takes x to y
    const Vec3 v = rotate(q, Vec3(1, 0, 0));
    EXPECT_NEAR(v.x, 0, 1e-15);
    EXPECT_NEAR(v.y, 1, 1e-15);
    EXPECT_NEAR(v.z, 0, 1e-15);
    const Mat3 m = to_matrix(q);
    EXPECT_LT(max_diff(m, from_rows({0, -1, 0, 1, 0, 0, 0, 0, 1})), 1e-15);
    // a half turn about x: (0, 1, 0, 0)
    const Quat h = quat_axis_angle(Vec3(1, 0, 0), Angle::deg(180));
    EXPECT_NEAR(h.w, 0, 1e-15);
    EXPECT_NEAR(h.x, 1, 1e-15);
}

TEST(Quaternion, HamiltonProductOfTheUnits) {
    const Quat i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    const Quat ij = i * j, ji = j * i, ii = i * i, ijk = i * j * k;
    EXPECT_LT(qdiff(ij, k), 1e-300);
    EXPECT_LT(qdiff(ji, neg(k)), 1e-300);
    EXPECT_LT(qdiff(ii, Quat{-1, 0, 0, 0}), 1e-300);
    EXPECT_LT(qdiff(ijk, Quat{-1, 0, 0, 0}), 1e-300);
}

TEST(Quaternion, ProductComposesRotationsRightFirst) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat a = rr.quat(), b = rr.quat();
        // a * b rotates by b, then a: its matrix is A B
        ASSERT_LT(max_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)), 1e-14) << n;
        const Vec3 v = rr.unit_vector();
        const Vec3 w1 = rotate(a * b, v), w2 = rotate(a, rotate(b, v)), w3 = to_matrix(a * b) * v;
        ASSERT_LT(glm::length(w1 - w2), 1e-14) << n;
        ASSERT_LT(glm::length(w1 - w3), 1e-14) << n;
    }
}

TEST(Quaternion, ShepperdRoundTripAndRepresentative) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat q = rr.quat();
        const Mat3 m = to_matrix(q);
        const Quat p = quat_from_matrix(m);
        ASSERT_GE(p.w, 0.0) << n;
        ASSERT_NEAR(norm(p), 1.0, 1e-15) << n;
        ASSERT_TRUE(same_rotation(p, q, 1e-14)) << n;
        ASSERT_LT(max_diff(to_matrix(p), m), 1e-14) << n;
    }
}

TEST(Quaternion, ShepperdIsAccurateNearAHalfTurn) {
    // near 180 degrees the trace is near -1: the largest of x, y, z is taken first, no cancellation
    RandomRotations rr(7);
    for (double deg : {180.0, 180.0 - 1e-7, 179.999, 180.0 - 1e-12}) {
        for (int n = 0; n < 200; ++n) {
            const Vec3 k = rr.unit_vector();
            const Quat q = quat_axis_angle(k, Angle::deg(deg));
            const Quat p = quat_from_matrix(to_matrix(q));
            ASSERT_TRUE(same_rotation(p, q, 1e-15)) << deg << " " << n;
            ASSERT_GE(p.w, 0.0);
        }
    }
    // exactly 180 about x: w = 0 and the printed one has its largest component positive
    const Quat p = quat_from_matrix(from_rows({1, 0, 0, 0, -1, 0, 0, 0, -1}));
    EXPECT_EQ(p.w, 0.0);
    EXPECT_EQ(p.x, 1.0);
    EXPECT_FALSE(std::signbit(p.y));
    const Quat p2 = quat_from_matrix(from_rows({-1, 0, 0, 0, -1, 0, 0, 0, 1}));   // Rz(180)
    EXPECT_EQ(p2.z, 1.0);
    EXPECT_EQ(p2.w, 0.0);
}

TEST(Quaternion, ShepperdIdentityAndExactAngles) {
    const Quat p = quat_from_matrix(Mat3(1.0));
    EXPECT_EQ(p.w, 1.0);
    EXPECT_EQ(p.x, 0.0);
    EXPECT_FALSE(std::signbit(p.x));
    const Quat r = quat_from_matrix(from_rows({1, 0, 0, 0, 0, -1, 0, 1, 0}));   // Rx(90)
    EXPECT_NEAR(r.w, kS45, 2e-16);
    EXPECT_NEAR(r.x, kS45, 2e-16);
    EXPECT_EQ(r.y, 0.0);
    EXPECT_EQ(r.z, 0.0);
}

TEST(Quaternion, QAndMinusQAreTheSameRotation) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat q = rr.quat();
        ASSERT_TRUE(same_rotation(q, neg(q)));
        ASSERT_LT(max_diff(to_matrix(q), to_matrix(neg(q))), 1e-15);
        ASSERT_NEAR(angle_between(q, neg(q)), 0.0, 1e-12);
        const Quat other = rr.quat();
        if (angle_between(q, other) > 1e-6) ASSERT_FALSE(same_rotation(q, other));
    }
}

TEST(Quaternion, ConjugateAndInverse) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat q = rr.quat();
        ASSERT_LT(qdiff(q * conjugate(q), Quat{}), 1e-15);
        // a non-unit quaternion: q* / |q|^2
        const double s = rr.uniform(0.01, 100);
        const Quat big{q.w * s, q.x * s, q.y * s, q.z * s};
        auto inv = inverse(big);
        ASSERT_TRUE(inv.ok());
        ASSERT_LT(qdiff(big * *inv, Quat{}), 1e-14);
        ASSERT_LT(qdiff(*inv * big, Quat{}), 1e-14);
    }
    // far outside the range where |q|^2 fits: still the inverse
    auto tiny = inverse(Quat{1e-200, 0, 1e-200, 0});
    ASSERT_TRUE(tiny.ok());
    EXPECT_NEAR(tiny->w * 1e-200, 0.5, 1e-15);
    EXPECT_NEAR(tiny->y * 1e-200, -0.5, 1e-15);
    auto zero = inverse(Quat{0, 0, 0, 0});
    ASSERT_FALSE(zero.ok());
    EXPECT_EQ(zero.code(), Errc::Invalid);
    EXPECT_FALSE(inverse(Quat{NAN, 0, 0, 0}).ok());
}

TEST(Quaternion, NormalizeRefusesZeroAndNonFinite) {
    auto z = normalize(Quat{0, 0, 0, 0});
    ASSERT_FALSE(z.ok());
    EXPECT_EQ(z.code(), Errc::Invalid);
    EXPECT_EQ(z.error(), "the quaternion (0, 0, 0, 0) is not a rotation");
    EXPECT_FALSE(normalize(Quat{NAN, 1, 0, 0}).ok());
    EXPECT_FALSE(normalize(Quat{1, INFINITY, 0, 0}).ok());
    bool unit = true;
    auto q = normalize(Quat{1, 2, 3, 4}, &unit);
    ASSERT_TRUE(q.ok());
    EXPECT_FALSE(unit);
    EXPECT_NEAR(norm(*q), 1.0, 1e-15);
    EXPECT_NEAR(q->y, 3 / std::sqrt(30.0), 1e-15);
    auto u = normalize(Quat{kS45, 0, kS45, 0}, &unit);
    ASSERT_TRUE(u.ok());
    EXPECT_TRUE(unit);
    // components whose squares underflow or overflow still normalize
    auto small = normalize(Quat{1e-200, 1e-200, 0, 0});
    ASSERT_TRUE(small.ok());
    EXPECT_NEAR(small->w, kS45, 1e-15);
    auto large = normalize(Quat{1e200, 0, 0, -1e200});
    ASSERT_TRUE(large.ok());
    EXPECT_NEAR(large->z, -kS45, 1e-15);
}

TEST(Quaternion, AngleBetweenIsTheRelativeRotationsAngle) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat a = rr.quat(), b = rr.quat();
        const double ang = angle_between(a, b);
        ASSERT_GE(ang, 0.0);
        ASSERT_LE(ang, 180.0);
        const double rel = log_map(to_matrix(conjugate(a) * b)).angle_deg;
        ASSERT_NEAR(ang, rel, 1e-9) << n;
    }
    // accurate for tiny angles (no acos)
    const Quat a = quat_axis_angle(Vec3(0, 1, 0), Angle::deg(10));
    const Quat b = quat_axis_angle(Vec3(0, 1, 0), Angle::deg(10 + 1e-8));
    // (the inputs' own rounding, about 1e-17 in each component, limits the difference to about 1e-13 here;
    // acos of the dot product, 1 - 4e-21, would give 0)
    EXPECT_NEAR(angle_between(a, b), 1e-8, 1e-13);
    EXPECT_NEAR(angle_between(Quat{}, quat_axis_angle(Vec3(0, 1, 0), Angle::deg(1e-8))), 1e-8, 1e-20);
    EXPECT_EQ(angle_between(a, a), 0.0);
    EXPECT_NEAR(angle_between(Quat{}, Quat{0, 1, 0, 0}), 180.0, 1e-12);
}

TEST(Quaternion, SlerpEndpointsUnitNormAndConstantSpeed) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat a = rr.quat(), b = rr.quat();
        ASSERT_TRUE(same_rotation(slerp(a, b, 0), a, 1e-15)) << n;
        ASSERT_TRUE(same_rotation(slerp(a, b, 1), b, 1e-15)) << n;
        const double total = angle_between(a, b);
        const double t1 = rr.uniform(0, 1), t2 = rr.uniform(0, 1);
        const Quat q1 = slerp(a, b, t1), q2 = slerp(a, b, t2);
        ASSERT_NEAR(norm(q1), 1.0, 1e-15);
        ASSERT_NEAR(angle_between(q1, q2), std::fabs(t2 - t1) * total, 1e-9) << n;
        ASSERT_NEAR(angle_between(a, q1), t1 * total, 1e-9) << n;
        // the shorter arc whichever sign b has
        ASSERT_TRUE(same_rotation(slerp(a, neg(b), t1), q1, 1e-14)) << n;
        const Quat nl = nlerp(a, b, t1);
        ASSERT_NEAR(norm(nl), 1.0, 1e-15);
        ASSERT_TRUE(same_rotation(nlerp(a, neg(b), t1), nl, 1e-14));
    }
}

TEST(Quaternion, SlerpLongGoesTheOtherWay) {
    const Quat a{};                                                   // identity
    const Quat b = quat_axis_angle(Vec3(0, 0, 1), Angle::deg(90));   // a quarter turn
    const Quat mid = slerp(a, b, 0.5), mid_long = slerp_long(a, neg(b), 0.5);
    EXPECT_NEAR(angle_between(a, mid), 45.0, 1e-12);
    // -b is the same quarter turn reached by the arc of 360 - 90 degrees: halfway is 135 degrees away
    EXPECT_NEAR(angle_between(a, mid_long), 135.0, 1e-12);
    EXPECT_TRUE(same_rotation(slerp_long(a, neg(b), 1), neg(b), 1e-15));
    // a and -a: every great circle joins them; still unit and no NaN
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
        const Quat q = slerp_long(b, neg(b), t);
        ASSERT_TRUE(finiteq(q));
        ASSERT_NEAR(norm(q), 1.0, 1e-15);
    }
    EXPECT_TRUE(same_rotation(slerp_long(b, neg(b), 1), neg(b), 1e-12));
}

TEST(Quaternion, SlerpOfATinyArcFallsBackWithoutNaN) {
    const Quat a = quat_axis_angle(Vec3(1, 0, 0), Angle::deg(30));
    const Quat b = quat_axis_angle(Vec3(1, 0, 0), Angle::deg(30 + 1e-9));
    for (double t : {0.0, 0.3, 1.0}) {
        const Quat q = slerp(a, b, t);
        ASSERT_TRUE(finiteq(q));
        ASSERT_NEAR(norm(q), 1.0, 1e-15);
        ASSERT_NEAR(angle_between(a, q), t * 1e-9, 1e-13);
    }
    const Quat same = slerp(a, a, 0.5);
    EXPECT_TRUE(same_rotation(same, a, 1e-15));
    EXPECT_TRUE(finiteq(slerp(a, b, NAN)));
}

TEST(Quaternion, RotateMatchesTheMatrix) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Quat q = rr.quat();
        const Vec3 v = rr.unit_vector() * rr.uniform(0.1, 10);
        ASSERT_LT(glm::length(rotate(q, v) - to_matrix(q) * v), 1e-13);
        ASSERT_NEAR(glm::length(rotate(q, v)), glm::length(v), 1e-13);
    }
}

TEST(Quaternion, NoNaNFromOddInputs) {
    // near-singular or slightly non-orthonormal matrices, and the zero matrix: finite unit quaternions
    RandomRotations rr(3);
    for (int n = 0; n < kSamples; ++n) {
        Mat3 m = rr.matrix();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) set(m, r, c, at(m, r, c) * (1 + rr.uniform(-1e-9, 1e-9)));
        const Quat q = quat_from_matrix(m);
        ASSERT_TRUE(finiteq(q));
        ASSERT_NEAR(norm(q), 1.0, 1e-15);
    }
    for (const Mat3& m : {Mat3(0.0), Mat3(-1.0), from_rows({1, 1, 1, 1, 1, 1, 1, 1, 1}),
                          from_rows({1 + 1e-12, 0, 0, 0, -1, 0, 0, 0, -1 - 1e-12})}) {
        const Quat q = quat_from_matrix(m);
        ASSERT_TRUE(finiteq(q));
        ASSERT_TRUE(finite3(rotate(q, Vec3(1, 2, 3))));
    }
    EXPECT_TRUE(finiteq(quat_from_matrix(from_rows({NAN, 0, 0, 0, 1, 0, 0, 0, 1}))));
    EXPECT_TRUE(finiteq(slerp(Quat{0, 0, 0, 0}, Quat{}, 0.5)));
    EXPECT_TRUE(std::isfinite(angle_between(Quat{0, 0, 0, 0}, Quat{})));
}
}  // namespace t_quaternion_test
