// euler_test.cpp — Euler angles in the 24 orders (SciPy's conventions): parsing, known matrices, the
// intrinsic/extrinsic duality, round trips of both solutions away from the lock, the lock detected at and
// near the boundary with its one-parameter family, and no NaN from inputs a little off a rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rotation/euler.hpp"
#include "rotation/quaternion.hpp"
#include "rotation_test_util.hpp"

namespace t_euler_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using tl::test::angle_diff;
using tl::test::kSamples;
using tl::test::max_diff;
using tl::test::RandomRotations;

namespace {

EulerOrder order(const std::string& name) {
    auto o = parse_euler_order(name);
    EXPECT_TRUE(o.ok()) << name << ": " << o.error();
    return o.ok() ? *o : EulerOrder{};
}

// The lock value of the middle angle of an order (sign: which of ±90 / 0, 180).
double lock_value(const EulerOrder& o, bool first_kind) {
    if (o.proper()) return first_kind ? 0.0 : 180.0;
    return first_kind ? 90.0 : -90.0;
}

// A random middle angle at least `margin` degrees away from the lock values.
double middle_away(const EulerOrder& o, RandomRotations& rr, double margin) {
    return o.proper() ? rr.uniform(margin, 180 - margin) : rr.uniform(-90 + margin, 90 - margin);
}

void expect_angles(const EulerAngles& got, const EulerAngles& want, double eps, const std::string& what) {
    for (int i = 0; i < 3; ++i) EXPECT_LE(angle_diff(got[i], want[i]), eps) << what << " angle " << i << ": " << got[i] << " vs " << want[i];
}

// euler_to_matrix written out with the reference rotations: SciPy's definition
Mat3 ref_euler(const EulerOrder& o, const EulerAngles& a) {
    const Mat3 r1 = tl::test::ref_axis_rotation(o.axes[0], a[0]), r2 = tl::test::ref_axis_rotation(o.axes[1], a[1]),
               r3 = tl::test::ref_axis_rotation(o.axes[2], a[2]);
    return o.intrinsic ? r1 * r2 * r3 : r3 * r2 * r1;
}

Mat3 R(int axis, double deg) {
    return euler_to_matrix(EulerOrder{{axis, axis == 0 ? 1 : 0, axis}, true}, {deg, 0, 0});
}

}  // namespace

TEST(Euler, ParsesEveryOrderAndItsName) {
    const auto& all = all_euler_orders();
    ASSERT_EQ(all.size(), 24u);
    EXPECT_EQ(all[0].name(), "XYZ");
    EXPECT_EQ(all[12].name(), "xyz");
    std::set<std::string> names;
    for (size_t n = 0; n < all.size(); ++n) {
        const EulerOrder& o = all[n];
        names.insert(o.name());
        EXPECT_EQ(o.intrinsic, n < 12) << o.name();
        EXPECT_EQ(o.proper(), (n % 12) >= 6) << o.name();
        auto p = parse_euler_order(o.name());
        ASSERT_TRUE(p.ok()) << o.name();
        EXPECT_EQ(p->axes, o.axes);
        EXPECT_EQ(p->intrinsic, o.intrinsic);
    }
    EXPECT_EQ(names.size(), 24u);
    const EulerOrder zxz = order("ZXZ");
    EXPECT_EQ(zxz.axes, (std::array<int, 3>{2, 0, 2}));
    EXPECT_TRUE(zxz.proper());
}

TEST(Euler, ParseErrorsNameTheProblem) {
    struct Case { const char* text; int column; const char* part; };
    for (const Case& c : {Case{"XY", -1, "2 characters"}, Case{"XYZX", -1, "4 characters"}, Case{"", -1, "0 characters"},
                          Case{"XYW", 3, "\"W\" at position 3"}, Case{"x1z", 2, "\"1\" at position 2"},
                          Case{"XyZ", -1, "write XYZ (intrinsic) or xyz (extrinsic)"},
                          Case{"XXY", 2, "twice in a row"}, Case{"zyy", 3, "twice in a row"}}) {
        auto r = parse_euler_order(c.text);
        ASSERT_FALSE(r.ok()) << c.text;
        EXPECT_EQ(r.code(), Errc::Invalid);
        EXPECT_EQ(r.column(), c.column) << c.text;
        EXPECT_NE(r.error().find(c.part), std::string::npos) << c.text << ": " << r.error();
    }
}

