// transform2d_test.cpp — constructors, apply, compose, inverse, det of the 2D engine, with the lecture's
// own numbers, plus property tests over random matrices (fixed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "transform2d.hpp"
#include "mat_test_util.hpp"

namespace t_transform2d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {

void expect_mat_near(const Mat3& m, const std::array<double, 9>& rows, double eps = 1e-12) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(at(m, r, c), rows[r * 3 + c], eps) << "row " << r << ", column " << c;
}

using tl::test::max_diff;

}  // namespace

TEST(Transform2d, FromRowsPutsTranslationInColumnTwo) {
    Mat3 m = from_rows({2, 0, 3, 0, 2, 1, 0, 0, 1});
    EXPECT_EQ(at(m, 0, 2), 3.0);
    EXPECT_EQ(at(m, 1, 2), 1.0);
    EXPECT_EQ(m[2][0], 3.0);  // GLM: column 2, row 0
    auto r = to_rows(m);
    EXPECT_EQ(r[2], 3.0);
    EXPECT_EQ(r[5], 1.0);
}

TEST(Transform2d, LectureTSandST) {
    const Mat3 S = scale(2, 2), T = translate(3, 1);
    const Mat3 TS = compose(S, T);  // first S, then T
    const Mat3 ST = compose(T, S);  // first T, then S
    expect_mat_near(TS, {2, 0, 3, 0, 2, 1, 0, 0, 1}, 0);
    expect_mat_near(ST, {2, 0, 6, 0, 2, 2, 0, 0, 1}, 0);
    Image a = apply_point(TS, Vec2(1, 1));
    Image b = apply_point(ST, Vec2(1, 1));
    EXPECT_FALSE(a.at_infinity);
    EXPECT_EQ(a.point, Vec2(5, 3));
    EXPECT_EQ(b.point, Vec2(8, 4));
}

TEST(Transform2d, RotateScaleRotateHasLectureLinearPart) {
    const Mat3 m = rotate(Angle::deg(45)) * scale(1, 2) * rotate(Angle::deg(-45));
    expect_mat_near(m, {1.5, -0.5, 0, -0.5, 1.5, 0, 0, 0, 1}, 1e-12);
}

TEST(Transform2d, HomogeneousPointsAreEquivalentUpToScale) {
    Image a = homogenize(Vec3(7, 1, 1));
    Image b = homogenize(Vec3(14, 2, 2));
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.point, Vec2(7, 1));
    Image inf = homogenize(Vec3(3, 4, 0));
    EXPECT_TRUE(inf.at_infinity);
    EXPECT_EQ(inf.direction, Vec2(3, 4));
    EXPECT_TRUE(std::isfinite(inf.point.x) && std::isfinite(inf.point.y));
}

TEST(Transform2d, DirectionsIgnoreTranslation) {
    const Mat3 m = translate(5, -2) * rotate(Angle::deg(90));
    Vec2 d = apply_direction(m, Vec2(1, 0));
    EXPECT_NEAR(d.x, 0, 1e-15);
    EXPECT_NEAR(d.y, 1, 1e-15);
    Image p = apply(m, Vec3(1, 0, 0));  // w = 0: a direction stays at infinity
    EXPECT_TRUE(p.at_infinity);
    Image q = apply(translate(3, 1), Vec3(2, 2, 2));  // (1,1) written with w = 2
    EXPECT_EQ(q.point, Vec2(4, 2));
}

