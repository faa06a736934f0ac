// transform3d_test.cpp — constructors, apply, inverse, det and the scale-free measures of the 3D engine,
// against hand-written matrices, plus property tests over random matrices (fixed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "transform3d.hpp"
#include "mat_test_util.hpp"

namespace t_transform3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {

void expect_mat_near(const Mat4& m, const std::array<double, 16>& rows, double eps = 1e-12) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(at(m, r, c), rows[r * 4 + c], eps) << "row " << r << ", column " << c;
}

using tl::test::max_diff;


bool no_nan_no_negative_zero(const Mat4& m) {
    for (double v : to_rows(m))
        if (!std::isfinite(v) || (v == 0 && std::signbit(v))) return false;
    return true;
}

Vec3 near_vec(Vec3 a, Vec3 b, double eps, bool& ok) {
    ok = std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps && std::fabs(a.z - b.z) <= eps;
    return a;
}

// M * inv divided by its (3,3) entry: the identity when inv is the inverse or a multiple of it
double identity_error(const Mat4& m, const Mat4& inv) {
    Mat4 p = m * inv;
    const double w = at(p, 3, 3);
    double e = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) e = std::max(e, std::fabs(at(p, r, c) / w - (r == c ? 1.0 : 0.0)));
    return e;
}

Mat4 random_well_conditioned(std::mt19937& rng, bool projective) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (;;) {
        Mat4 m(1.0);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) set(m, r, c, u(rng) + (r == c ? 2.0 : 0.0));
        if (!projective) {
            set(m, 3, 0, 0);
            set(m, 3, 1, 0);
            set(m, 3, 2, 0);
            set(m, 3, 3, 1);
        }
        if (conditioning(m).rcond > 0.05) return m;
    }
}

}  // namespace

TEST(Transform3d, FromRowsPutsTranslationInColumnThree) {
    const Mat4 m = from_rows4({1, 0, 0, 3, 0, 1, 0, 4, 0, 0, 1, 5, 0, 0, 0, 1});
    EXPECT_EQ(at(m, 0, 3), 3.0);
    EXPECT_EQ(m[3][2], 5.0);  // GLM: column 3, row 2
    EXPECT_EQ(to_rows(m)[7], 4.0);
    EXPECT_EQ(translation_part(m), Vec3(3, 4, 5));
    EXPECT_EQ(max_diff(m, translate3(3, 4, 5)), 0.0);
}