TEST(Euler, KnownMatricesInSciPysConvention) {
    // intrinsic XYZ (90, 0, 0) = Rx(90): y -> z
    EXPECT_EQ(max_diff(euler_to_matrix(order("XYZ"), {90, 0, 0}), from_rows({1, 0, 0, 0, 0, -1, 0, 1, 0})), 0.0);
    // intrinsic XYZ (90, 90, 0) = Rx(90) Ry(90)
    EXPECT_EQ(max_diff(euler_to_matrix(order("XYZ"), {90, 90, 0}), from_rows({0, 0, 1, 1, 0, 0, 0, 1, 0})), 0.0);
    // extrinsic xyz (90, 90, 0) = Ry(90) Rx(90): about fixed x first
    EXPECT_EQ(max_diff(euler_to_matrix(order("xyz"), {90, 90, 0}), from_rows({0, 1, 0, 0, 0, -1, -1, 0, 0})), 0.0);
    // SciPy: Rotation.from_euler('ZYX', [90, 45, 30], degrees=True) = Rz(90) Ry(45) Rx(30)
    const double c45 = std::sqrt(0.5), c30 = std::sqrt(3.0) / 2;
    const Mat3 want = R(2, 90) * R(1, 45) * R(0, 30);
    EXPECT_LT(max_diff(euler_to_matrix(order("ZYX"), {90, 45, 30}), want), 1e-15);
    // its first row is (cos 90 cos 45, ..., ...) = (0, -cos 30, sin 30): spelled out by hand
    EXPECT_NEAR(at(want, 0, 0), 0, 1e-15);
    EXPECT_NEAR(at(want, 0, 1), -c30, 1e-15);
    EXPECT_NEAR(at(want, 0, 2), 0.5, 1e-15);
    EXPECT_NEAR(at(want, 2, 0), -c45, 1e-15);    // -sin b
    // and as_euler('ZYX') gives the angles back
    expect_angles(matrix_to_euler(want, order("ZYX")).angles, {90, 45, 30}, 1e-12, "ZYX");
    // SciPy: from_rotvec([0, 0, pi/2]).as_euler('zxy') = [90, 0, 0]
    const Mat3 rz90 = from_rows({0, -1, 0, 1, 0, 0, 0, 0, 1});
    expect_angles(matrix_to_euler(rz90, order("zxy")).angles, {90, 0, 0}, 1e-12, "zxy");
    // proper Euler ZXZ (a, b, c) = Rz(a) Rx(b) Rz(c)
    EXPECT_LT(max_diff(euler_to_matrix(order("ZXZ"), {30, 60, 45}), R(2, 30) * R(0, 60) * R(2, 45)), 1e-15);
    // quaternion of XYZ (90, 0, 0): (cos 45, sin 45, 0, 0)
    const Quat q = quat_from_matrix(euler_to_matrix(order("XYZ"), {90, 0, 0}));
    EXPECT_NEAR(q.w, c45, 2e-16);
    EXPECT_NEAR(q.x, c45, 2e-16);
}

TEST(Euler, MatchesTheDefinitionInEveryOrder) {
    RandomRotations rr;
    for (const EulerOrder& o : all_euler_orders())
        for (int n = 0; n < 200; ++n) {
            const EulerAngles a{rr.uniform(-180, 180), rr.uniform(-180, 180), rr.uniform(-180, 180)};
            ASSERT_LT(max_diff(euler_to_matrix(o, a), ref_euler(o, a)), 1e-15) << o.name();
        }
}

TEST(Euler, IntrinsicIsExtrinsicReversed) {
    RandomRotations rr;
    for (const EulerOrder& o : all_euler_orders()) {
        if (!o.intrinsic) continue;
        const EulerOrder rev{{o.axes[2], o.axes[1], o.axes[0]}, false};
        for (int n = 0; n < 200; ++n) {
            const EulerAngles a{rr.uniform(-180, 180), rr.uniform(-180, 180), rr.uniform(-180, 180)};
            ASSERT_LT(max_diff(euler_to_matrix(o, a), euler_to_matrix(rev, {a[2], a[1], a[0]})), 1e-15) << o.name();
        }
    }
}