TEST(Transform2d, ConstructorsMatchTheirDefinitions) {
    expect_mat_near(rotate(Angle::deg(90)), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 0);  // exact: no 6e-17
    expect_mat_near(rotate(Angle::rad(M_PI / 2)), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 0);
    expect_mat_near(rotate(Angle::deg(30)), {std::sqrt(3.0) / 2, -0.5, 0, 0.5, std::sqrt(3.0) / 2, 0, 0, 0, 1}, 0);
    EXPECT_NEAR(Angle::deg(180).radians, M_PI, 1e-15);
    EXPECT_NEAR(Angle::rad(M_PI / 4).degrees(), 45, 1e-12);
    // R(90) about (1,1) sends (2,1) to (1,2) and keeps (1,1)
    const Mat3 rc = rotate_about(Angle::deg(90), Vec2(1, 1));
    EXPECT_EQ(apply_point(rc, Vec2(2, 1)).point, Vec2(1, 2));
    EXPECT_EQ(apply_point(rc, Vec2(1, 1)).point, Vec2(1, 1));
    expect_mat_near(scale(3), {3, 0, 0, 0, 3, 0, 0, 0, 1}, 0);
    expect_mat_near(scale_about(2, 3, Vec2(1, 1)), {2, 0, -1, 0, 3, -2, 0, 0, 1}, 0);
    expect_mat_near(reflect_x(), {1, 0, 0, 0, -1, 0, 0, 0, 1}, 0);
    expect_mat_near(reflect_y(), {-1, 0, 0, 0, 1, 0, 0, 0, 1}, 0);
    expect_mat_near(reflect_line(Angle::deg(45)), {0, 1, 0, 1, 0, 0, 0, 0, 1}, 0);  // swaps x and y
    expect_mat_near(reflect_line(Angle::deg(0)), to_rows(reflect_x()), 0);
    expect_mat_near(reflect_line(Angle::deg(90)), to_rows(reflect_y()), 0);
    expect_mat_near(shear_x(2), {1, 2, 0, 0, 1, 0, 0, 0, 1}, 0);
    expect_mat_near(shear_y(2), {1, 0, 0, 2, 1, 0, 0, 0, 1}, 0);
    expect_mat_near(shear(2, 3), {1, 2, 0, 3, 1, 0, 0, 0, 1}, 0);
    expect_mat_near(affine(1, 2, 3, 4, 5, 6), {1, 2, 3, 4, 5, 6, 0, 0, 1}, 0);
    expect_mat_near(projective({1, 2, 3, 4, 5, 6, 7, 8, 9}), {1, 2, 3, 4, 5, 6, 7, 8, 9}, 0);
    expect_mat_near(identity(), {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0);
}

TEST(Transform2d, ExactSinCosInDegrees) {
    EXPECT_EQ(sin_deg(30), 0.5);
    EXPECT_EQ(cos_deg(60), 0.5);
    EXPECT_EQ(cos_deg(90), 0.0);
    EXPECT_EQ(sin_deg(180), 0.0);
    EXPECT_EQ(sin_deg(-90), -1.0);
    EXPECT_EQ(cos_deg(45), std::sqrt(0.5));
    EXPECT_EQ(sin_deg(390), 0.5);
    EXPECT_NEAR(sin_deg(37), std::sin(37 * M_PI / 180), 1e-15);
}

TEST(Transform2d, RotationInverseIsTranspose) {
    for (double deg : {10.0, 45.0, 90.0, 123.4, -77.0}) {
        const Mat3 r = rotate(Angle::deg(deg));
        auto inv = inverse(r);
        ASSERT_TRUE(inv.ok());
        EXPECT_EQ(max_diff(*inv, glm::transpose(r)), 0.0) << deg;  // taken exactly
    }
    auto t = inverse(translate(3, -1));
    ASSERT_TRUE(t.ok());
    expect_mat_near(*t, {1, 0, -3, 0, 1, 1, 0, 0, 1}, 0);
    auto s = inverse(scale(2, 4));
    ASSERT_TRUE(s.ok());
    expect_mat_near(*s, {0.5, 0, 0, 0, 0.25, 0, 0, 0, 1}, 0);
}

TEST(Transform2d, ScaleByZeroIsNotInvertible) {
    auto r = inverse(scale(0));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("not invertible: det = 0"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("scale by 0"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("single point"), std::string::npos) << r.error();
    auto line = inverse(scale(1, 0));
    ASSERT_FALSE(line.ok());
    EXPECT_NE(line.error().find("onto a line"), std::string::npos) << line.error();
    auto nan = inverse(from_rows({NAN, 0, 0, 0, 1, 0, 0, 0, 1}));
    ASSERT_FALSE(nan.ok());
    EXPECT_NE(nan.error().find("finite"), std::string::npos);
    EXPECT_FALSE(inverse(Mat3(0.0)).ok());
}

TEST(Transform2d, DetOfLectureMatrices) {
    EXPECT_EQ(det(from_rows({2, 0, 3, 0, 2, 1, 0, 0, 1})), 4.0);
    EXPECT_EQ(det(reflect_x()), -1.0);
    EXPECT_EQ(det(from_rows({1, 2, 3, 4, 5, 6, 7, 8, 10})), -3.0);
}

TEST(Transform2d, PropertyInverseTimesMatrixIsIdentity) {
    std::mt19937_64 rng(20261214);
    std::uniform_real_distribution<double> u(-5, 5);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        Mat3 m = from_rows({u(rng), u(rng), u(rng), u(rng), u(rng), u(rng),
                            i % 2 ? u(rng) * 0.2 : 0.0, i % 2 ? u(rng) * 0.2 : 0.0, i % 2 ? u(rng) : 1.0});
        if (std::fabs(det(m)) < 1e-3) continue;
        auto inv = inverse(m);
        ASSERT_TRUE(inv.ok()) << i;
        const double cond = 1.0 / std::fabs(det(m));  // rough scale of the round-off
        EXPECT_LT(max_diff(m * *inv, identity()), 1e-12 * std::max(1.0, cond * 100)) << i;
        EXPECT_LT(max_diff(*inv * m, identity()), 1e-12 * std::max(1.0, cond * 100)) << i;
        EXPECT_TRUE(all_finite(*inv));
        ++checked;
    }
    EXPECT_GT(checked, 1800);
}

TEST(Transform2d, ComposeReadsFirstThen) {
    // "first rotate 90, then translate (1, 0)": (1, 0) -> (0, 1) -> (1, 1)
    const Mat3 m = compose(rotate(Angle::deg(90)), translate(1, 0));
    EXPECT_EQ(apply_point(m, Vec2(1, 0)).point, Vec2(1, 1));
}

TEST(Transform2d, ProjectivePointSentToInfinity) {
    const Mat3 p = from_rows({1, 0, 0, 0, 1, 0, 1, 0, 0});  // w = x
    Image im = apply_point(p, Vec2(0, 3));
    EXPECT_TRUE(im.at_infinity);
    EXPECT_EQ(im.direction, Vec2(0, 3));
    Image fin = apply_point(p, Vec2(2, 4));
    EXPECT_FALSE(fin.at_infinity);
    EXPECT_EQ(fin.point, Vec2(1, 2));
}

// ---- accurate, scale-free inverses (issue 9) --------------------------------------------------------------
namespace {
// |P / p - I| with p = the entry of P largest in magnitude on the diagonal: "= I up to the factor".
double off_identity_up_to_factor(const Mat3& p) {
    double d = at(p, 0, 0);
    for (int i = 1; i < 3; ++i)
        if (std::fabs(at(p, i, i)) > std::fabs(d)) d = at(p, i, i);
    double e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e = std::max(e, std::fabs(at(p, i, j) / d - (i == j ? 1.0 : 0.0)));
    return e;
}
}  // namespace

TEST(Transform2d, PropertyInverseOfEveryMultipleIsAccurate) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(-1, 1), expo(-9, 9);
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
        std::array<double, 9> r{};
        for (double& v : r) v = u(rng);
        if (i % 2) r[6] = r[7] = 0, r[8] = 1;  // half affine
        const Mat3 m = from_rows(r);
        if (conditioning(m).rcond < 1e-3) continue;  // well-conditioned ones only
        for (int rep = 0; rep < 4; ++rep) {
            const double k = std::pow(10.0, expo(rng)) * (rep % 2 ? -1 : 1);
            const auto inv = inverse(m * k);
            ASSERT_TRUE(inv.ok()) << inv.error();
            worst = std::max(worst, off_identity_up_to_factor((m * k) * *inv));
        }
    }
    EXPECT_LE(worst, 1e-9);
    std::printf("# kM (kM)^-1 = I up to the factor: largest error %.2e over random M, k = ±1e-9..1e9\n", worst);
}