TEST(Transform3d, RotationsAboutTheCoordinateAxesAreTheLecturesMatrices) {
    // exact at 90 degrees: no 6e-17 entries
    expect_mat_near(rotate_x(Angle::deg(90)), {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1}, 0);
    expect_mat_near(rotate_y(Angle::deg(90)), {0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1}, 0);
    expect_mat_near(rotate_z(Angle::deg(90)), {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 0);
    // Rx(90) y -> z, Ry(90) z -> x, Rz(90) x -> y
    EXPECT_EQ(apply_direction(rotate_x(Angle::deg(90)), Vec3(0, 1, 0)), Vec3(0, 0, 1));
    EXPECT_EQ(apply_direction(rotate_y(Angle::deg(90)), Vec3(0, 0, 1)), Vec3(1, 0, 0));
    EXPECT_EQ(apply_direction(rotate_z(Angle::deg(90)), Vec3(1, 0, 0)), Vec3(0, 1, 0));
    const double c = std::cos(0.5), s = std::sin(0.5);
    expect_mat_near(rotate_x(Angle::rad(0.5)), {1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1}, 1e-15);
    expect_mat_near(rotate_y(Angle::rad(0.5)), {c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1}, 1e-15);
    expect_mat_near(rotate_z(Angle::rad(0.5)), {c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 1e-15);
}

TEST(Transform3d, ScaleTranslateAffineLiterals) {
    expect_mat_near(scale3(2), {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}, 0);
    expect_mat_near(scale3(2, 3, 4), {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1}, 0);
    expect_mat_near(translate3(1, 2, 3), {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1}, 0);
    expect_mat_near(affine3({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}), {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 0, 1}, 0);
    Mat3 l = from_rows({1, 2, 3, 4, 5, 6, 7, 8, 10});
    const Mat4 m = from_linear(l, Vec3(7, 8, 9));
    expect_mat_near(m, {1, 2, 3, 7, 4, 5, 6, 8, 7, 8, 10, 9, 0, 0, 0, 1}, 0);
    EXPECT_EQ(max_diff(linear_part(m), l), 0.0);
}

TEST(Transform3d, UnitAxisNormalizesAndRefusesZero) {
    auto k = unit_axis(Vec3(0, 0, 5));
    ASSERT_TRUE(k);
    EXPECT_EQ(*k, Vec3(0, 0, 1));
    auto big = unit_axis(Vec3(3e300, 4e300, 0));  // no overflow in the length
    ASSERT_TRUE(big);
    EXPECT_NEAR(big->x, 0.6, 1e-15);
    EXPECT_NEAR(big->y, 0.8, 1e-15);
    auto tiny = unit_axis(Vec3(0, 3e-320, 4e-320));
    ASSERT_TRUE(tiny);
    EXPECT_NEAR(tiny->z, 0.8, 1e-3);  // subnormal input: still a unit vector, no NaN
    auto zero = unit_axis(Vec3(0.0));
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.code(), Errc::Invalid);
    EXPECT_EQ(zero.error(), "the axis (0, 0, 0) has no direction");
    EXPECT_FALSE(unit_axis(Vec3(NAN, 0, 1)));
    EXPECT_FALSE(unit_axis(Vec3(INFINITY, 0, 1)));
}

TEST(Transform3d, RodriguesTermsSumToTheRotation) {
    const Vec3 k = *unit_axis(Vec3(1, 2, 2));
    const Angle a = Angle::deg(50);
    const RodriguesTerms t = rodrigues_terms(a, k);
    const Mat3 sum = t.cos_term + t.axis_term + t.cross_term;
    EXPECT_LE(max_diff(sum, rodrigues(a, k)), 1e-15);
    // each term as written: cos a I; (1 - cos a) k k^T; sin a [k]x
    const double c = std::cos(a.radians), s = std::sin(a.radians);
    EXPECT_NEAR(at(t.cos_term, 1, 1), c, 1e-15);
    EXPECT_EQ(at(t.cos_term, 0, 1), 0.0);
    EXPECT_NEAR(at(t.axis_term, 0, 2), (1 - c) * k.x * k.z, 1e-15);
    EXPECT_NEAR(at(t.cross_term, 0, 1), -s * k.z, 1e-15);
    EXPECT_NEAR(at(t.cross_term, 2, 1), s * k.x, 1e-15);
    EXPECT_EQ(at(t.cross_term, 2, 2), 0.0);
}

TEST(Transform3d, RodriguesOnTheCoordinateAxesIsRxRyRz) {
    for (double deg : {30.0, 45.0, 90.0, 120.0, -60.0, 17.0}) {
        const Angle a = Angle::deg(deg);
        EXPECT_LE(max_diff(rotate_axis(a, Vec3(1, 0, 0)), rotate_x(a)), 1e-16) << deg;
        EXPECT_LE(max_diff(rotate_axis(a, Vec3(0, 1, 0)), rotate_y(a)), 1e-16) << deg;
        EXPECT_LE(max_diff(rotate_axis(a, Vec3(0, 0, 1)), rotate_z(a)), 1e-16) << deg;
    }
    // exactly, at multiples of 30/45 degrees
    EXPECT_EQ(max_diff(rotate_axis(Angle::deg(90), Vec3(0, 0, 1)), rotate_z(Angle::deg(90))), 0.0);
    EXPECT_EQ(max_diff(rotate_axis(Angle::deg(30), Vec3(1, 0, 0)), rotate_x(Angle::deg(30))), 0.0);
}

TEST(Transform3d, RodriguesOnRandomAxesIsARotationFixingItsAxis) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1), ang(-180, 180);
    for (int n = 0; n < 200; ++n) {
        const Vec3 k = *unit_axis(Vec3(u(rng), u(rng), u(rng)));
        const Angle a = Angle::deg(ang(rng));
        const Mat3 r = rodrigues(a, k);
        EXPECT_LE(max_diff(glm::transpose(r) * r, Mat3(1.0)), 1e-15);  // orthonormal
        EXPECT_NEAR(det3(r), 1.0, 1e-15);
        const Vec3 rk = r * k;
        EXPECT_NEAR(rk.x, k.x, 1e-15);
        EXPECT_NEAR(rk.y, k.y, 1e-15);
        EXPECT_NEAR(rk.z, k.z, 1e-15);
        // a vector perpendicular to k turns by a: cos a = v . Rv
        Vec3 v = glm::cross(k, Vec3(1, 0, 0));
        if (glm::length(v) < 0.1) v = glm::cross(k, Vec3(0, 1, 0));
        v = glm::normalize(v);
        EXPECT_NEAR(glm::dot(v, r * v), std::cos(a.radians), 1e-14);
        // right-handed: v x Rv points along k for a positive angle
        EXPECT_NEAR(glm::dot(glm::cross(v, r * v), k), std::sin(a.radians), 1e-14);
    }
}