TEST(Euler, RoundTripOfRandomRotationsInEveryOrder) {
    RandomRotations rr;
    for (int n = 0; n < kSamples; ++n) {
        const Mat3 m = rr.matrix();
        for (const EulerOrder& o : all_euler_orders()) {
            const EulerSolution s = matrix_to_euler(m, o);
            ASSERT_LT(max_diff(euler_to_matrix(o, s.angles), m), 1e-13) << o.name() << " " << n;
            if (s.gimbal_lock) continue;   // probability about 1e-14 per order
            ASSERT_TRUE(s.has_second);
            ASSERT_LT(max_diff(euler_to_matrix(o, s.second), m), 1e-13) << o.name() << " " << n;
            // ranges: middle in [-90, 90] (Tait–Bryan) or [0, 180] (proper), the others in (-180, 180]
            if (o.proper()) {
                ASSERT_GE(s.angles[1], 0.0);
                ASSERT_LE(s.angles[1], 180.0);
            } else {
                ASSERT_GE(s.angles[1], -90.0);
                ASSERT_LE(s.angles[1], 90.0);
            }
            for (int i : {0, 2}) {
                ASSERT_GT(s.angles[i], -180.0);
                ASSERT_LE(s.angles[i], 180.0);
            }
        }
    }
}

TEST(Euler, AnglesInThePrincipalRangeComeBack) {
    RandomRotations rr;
    for (const EulerOrder& o : all_euler_orders()) {
        for (int n = 0; n < kSamples / 4; ++n) {
            const EulerAngles a{rr.uniform(-179.9, 179.9), middle_away(o, rr, 0.01), rr.uniform(-179.9, 179.9)};
            const EulerSolution s = matrix_to_euler(euler_to_matrix(o, a), o);
            ASSERT_FALSE(s.gimbal_lock) << o.name();
            for (int i = 0; i < 3; ++i) ASSERT_LE(angle_diff(s.angles[i], a[i]), 1e-9) << o.name() << " " << i;
            // the second solution is the other triple: (a + 180, 180 - b or -b, c + 180)
            ASSERT_LE(angle_diff(s.second[0], a[0] + 180), 1e-9);
            ASSERT_LE(angle_diff(s.second[1], o.proper() ? -a[1] : 180 - a[1]), 1e-9);
            ASSERT_LE(angle_diff(s.second[2], a[2] + 180), 1e-9);
        }
    }
}

TEST(Euler, GimbalLockAtTheBoundaryAndItsFamily) {
    RandomRotations rr(11);
    for (const EulerOrder& o : all_euler_orders()) {
        for (bool kind : {true, false}) {
            const double lock = lock_value(o, kind);
            for (double off : {0.0, 1e-9, -1e-9}) {
                if (o.proper() && ((lock == 0 && off < 0) || (lock == 180 && off > 0))) continue;
                for (int n = 0; n < 50; ++n) {
                    const EulerAngles a{rr.uniform(-180, 180), lock + off, rr.uniform(-180, 180)};
                    const Mat3 m = ref_euler(o, a);
                    const EulerSolution s = matrix_to_euler(m, o);
                    ASSERT_TRUE(s.gimbal_lock) << o.name() << " middle " << a[1];
                    ASSERT_FALSE(s.has_second);
                    ASSERT_EQ(s.angles[1], lock) << o.name();
                    ASSERT_EQ(s.angles[2], 0.0) << o.name();
                    ASSERT_TRUE(s.lock_sign == 1 || s.lock_sign == -1);
                    // the original triple is in the family: first + sign * third = sum
                    ASSERT_LE(angle_diff(a[0] + s.lock_sign * a[2], s.lock_sum), 1e-7) << o.name();
                    const double eps = off == 0 ? 1e-13 : 1e-10;
                    ASSERT_LT(max_diff(euler_to_matrix(o, s.angles), m), eps) << o.name();
                    for (double first : {-170.0, -45.0, 0.0, 30.0, 123.0, 180.0}) {
                        const EulerAngles f{first, lock, s.lock_sign * (s.lock_sum - first)};
                        ASSERT_LT(max_diff(euler_to_matrix(o, f), m), eps) << o.name() << " first " << first;
                    }
                }
            }
        }
    }
}