TEST(Transform2d, InverseAtHighConditionHasNoScaleError) {
    // condition 1e8: the old adjugate / det inverse was off by 2e-5 overall; elimination + refinement is not
    const Mat3 m = from_rows({1, 1, 0, 1, 1 + 1e-8, 0, 0.25, 0.5, 1});
    const auto inv = inverse(m);
    ASSERT_TRUE(inv.ok()) << inv.error();
    const Mat3 p = m * *inv;
    double e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) e = std::max(e, std::fabs(at(p, i, j) - (i == j ? 1.0 : 0.0)));
    EXPECT_LE(e, 1e-7);
    // one rule for affine and projective: both refused at rcond <= tol, both accepted above
    EXPECT_FALSE(inverse(scale(1, 1e-10)).ok());
    EXPECT_FALSE(inverse(from_rows({1, 0, 0, 0, 1e-10, 0, 0.5, 0, 1})).ok());
    EXPECT_TRUE(inverse(scale(1, 1e-8)).ok());
    EXPECT_TRUE(inverse(from_rows({1, 0, 0, 0, 1e-8, 0, 0.5, 0, 1})).ok());
    // a translation never makes a map singular
    EXPECT_TRUE(inverse(translate(1e4, 0)).ok());
    EXPECT_TRUE(inverse(translate(1e12, -1e12) * scale(1e-6)).ok());
    EXPECT_EQ(at(*inverse(scale(1e13)), 0, 0), 1e-13);
}

TEST(Transform2d, ApplyTellsDirectionsFromNothing) {
    const Image im = apply(scale(0), Vec3(1, 1, 0));
    EXPECT_TRUE(im.vanishes);
    const Image tiny = apply_point(scale(1e-13), Vec2(1, 1));
    EXPECT_FALSE(tiny.at_infinity);
    EXPECT_EQ(tiny.point.x, 1e-13);
    const Image far = apply_point(translate(1e12, 0), Vec2(1, 1));
    EXPECT_FALSE(far.at_infinity);
    EXPECT_EQ(far.point.x, 1e12 + 1);
}
}  // namespace t_transform2d_test