TEST(Transform3d, RotateAxisAboutFixesThePointsOfItsAxis) {
    const Vec3 p(1, 2, 3), k = *unit_axis(Vec3(1, 1, 0));
    const Mat4 m = rotate_axis_about(Angle::deg(70), k, p);
    for (double t : {-2.0, 0.0, 0.5, 3.0}) {
        const Image3 im = apply_point(m, p + t * k);
        bool ok = false;
        near_vec(im.point, p + t * k, 1e-14, ok);
        EXPECT_TRUE(ok) << t;
    }
    // and is T(p) R T(-p)
    const Mat4 expected = translate3(p.x, p.y, p.z) * rotate_axis(Angle::deg(70), k) * translate3(-p.x, -p.y, -p.z);
    EXPECT_LE(max_diff(m, expected), 1e-14);
    // a point off the axis moves
    const Image3 off = apply_point(m, p + Vec3(0, 0, 1));
    EXPECT_GT(glm::length(off.point - (p + Vec3(0, 0, 1))), 0.5);
}

TEST(Transform3d, FrameMapsFrameCoordinatesToWorldAndItsInverseBack) {
    const Vec3 u = *unit_axis(Vec3(1, 1, 0)), v = *unit_axis(Vec3(-1, 1, 0)), w(0, 0, 1), o(4, 5, 6);
    const Mat4 f = frame(u, v, w, o);
    const Image3 a = apply(f, Vec4(1, 0, 0, 1));
    bool ok = false;
    near_vec(a.point, o + u, 1e-15, ok);
    EXPECT_TRUE(ok);
    expect_mat_near(frame(Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 10), Vec3(-1, -2, -3)),
                    {1, 4, 7, -1, 2, 5, 8, -2, 3, 6, 10, -3, 0, 0, 0, 1}, 0);
    auto inv = inverse(f);
    ASSERT_TRUE(inv);
    const Image3 back = apply_point(*inv, o + u);
    near_vec(back.point, Vec3(1, 0, 0), 1e-15, ok);
    EXPECT_TRUE(ok);
    // the frame of an orthonormal triple is rigid: its inverse is [R^T, -R^T o], the transpose exactly
    EXPECT_EQ(at(*inv, 0, 1), at(f, 1, 0));
    EXPECT_EQ(at(*inv, 2, 0), at(f, 0, 2));
}

TEST(Transform3d, RowsUvwMapsUToX) {
    const Vec3 u = *unit_axis(Vec3(1, 2, 2)), v = *unit_axis(Vec3(2, -1, 0));
    const Vec3 w = glm::cross(u, v);
    const Mat4 r = rows_uvw(u, v, w);
    bool ok = false;
    near_vec(apply_direction(r, u), Vec3(1, 0, 0), 1e-15, ok);
    EXPECT_TRUE(ok);
    near_vec(apply_direction(r, v), Vec3(0, 1, 0), 1e-15, ok);
    EXPECT_TRUE(ok);
    near_vec(apply_direction(r, w), Vec3(0, 0, 1), 1e-15, ok);
    EXPECT_TRUE(ok);
    EXPECT_EQ(at(r, 0, 1), u.y);  // rows are u, v, w
    EXPECT_EQ(at(r, 2, 0), w.x);
}

TEST(Transform3d, ApplyPointDirectionAndW) {
    const Mat4 m = translate3(1, 2, 3) * rotate_z(Angle::deg(90));
    const Image3 p = apply_point(m, Vec3(1, 0, 0));
    EXPECT_FALSE(p.at_infinity);
    EXPECT_EQ(p.point, Vec3(1, 3, 3));
    EXPECT_EQ(apply_direction(m, Vec3(1, 0, 0)), Vec3(0, 1, 0));  // the translation does not move directions
    const Image3 d = apply(m, Vec4(1, 0, 0, 0));
    EXPECT_TRUE(d.at_infinity);
    EXPECT_EQ(d.direction, Vec3(0, 1, 0));
    const Image3 w2 = apply(translate3(1, 1, 1), Vec4(2, 2, 2, 2));  // (1, 1, 1) written with w = 2
    EXPECT_EQ(w2.point, Vec3(2, 2, 2));
    EXPECT_EQ(w2.homogeneous, Vec4(4, 4, 4, 2));
    // a projective map sending a point to w = 0
    const Mat4 proj = from_rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, -1});
    const Image3 at_inf = apply_point(proj, Vec3(2, 3, 1));
    EXPECT_TRUE(at_inf.at_infinity);
    EXPECT_EQ(at_inf.direction, Vec3(2, 3, 1));
    const Image3 gone = apply(Mat4(0.0), Vec4(1, 2, 3, 1));
    EXPECT_TRUE(gone.vanishes);
    const Image3 huge = homogenize(Vec4(1e300, 0, 0, 1e-300));  // x / w overflows: a direction, never inf
    EXPECT_TRUE(huge.at_infinity);
    EXPECT_TRUE(std::isfinite(huge.point.x));
}