TEST(Euler, LockSignsOfTheLecture) {
    // XYZ at b = +90: Rx(a) Ry(90) Rz(c) depends on a + c only; at b = -90 on a - c
    auto s = matrix_to_euler(euler_to_matrix(order("XYZ"), {20, 90, 10}), order("XYZ"));
    ASSERT_TRUE(s.gimbal_lock);
    EXPECT_EQ(s.lock_sign, 1);
    EXPECT_NEAR(s.lock_sum, 30, 1e-12);
    s = matrix_to_euler(euler_to_matrix(order("XYZ"), {20, -90, 10}), order("XYZ"));
    EXPECT_EQ(s.lock_sign, -1);
    EXPECT_NEAR(s.lock_sum, 10, 1e-12);
    // ZYZ at b = 0: a + c; at b = 180: a - c
    s = matrix_to_euler(euler_to_matrix(order("ZYZ"), {50, 0, 20}), order("ZYZ"));
    EXPECT_EQ(s.lock_sign, 1);
    EXPECT_NEAR(s.lock_sum, 70, 1e-12);
    s = matrix_to_euler(euler_to_matrix(order("ZYZ"), {50, 180, 20}), order("ZYZ"));
    EXPECT_EQ(s.lock_sign, -1);
    EXPECT_NEAR(s.lock_sum, 30, 1e-12);
    // extrinsic xyz at b = 90: Rz(c) Ry(90) Rx(a) depends on a - c; reported with c = 0
    s = matrix_to_euler(euler_to_matrix(order("xyz"), {20, 90, 10}), order("xyz"));
    ASSERT_TRUE(s.gimbal_lock);
    EXPECT_EQ(s.lock_sign, -1);
    EXPECT_NEAR(s.lock_sum, 10, 1e-12);
    EXPECT_NEAR(s.angles[0], 10, 1e-12);
    EXPECT_EQ(s.angles[2], 0.0);
}

TEST(Euler, NearTheLockButOutsideTheTolerance) {
    RandomRotations rr(5);
    for (const EulerOrder& o : all_euler_orders()) {
        const double lock = lock_value(o, true);
        const double inward = o.proper() ? 1 : -1;   // from the lock into the principal range
        for (double off : {1e-3, 1e-5, 2e-6}) {
            const EulerAngles a{rr.uniform(-170, 170), lock + inward * off, rr.uniform(-170, 170)};
            // through a product with a rotation and its transpose: the small entries now carry absolute
            // rounding errors of about 1e-16, as in any matrix computed by products (not only relative ones)
            const Mat3 g = rr.matrix();
            const Mat3 m = glm::transpose(g) * (g * ref_euler(o, a));
            const EulerSolution s = matrix_to_euler(m, o);   // default tolerance 1e-6 degrees
            ASSERT_FALSE(s.gimbal_lock) << o.name() << " " << off;
            ASSERT_LT(max_diff(euler_to_matrix(o, s.angles), m), 1e-12) << o.name() << " " << off;
            ASSERT_LT(max_diff(euler_to_matrix(o, s.second), m), 1e-12) << o.name() << " " << off;
            // a wider tolerance counts it as locked, and the family stays within the tolerance
            const EulerSolution wide = matrix_to_euler(m, o, 1e-2);
            ASSERT_TRUE(wide.gimbal_lock) << o.name();
            ASSERT_LT(max_diff(euler_to_matrix(o, wide.angles), m), 2 * off * 3.14159 / 180) << o.name();
        }
    }
}

TEST(Euler, NoNaNFromMatricesALittleOffARotation) {
    RandomRotations rr(9);
    auto finite = [](const EulerSolution& s) {
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(s.angles[i]) || !std::isfinite(s.second[i])) return false;
        return std::isfinite(s.lock_sum) && std::isfinite(s.lock_sign);
    };
    for (int n = 0; n < kSamples / 4; ++n) {
        for (const EulerOrder& o : all_euler_orders()) {
            // at the lock, with entries pushed a little beyond 1 and off orthonormal
            Mat3 m = euler_to_matrix(o, {rr.uniform(-180, 180), lock_value(o, n % 2 == 0), rr.uniform(-180, 180)});
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) set(m, r, c, at(m, r, c) * (1 + rr.uniform(-1e-9, 1e-9)) + rr.uniform(-1e-12, 1e-12));
            const EulerSolution s = matrix_to_euler(m, o);
            ASSERT_TRUE(finite(s)) << o.name();
            ASSERT_TRUE(s.gimbal_lock) << o.name();
            ASSERT_LT(max_diff(euler_to_matrix(o, s.angles), m), 1e-8) << o.name();
        }
    }
    for (const EulerOrder& o : all_euler_orders()) {
        for (const Mat3& m : {Mat3(0.0), Mat3(-1.0), Mat3(2.0), from_rows({1, 1, 1, 1, 1, 1, 1, 1, 1}),
                              from_rows({NAN, 0, 0, 0, 1, 0, 0, 0, 1})}) {
            ASSERT_TRUE(finite(matrix_to_euler(m, o))) << o.name();
            ASSERT_TRUE(finite(matrix_to_euler(m, o, NAN))) << o.name();
        }
    }
}
}  // namespace t_euler_test
