// decompose_test.cpp — polar, SVD, eigen and R(theta)[sx k; 0 sy] decompositions of the linear part:
// each one reconstructs A, on the lecture's examples and on random matrices (fixed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "transform2d.hpp"

namespace t_decompose_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Mat2 lin(const Mat3& m) {
    Mat2 a(1.0);
    a[0][0] = at(m, 0, 0); a[1][0] = at(m, 0, 1); a[0][1] = at(m, 1, 0); a[1][1] = at(m, 1, 1);
    return a;
}
Mat2 rot(double deg) {
    Mat2 r(1.0);
    const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
    r[0][0] = c; r[0][1] = s; r[1][0] = -s; r[1][1] = c;
    return r;
}
double diff(const Mat2& a, const Mat2& b) {
    return std::max({std::fabs(a[0][0] - b[0][0]), std::fabs(a[0][1] - b[0][1]), std::fabs(a[1][0] - b[1][0]),
                     std::fabs(a[1][1] - b[1][1])});
}
void check_reconstructs(const Mat3& m, double eps) {
    const Mat2 A = lin(m);
    const Decomposition d = decompose(m).value();
    // polar
    EXPECT_LT(diff(d.polar_q * d.polar_p, A), eps);
    EXPECT_EQ(d.polar_p[0][1], d.polar_p[1][0]);                            // symmetric
    EXPECT_LT(diff(glm::transpose(d.polar_q) * d.polar_q, Mat2(1.0)), eps);  // orthogonal
    // SVD
    Mat2 sig(1.0);
    sig[0][0] = d.sigma1;
    sig[1][1] = d.sigma2;
    EXPECT_LT(diff(rot(d.svd_alpha_deg) * sig * rot(d.svd_beta_deg), A), eps);
    EXPECT_GE(d.sigma1, std::fabs(d.sigma2) - eps);
    EXPECT_EQ(d.sigma2 < 0, glm::determinant(A) < 0);
    // rotation x upper triangular
    Mat2 up(1.0);
    up[0][0] = d.scale_x; up[1][0] = d.shear; up[0][1] = 0; up[1][1] = d.scale_y;
    EXPECT_LT(diff(rot(d.theta_deg) * up, A), eps);
    // eigen
    if (d.eigen_real) {
        for (int k = 0; k < 2; ++k) {
            const Vec2 v = d.eigenvectors[k];
            const Vec2 Av = A * v;
            EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
            EXPECT_LT(glm::length(Av - d.eigenvalues[k] * v), eps);
        }
    }
}
}  // namespace

TEST(Decompose, LectureRotateScaleRotate) {
    const Mat3 m = rotate(Angle::deg(45)) * scale(1, 2) * rotate(Angle::deg(-45));
    const Decomposition d = decompose(m).value();
    EXPECT_NEAR(d.sigma1, 2, 1e-12);
    EXPECT_NEAR(d.sigma2, 1, 1e-12);
    ASSERT_TRUE(d.eigen_real);
    EXPECT_NEAR(d.eigenvalues[0], 2, 1e-12);
    EXPECT_NEAR(d.eigenvalues[1], 1, 1e-12);
    // the stretch direction is the -45 degree diagonal
    EXPECT_NEAR(std::fabs(d.eigenvectors[0].x), std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(d.eigenvectors[0].x * d.eigenvectors[0].y, -0.5, 1e-12);
    EXPECT_NEAR(d.rotation_deg, 0, 1e-9);  // symmetric: no rotation in the polar form
    EXPECT_TRUE(d.eigen_diagonalizable);
    check_reconstructs(m, 1e-12);
}

TEST(Decompose, RotationScaleShearParts) {
    const Decomposition r = decompose(rotate(Angle::deg(30)) * scale(2, 3)).value();
    EXPECT_NEAR(r.theta_deg, 30, 1e-12);
    EXPECT_NEAR(r.scale_x, 2, 1e-12);
    EXPECT_NEAR(r.scale_y, 3, 1e-12);
    EXPECT_NEAR(r.shear, 0, 1e-12);
    EXPECT_NEAR(r.rotation_deg, 30, 1e-12);
    const Decomposition s = decompose(shear_x(1.5)).value();
    EXPECT_NEAR(s.shear, 1.5, 1e-15);
    EXPECT_NEAR(s.theta_deg, 0, 1e-15);
    EXPECT_TRUE(s.eigen_real);
    EXPECT_FALSE(s.eigen_diagonalizable);  // a shear has one eigen direction
    EXPECT_NEAR(s.eigenvalues[0], 1, 1e-15);
    const Decomposition rot90 = decompose(rotate(Angle::deg(90))).value();
    EXPECT_FALSE(rot90.eigen_real);
    EXPECT_NEAR(rot90.rotation_deg, 90, 1e-12);
    const Decomposition refl = decompose(reflect_x()).value();
    EXPECT_TRUE(refl.reflection);
    EXPECT_NEAR(refl.sigma2, -1, 1e-15);
    const Decomposition tr = decompose(translate(3, 1) * scale(2)).value();
    EXPECT_EQ(tr.translation, Vec2(3, 1));
    check_reconstructs(shear_x(1.5), 1e-12);
    check_reconstructs(reflect_line(Angle::deg(20)), 1e-12);
    check_reconstructs(scale(0), 1e-12);
}

TEST(Decompose, PropertyRandomMatricesReconstruct) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-4, 4);
    for (int i = 0; i < 1000; ++i) {
        const Mat3 m = affine(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
        check_reconstructs(m, 1e-11);
    }
}

TEST(Decompose, ExtremeScalesGiveFiniteResultsOrAMessage) {
    auto tiny = decompose(from_rows({5e-324, 0, 0, 0, 5e-324, 0, 0, 0, 5e-324}));
    ASSERT_TRUE(tiny.ok()) << tiny.error();
    EXPECT_EQ(tiny->sigma1, 1);
    EXPECT_EQ(tiny->rotation_deg, 0);
    for (double s : {1e154, 1e155, 1e300}) {
        auto d = decompose(scale(s));
        ASSERT_TRUE(d.ok()) << s << ": " << d.error();
        EXPECT_TRUE(d->eigen_real) << s;
        EXPECT_EQ(d->eigenvalues[0], s);
        EXPECT_EQ(d->sigma1, s);
        EXPECT_EQ(d->eigenvectors[0], Vec2(1, 0));
    }
    // singular values beyond double precision (sigma1 = 3.4e308)
    auto huge = decompose(from_rows({1.7e308, 1.7e308, 0, 1.7e308, 1.7e308, 0, 0, 0, 1}));
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.code(), Errc::Range);
    EXPECT_NE(huge.error().find("entries too large to decompose: scale the matrix"), std::string::npos);
}

TEST(Decompose, RankOnePolarFactorIsARotationAndSaysSo) {
    // rank 1: Q must agree with the reflection flag (the CLI prints "Rex" exactly when det Q < 0)
    for (const Mat3& m : {from_rows({1, 2, 0, 2, 4, 0, 0, 0, 1}), from_rows({-3, 1, 0, 6, -2, 0, 0, 0, 1}), scale(0, 1)}) {
        auto d = decompose(m);
        ASSERT_TRUE(d.ok());
        const double detq = d->polar_q[0][0] * d->polar_q[1][1] - d->polar_q[1][0] * d->polar_q[0][1];
        EXPECT_EQ(detq < 0, d->reflection);
        EXPECT_FALSE(d->reflection);
        EXPECT_EQ(d->sigma2, 0);
    }
}
}  // namespace t_decompose_test