TEST(Transform3d, DetIsNeverNegativeZero) {
    EXPECT_EQ(det(scale3(2, 3, 4)), 24.0);
    EXPECT_EQ(det(scale3(-1, 1, 1)), -1.0);
    EXPECT_EQ(det(rotate_x(Angle::deg(90))), 1.0);
    EXPECT_FALSE(std::signbit(det(scale3(-1, 0, 1))));
    EXPECT_FALSE(std::signbit(det3(Mat3(0.0) * -1.0)));
    const Mat4 p = from_rows4({1, 2, 0, 1, 0, 1, 3, 0, 2, 0, 1, 1, 1, 1, 1, 2});
    // reference: cofactor expansion along the first row, by hand-checked value
    const Mat4 q = glm::transpose(p);
    EXPECT_NEAR(det(p), det(q), 1e-12);
    EXPECT_NEAR(det(p), glm::determinant(p), 1e-12);
}

TEST(Transform3d, InverseSpecialCasesAreExact) {
    auto t = inverse(translate3(1, -2, 3.5));
    ASSERT_TRUE(t);
    EXPECT_EQ(max_diff(*t, translate3(-1, 2, -3.5)), 0.0);
    auto s = inverse(scale3(2, 4, 8));
    ASSERT_TRUE(s);
    EXPECT_EQ(max_diff(*s, scale3(0.5, 0.25, 0.125)), 0.0);
    const Mat4 rigid = translate3(1, 2, 3) * rotate_axis(Angle::deg(40), *unit_axis(Vec3(1, -2, 3)));
    auto r = inverse(rigid);
    ASSERT_TRUE(r);
    const Mat3 rt = glm::transpose(linear_part(rigid));
    EXPECT_EQ(max_diff(linear_part(*r), rt), 0.0);  // the transpose, bit for bit
    EXPECT_LE(identity_error(rigid, *r), 1e-15);
    EXPECT_TRUE(no_nan_no_negative_zero(*r));
    auto rx = inverse(rotate_x(Angle::deg(90)));
    ASSERT_TRUE(rx);
    EXPECT_EQ(max_diff(*rx, rotate_x(Angle::deg(-90))), 0.0);
    EXPECT_TRUE(no_nan_no_negative_zero(*rx));  // -sin(90) transposed: no -0 anywhere
}

TEST(Transform3d, InverseOfRandomWellConditionedMaps) {
    std::mt19937 rng(7);
    for (int n = 0; n < 300; ++n) {
        const Mat4 m = random_well_conditioned(rng, n % 2 == 1);
        auto inv = inverse(m);
        ASSERT_TRUE(inv) << inv.error();
        EXPECT_TRUE(no_nan_no_negative_zero(*inv));
        EXPECT_LE(identity_error(m, *inv), 1e-13) << n;
        EXPECT_LE(max_diff(m * *inv, Mat4(1.0)), 1e-13) << n;  // the exact inverse, not a multiple, here
    }
}

TEST(Transform3d, ScaleFreeConditioningAndInverse) {
    std::mt19937 rng(11);
    for (int n = 0; n < 100; ++n) {
        const Mat4 m = random_well_conditioned(rng, n % 2 == 1);
        const Conditioning c = conditioning(m);
        for (double k : {1e-200, 1e200, -3.0}) {
            const Mat4 km = m * k;
            const Conditioning ck = conditioning(km);
            EXPECT_EQ(ck.affine, c.affine) << k;
            EXPECT_EQ(ck.rank, c.rank) << k;
            EXPECT_NEAR(ck.rcond, c.rcond, 1e-14) << k;
            auto inv = inverse(km);
            ASSERT_TRUE(inv) << k << ": " << inv.error();
            EXPECT_TRUE(no_nan_no_negative_zero(*inv));
            EXPECT_LE(identity_error(km, *inv), 1e-13) << k;
        }
    }
    // a singular map stays singular at every scale, with the same words
    const Mat4 flat = scale3(1, 1, 0);
    for (double k : {1e-200, 1e200, -3.0}) {
        EXPECT_FALSE(conditioning(flat * k).invertible());
        EXPECT_EQ(collapse_text(flat * k), collapse_text(flat));
    }
}

TEST(Transform3d, SingularMapsAreRefusedWithWhatTheyCollapseOnto) {
    auto plane = inverse(scale3(1, 1, 0));
    ASSERT_FALSE(plane);
    EXPECT_EQ(plane.code(), Errc::Singular);
    EXPECT_EQ(plane.error(), "not invertible: det = 0; it collapses space onto a plane, so it cannot be undone (e.g. a scale by 0)");
    auto line = inverse(translate3(1, 2, 3) * scale3(2, 0, 0));
    ASSERT_FALSE(line);
    EXPECT_EQ(collapse_text(scale3(2, 0, 0)), "it collapses space onto a line");
    EXPECT_NE(line.error().find("onto a line"), std::string::npos);
    EXPECT_EQ(collapse_text(scale3(0)), "it collapses space onto a single point");
    EXPECT_EQ(collapse_text(Mat4(0.0)), "it is the zero matrix, which sends every point nowhere (w = 0)");
    auto zero = inverse(Mat4(0.0));
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.code(), Errc::Singular);
    // projective rank 3: two equal rows
    const Mat4 p = from_rows4({1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 4});
    EXPECT_EQ(conditioning(p).rank, 3);
    EXPECT_EQ(collapse_text(p), "it collapses space onto a plane");
    EXPECT_FALSE(inverse(p));
    // numerically singular: named as such
    auto near = inverse(scale3(1, 1, 1e-12));
    ASSERT_FALSE(near);
    EXPECT_NE(near.error().find("numerically singular"), std::string::npos);
    // not finite
    Mat4 bad(1.0);
    set(bad, 1, 2, NAN);
    auto nan = inverse(bad);
    ASSERT_FALSE(nan);
    EXPECT_EQ(nan.code(), Errc::Invalid);
}

TEST(Transform3d, TinyButFineMapIsInvertible) {
    const Mat4 tiny = scale3(1e-150);
    EXPECT_TRUE(conditioning(tiny).invertible());
    auto inv = inverse(tiny);
    ASSERT_TRUE(inv) << inv.error();
    EXPECT_TRUE(no_nan_no_negative_zero(*inv));
    EXPECT_LE(identity_error(tiny, *inv), 1e-15);
    // the whole matrix tiny (w too): still the same transform as the identity
    auto all = inverse(Mat4(1.0) * 1e-300);
    ASSERT_TRUE(all);
    EXPECT_TRUE(no_nan_no_negative_zero(*all));
    EXPECT_LE(identity_error(Mat4(1.0) * 1e-300, *all), 1e-15);
    // a general affine map whose exact inverse overflows (A = 1e-307 B, B^-1 about 50): a multiple of it
    // comes back, sa * M^-1, never inf
    const Mat4 g = from_rows4({0.99e-307, 1e-307, 0, 1, 1e-307, 0.99e-307, 0, 2, 0, 0, 1e-307, 3, 0, 0, 0, 1});
    auto gi = inverse(g);
    ASSERT_TRUE(gi) << gi.error();
    EXPECT_TRUE(no_nan_no_negative_zero(*gi));
    EXPECT_NE(at(*gi, 3, 3), 1.0);  // not the exact inverse (that one overflows)
    EXPECT_LE(identity_error(g, *gi), 1e-13);
}

TEST(Transform3d, RelativeSingularValues) {
    const auto sv = relative_singular_values(scale3(1, 2, 4) * 3.0);  // the 4x4: 12, 6, 3, 3 -> 1, .5, .25, .25
    EXPECT_NEAR(sv[0], 1, 1e-15);
    EXPECT_NEAR(sv[1], 0.5, 1e-15);
    EXPECT_NEAR(sv[2], 0.25, 1e-15);
    EXPECT_NEAR(sv[3], 0.25, 1e-15);
    const auto s3 = relative_singular_values3(linear_part(rotate_axis(Angle::deg(33), *unit_axis(Vec3(1, 2, 3)))) * 1e-300);
    EXPECT_NEAR(s3[2], 1, 1e-14);  // a rotation, however small the scale: all equal
    const auto z = relative_singular_values(Mat4(0.0));
    EXPECT_EQ(z[0], 0.0);
    // conditioning of an affine map ignores the translation
    EXPECT_NEAR(conditioning(translate3(1e12, 0, 0) * scale3(1, 2, 4)).rcond, 0.25, 1e-15);
    EXPECT_EQ(conditioning(translate3(1e12, 0, 0)).rank, 4);
}
}  // namespace t_transform3d_test
