// viewing_test.cpp — the viewing matrices against GLM's own (glm::lookAt/ortho/frustum/perspective), the
// lecture's properties on random cameras and boxes (fixed seeds): look-at takes the eye to the origin and the
// target onto -z; the 8 corners of every view volume go to the 8 corners of the NDC cube; P (r, t, -n, 1) ~
// (1, 1, -1, 1); RPI's P(d) takes (x, y, z) to (dx/z, dy/z, d) and Pa(d) -> Po as d -> infinity; the divide's
// three sides; the viewport; depth in NDC (order kept, precision lost toward far); the trace of one point;
// and every bad input with the argument it names.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "viewing/viewing.hpp"
#include "viewing_test_util.hpp"

namespace t_viewing_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;

namespace {


// A random camera: an eye and a target apart, an up not along the view.
struct Cam { Vec3 eye, target, up; };
Cam random_cam(std::mt19937_64& rng) {
    for (;;) {
        Cam c{rand_vec(rng, -10, 10), rand_vec(rng, -10, 10), rand_vec(rng, -1, 1)};
        const Vec3 w = c.eye - c.target;
        if (glm::length(w) > 0.5 && glm::length(glm::cross(glm::normalize(w), c.up)) > 0.2) return c;
    }
}

Vec3 divide(const Mat4& m, Vec3 p) {
    const Vec4 h = m * Vec4(p, 1.0);
    return Vec3(h) / h.w;
}

template <class T>
void expect_bad(const Result<T>& r, Errc code, int want_arg, const int& got_arg, const char* what) {
    EXPECT_FALSE(r.ok()) << what;
    EXPECT_EQ(r.code(), code) << what << ": " << r.error();
    EXPECT_EQ(got_arg, want_arg) << what << ": " << r.error();
    EXPECT_FALSE(r.error().empty()) << what;
}

}  // namespace

// ---- 1. look_at ----------------------------------------------------------------------------------------
TEST(ViewingLookAt, MatchesGluLookAtAsGlmWritesIt) {
    std::mt19937_64 rng(14);
    for (int i = 0; i < 200; ++i) {
        const Cam c = random_cam(rng);
        auto v = look_at(c.eye, c.target, c.up);
        ASSERT_TRUE(v.ok()) << v.error();
        EXPECT_LT(max_diff(*v, glm::lookAtRH(c.eye, c.target, c.up)), 1e-12) << i;
    }
}

TEST(ViewingLookAt, TakesTheEyeToTheOriginAndTheTargetOntoMinusZ) {
    std::mt19937_64 rng(1401);
    for (int i = 0; i < 500; ++i) {
        const Cam c = random_cam(rng);
        auto v = look_at(c.eye, c.target, c.up);
        ASSERT_TRUE(v.ok()) << v.error();
        const Vec4 e = *v * Vec4(c.eye, 1.0);
        EXPECT_LT(glm::length(Vec3(e)), 1e-12 * (1 + glm::length(c.eye))) << i;
        const Vec4 t = *v * Vec4(c.target, 1.0);
        const double dist = glm::length(c.target - c.eye);
        EXPECT_NEAR(t.x, 0, 1e-12 * (1 + dist)) << i;
        EXPECT_NEAR(t.y, 0, 1e-12 * (1 + dist)) << i;
        EXPECT_NEAR(t.z, -dist, 1e-11 * (1 + dist)) << i;     // in front: the camera looks down -z
        // up goes into the camera's y-z half plane with y > 0 (the picture's up)
        const Vec3 u = Mat3(*v) * c.up;
        EXPECT_NEAR(u.x, 0, 1e-12) << i;
        EXPECT_GT(u.y, 0) << i;
        // rigid: the rotation part is orthonormal with det +1
        EXPECT_NEAR(det(*v), 1.0, 1e-12) << i;
    }
}

TEST(ViewingLookAt, FromAViewDirectionIsTheSameMatrix) {
    std::mt19937_64 rng(1402);
    for (int i = 0; i < 100; ++i) {
        const Cam c = random_cam(rng);
        auto a = look_at(c.eye, c.target, c.up);
        auto b = look_along(c.eye, (c.target - c.eye) * 3.7, c.up);
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_LT(max_diff(*a, *b), 1e-12) << i;
    }
}

TEST(ViewingLookAt, BadInputsNameTheirArgument) {
    int arg = -1;
    expect_bad(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1}, &arg), Errc::Degenerate, 6, arg, "up along the view");
    arg = -1;
    expect_bad(look_at({0, 0, 5}, {0, 0, 0}, {0, 0, -3}, &arg), Errc::Degenerate, 6, arg, "up against the view");
    arg = -1;
    expect_bad(look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}, &arg), Errc::Degenerate, 3, arg, "eye on the target");
    arg = -1;
    expect_bad(look_at({1, 2, 3}, {0, 0, 0}, {0, 0, 0}, &arg), Errc::Invalid, 6, arg, "zero up");
    for (int k = 0; k < 9; ++k) {
        double a[9] = {0, 0, 5, 0, 0, 0, 0, 1, 0};
        a[k] = k % 2 ? NAN : INFINITY;
        arg = -1;
        expect_bad(look_at({a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}, &arg), Errc::Invalid, k, arg,
                   "not finite");
    }
    arg = -1;
    expect_bad(look_along({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, &arg), Errc::Invalid, 3, arg, "zero direction");
    arg = -1;
    expect_bad(look_along({0, 0, 5}, {0, 2, 0}, {0, 1, 0}, &arg), Errc::Degenerate, 6, arg, "up along the direction");
    // the message names the parameters
    auto r = look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 1});
    EXPECT_NE(r.error().find("up"), std::string::npos);
    EXPECT_NE(r.error().find("parallel"), std::string::npos);
}

// ---- 2. Projections --------------------------------------------------------------------------------------
TEST(ViewingProjection, MatchesGlOrthoGlFrustumGluPerspectiveAsGlmWritesThem) {
    std::mt19937_64 rng(1403);
    std::uniform_real_distribution<double> u(-5, 5), pos(0.05, 5), fov(1, 179), asp(0.2, 5);
    for (int i = 0; i < 200; ++i) {
        const double l = u(rng), r = l + pos(rng), b = u(rng), t = b + pos(rng), n = pos(rng), f = n + pos(rng) * 10;
        auto o = ortho(l, r, b, t, n, f);
        auto fr = frustum(l, r, b, t, n, f);
        ASSERT_TRUE(o.ok() && fr.ok());
        EXPECT_LT(max_diff(*o, glm::orthoRH_NO(l, r, b, t, n, f)), 1e-12);
        EXPECT_LT(max_diff(*fr, glm::frustumRH_NO(l, r, b, t, n, f)), 1e-9 * max_abs(*fr));
        const double fy = fov(rng), a = asp(rng);
        auto p = perspective(fy, a, n, f);
        ASSERT_TRUE(p.ok());
        EXPECT_LT(max_diff(*p, glm::perspectiveRH_NO(fy * 3.14159265358979323846 / 180, a, n, f)), 1e-9 * max_abs(*p)) << fy;
    }
}

TEST(ViewingProjection, TopIsNearTimesTanOfHalfTheFieldOfView) {
    // gluPerspective's half angle: fovy = 90 gives top = near exactly (m11 = near / top = 1).
    auto p = perspective(90, 1, 2, 10);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(at(*p, 1, 1), 1.0);
    const NearRect nr = perspective_near_rect(60, 2, 3);
    EXPECT_NEAR(nr.top, 3 * std::tan(30 * 3.14159265358979323846 / 180), 1e-15);
    EXPECT_NEAR(nr.right, 2 * nr.top, 1e-15);
    // not the slide's tan(fovy): m11 = cot(30 deg) = sqrt(3), where tan(60 deg) would give 1/sqrt(3)
    auto q = perspective(60, 1, 1, 10);
    ASSERT_TRUE(q.ok());
    EXPECT_NEAR(at(*q, 1, 1), std::sqrt(3.0), 1e-14);
}

TEST(ViewingProjection, TheCornerCheckPOfRTMinusN) {
    // P (r, t, -n, 1) ~ (1, 1, -1, 1) for perspective(fovy, aspect, n, f) with r, t its near rectangle's corner.
    std::mt19937_64 rng(1404);
    std::uniform_real_distribution<double> fov(1, 179), asp(0.2, 5), pos(0.05, 5);
    for (int i = 0; i < 200; ++i) {
        const double fy = fov(rng), a = asp(rng), n = pos(rng), f = n + pos(rng);
        auto p = perspective(fy, a, n, f);
        ASSERT_TRUE(p.ok());
        const NearRect nr = perspective_near_rect(fy, a, n);
        const Vec4 h = *p * Vec4(nr.right, nr.top, -n, 1);
        EXPECT_NEAR(h.w, n, 1e-12 * n);   // w = -z_eye = n
        EXPECT_NEAR(h.x / h.w, 1, 1e-12);
        EXPECT_NEAR(h.y / h.w, 1, 1e-12);
        EXPECT_NEAR(h.z / h.w, -1, 1e-12);
    }
}

TEST(ViewingProjection, TheEightCornersOfEveryViewVolumeGoToTheCornersOfTheNdcCube) {
    std::mt19937_64 rng(1405);
    std::uniform_real_distribution<double> u(-5, 5), pos(0.05, 5), fov(5, 170), asp(0.2, 5);
    for (int i = 0; i < 300; ++i) {
        const double l = u(rng), r = l + pos(rng), b = u(rng), t = b + pos(rng), n = pos(rng), f = n + pos(rng) * 10;
        const double fy = fov(rng), a = asp(rng);
        const NearRect nr = perspective_near_rect(fy, a, n);
        struct Case { Result<Mat4> m; double l, r, b, t; bool persp; };
        Case cases[3] = {{ortho(l, r, b, t, n, f), l, r, b, t, false},
                         {frustum(l, r, b, t, n, f), l, r, b, t, true},
                         {perspective(fy, a, n, f), nr.left, nr.right, nr.bottom, nr.top, true}};
        for (auto& c : cases) {
            ASSERT_TRUE(c.m.ok());
            for (int k = 0; k < 8; ++k) {
                const int sx = k & 1 ? 1 : -1, sy = k & 2 ? 1 : -1, sz = k & 4 ? 1 : -1;  // sz = -1: near
                const double depth = sz < 0 ? n : f;
                const double scale = c.persp ? depth / n : 1.0;   // the far rectangle of a frustum is f/n larger
                const Vec3 p((sx < 0 ? c.l : c.r) * scale, (sy < 0 ? c.b : c.t) * scale, -depth);
                const Vec3 q = divide(*c.m, p);
                EXPECT_NEAR(q.x, sx, 1e-9) << i << " corner " << k;
                EXPECT_NEAR(q.y, sy, 1e-9) << i << " corner " << k;
                EXPECT_NEAR(q.z, sz, 1e-9) << i << " corner " << k;
                EXPECT_TRUE(perspective_divide(*c.m * Vec4(p, 1.0)).inside) << i << " corner " << k;
            }
        }
    }
}

TEST(ViewingProjection, BadInputsNameTheirArgument) {
    int arg = -1;
    expect_bad(ortho(1, 1, 0, 1, 1, 2, &arg), Errc::Invalid, 1, arg, "ortho l == r");
    arg = -1;
    expect_bad(ortho(0, 1, 2, 2, 1, 2, &arg), Errc::Invalid, 3, arg, "ortho b == t");
    arg = -1;
    expect_bad(ortho(0, 1, 0, 1, 3, 3, &arg), Errc::Invalid, 5, arg, "ortho n == f");
    EXPECT_TRUE(ortho(0, 1, 0, 1, -1, 1).ok()) << "glOrtho allows a negative near";
    for (int k = 0; k < 6; ++k) {
        double a[6] = {-1, 1, -1, 1, 1, 10};
        a[k] = NAN;
        arg = -1;
        expect_bad(ortho(a[0], a[1], a[2], a[3], a[4], a[5], &arg), Errc::Invalid, k, arg, "ortho NaN");
        arg = -1;
        expect_bad(frustum(a[0], a[1], a[2], a[3], a[4], a[5], &arg), Errc::Invalid, k, arg, "frustum NaN");
    }
    arg = -1;
    expect_bad(frustum(-1, 1, -1, 1, 0, 10, &arg), Errc::Invalid, 4, arg, "frustum n = 0");
    arg = -1;
    expect_bad(frustum(-1, 1, -1, 1, -1, 10, &arg), Errc::Invalid, 4, arg, "frustum n < 0");
    arg = -1;
    expect_bad(frustum(-1, 1, -1, 1, 1, -10, &arg), Errc::Invalid, 5, arg, "frustum f < 0");
    arg = -1;
    expect_bad(frustum(-1, 1, -1, 1, 2, 2, &arg), Errc::Invalid, 5, arg, "frustum n == f");
    arg = -1;
    expect_bad(frustum(2, 2, -1, 1, 1, 2, &arg), Errc::Invalid, 1, arg, "frustum l == r");
    for (double fy : {0.0, 180.0, -10.0, 200.0}) {
        arg = -1;
        expect_bad(perspective(fy, 1, 1, 10, &arg), Errc::Invalid, 0, arg, "fovy outside (0, 180)");
    }
    arg = -1;
    expect_bad(perspective(60, 0, 1, 10, &arg), Errc::Invalid, 1, arg, "aspect 0");
    arg = -1;
    expect_bad(perspective(60, -1, 1, 10, &arg), Errc::Invalid, 1, arg, "aspect < 0");
    arg = -1;
    expect_bad(perspective(60, 1, 0, 10, &arg), Errc::Invalid, 2, arg, "near 0");
    arg = -1;
    expect_bad(perspective(60, 1, 1, -10, &arg), Errc::Invalid, 3, arg, "far < 0");
    arg = -1;
    expect_bad(perspective(60, 1, 5, 5, &arg), Errc::Invalid, 3, arg, "near == far");
    for (int k = 0; k < 4; ++k) {
        double a[4] = {60, 1, 1, 10};
        a[k] = INFINITY;
        arg = -1;
        expect_bad(perspective(a[0], a[1], a[2], a[3], &arg), Errc::Invalid, k, arg, "perspective inf");
    }
    // a matrix beyond double precision is refused, not returned with inf entries
    arg = -1;
    auto o = ortho(0, 1e-320, 0, 1, 1, 2, &arg);
    EXPECT_FALSE(o.ok());
    EXPECT_EQ(o.code(), Errc::Range);
    // the messages name the parameter
    EXPECT_NE(perspective(0, 1, 1, 10).error().find("fovy_deg"), std::string::npos);
    EXPECT_NE(frustum(-1, 1, -1, 1, 0, 10).error().find("near"), std::string::npos);
    EXPECT_NE(ortho(1, 1, 0, 1, 1, 2).error().find("left and right"), std::string::npos);
}

// ---- RPI's matrices -------------------------------------------------------------------------------------
TEST(ViewingRpi, PoDropsZ) {
    const Mat4 po = rpi_ortho();
    std::mt19937_64 rng(1406);
    for (int i = 0; i < 50; ++i) {
        const Vec3 p = rand_vec(rng, -10, 10);
        const Vec4 h = po * Vec4(p, 1.0);
        EXPECT_EQ(h, Vec4(p.x, p.y, 0, 1));
    }
}

TEST(ViewingRpi, PdTakesXyzToDxOverZDyOverZD) {
    std::mt19937_64 rng(1407);
    std::uniform_real_distribution<double> dd(0.1, 10);
    for (int i = 0; i < 300; ++i) {
        const double d = (i % 2 ? 1 : -1) * dd(rng);
        auto m = rpi_perspective(d);
        ASSERT_TRUE(m.ok());
        EXPECT_EQ(at(*m, 3, 2), 1 / d);
        EXPECT_EQ(at(*m, 3, 3), 0.0);
        Vec3 p = rand_vec(rng, -10, 10);
        if (std::fabs(p.z) < 0.1) p.z = 0.1;
        const Vec3 q = divide(*m, p);
        EXPECT_NEAR(q.x, d * p.x / p.z, 1e-12 * (1 + std::fabs(q.x)));
        EXPECT_NEAR(q.y, d * p.y / p.z, 1e-12 * (1 + std::fabs(q.y)));
        EXPECT_NEAR(q.z, d, 1e-12 * std::fabs(d));   // every point lands on the image plane z = d
    }
}

TEST(ViewingRpi, PaTakesXyzToXyOverZOverDPlusOne) {
    std::mt19937_64 rng(1408);
    for (int i = 0; i < 300; ++i) {
        const double d = 0.5 + i * 0.1;
        auto m = rpi_alternate(d);
        ASSERT_TRUE(m.ok());
        Vec3 p = rand_vec(rng, -10, 10);
        const double w = p.z / d + 1;
        if (std::fabs(w) < 0.05) continue;
        const Vec3 q = divide(*m, p);
        EXPECT_NEAR(q.x, p.x / w, 1e-11 * (1 + std::fabs(q.x)));
        EXPECT_NEAR(q.y, p.y / w, 1e-11 * (1 + std::fabs(q.y)));
        EXPECT_EQ(q.z, 0.0);
    }
    // the eye's plane z = -d goes to infinity (w = 0), the eye itself nowhere; the image plane z = 0 is kept pointwise
    auto m = rpi_alternate(4);
    ASSERT_TRUE(m.ok());
    EXPECT_EQ(perspective_divide(*m * Vec4(1, 0, -4, 1)).side, Side::EyePlane);
    EXPECT_TRUE(perspective_divide(*m * Vec4(0, 0, -4, 1)).vanishes);
    EXPECT_EQ(divide(*m, Vec3(3, -2, 0)), Vec3(3, -2, 0));
}

TEST(ViewingRpi, PaConvergesToPoAsDGoesToInfinity) {
    const Mat4 po = rpi_ortho();
    const Vec3 p(3, -2, 7);
    double last_m = INFINITY, last_p = INFINITY;
    for (double d = 1; d <= 1e12; d *= 10) {
        auto m = rpi_alternate(d);
        ASSERT_TRUE(m.ok());
        const double em = max_diff(*m, po);
        EXPECT_DOUBLE_EQ(em, 1 / d);                  // the only difference: 1/d in row 4, column 3
        EXPECT_LT(em, last_m) << d;
        const double ep = glm::length(divide(*m, p) - divide(po, p));
        EXPECT_LT(ep, last_p) << d;                   // the picture of a point converges too
        EXPECT_LT(ep, 2 * glm::length(Vec2(p)) * std::fabs(p.z) / d + 1e-15) << d;   // like 1/d
        last_m = em;
        last_p = ep;
    }
    EXPECT_LT(last_p, 1e-10);
}

TEST(ViewingRpi, DZeroOrNotFiniteIsRefused) {
    for (double d : {0.0, -0.0, (double)NAN, (double)INFINITY, 1e-320}) {
        int arg = -1;
        expect_bad(rpi_perspective(d, &arg), d == 1e-320 ? Errc::Range : Errc::Invalid, 0, arg, "P(d)");
        arg = -1;
        expect_bad(rpi_alternate(d, &arg), d == 1e-320 ? Errc::Range : Errc::Invalid, 0, arg, "Pa(d)");
    }
    EXPECT_NE(rpi_perspective(0).error().find("d must not be 0"), std::string::npos);
}

// ---- 3. The divide -----------------------------------------------------------------------------------
TEST(ViewingDivide, FrontEyePlaneBehindAndNothing) {
    Divided f = perspective_divide({2, 4, -2, 2});
    EXPECT_EQ(f.side, Side::Front);
    EXPECT_EQ(f.ndc, Vec3(1, 2, -1));
    EXPECT_FALSE(f.inside);
    EXPECT_TRUE(perspective_divide({0.5, -0.5, 0, 1}).inside);
    Divided e = perspective_divide({1, 2, 3, 0});
    EXPECT_EQ(e.side, Side::EyePlane);
    EXPECT_EQ(e.direction, Vec3(1, 2, 3));
    EXPECT_EQ(perspective_divide({1, 2, 3, 1e-14}).side, Side::EyePlane);   // within kWTol of 0
    Divided b = perspective_divide({1, 0, 0, -2});
    EXPECT_EQ(b.side, Side::Behind);
    EXPECT_EQ(b.ndc, Vec3(-0.5, 0, 0));
    EXPECT_FALSE(b.inside);
    EXPECT_TRUE(perspective_divide({0, 0, 0, 0}).vanishes);
    EXPECT_STREQ(side_name(Side::Behind), "behind");
    // never NaN or Inf for extreme finite inputs
    std::mt19937_64 rng(1409);
    std::uniform_real_distribution<double> ex(-300, 300), s(-1, 1);
    for (int i = 0; i < 2000; ++i) {
        Vec4 c;
        for (int k = 0; k < 4; ++k) c[k] = s(rng) * std::pow(10.0, ex(rng));
        const Divided d = perspective_divide(c);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(std::isfinite(d.ndc[k]));
            EXPECT_TRUE(std::isfinite(d.direction[k]));
        }
    }
}

TEST(ViewingDivide, APointBehindThePerspectiveEyeIsReportedAsSuch) {
    auto p = perspective(60, 1, 1, 10);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(perspective_divide(*p * Vec4(0, 0, 3, 1)).side, Side::Behind);     // z_eye > 0: behind
    EXPECT_EQ(perspective_divide(*p * Vec4(1, 1, 0, 1)).side, Side::EyePlane);   // z_eye = 0: the eye's plane
    EXPECT_EQ(perspective_divide(*p * Vec4(0, 0, -3, 1)).side, Side::Front);
}

// ---- 4. The viewport ------------------------------------------------------------------------------
TEST(ViewingViewport, NdcToPixelsYUpAndBack) {
    auto vp = make_viewport(10, 20, 640, 480);
    ASSERT_TRUE(vp.ok());
    EXPECT_EQ(ndc_to_window({-1, -1, -1}, *vp), Vec3(10, 20, 0));     // lower-left, near
    EXPECT_EQ(ndc_to_window({1, 1, 1}, *vp), Vec3(650, 500, 1));      // upper-right, far
    EXPECT_EQ(ndc_to_window({0, 0, 0}, *vp), Vec3(330, 260, 0.5));
    EXPECT_EQ(canvas_y(500, 520), 20.0);                              // the top row of a 520-high canvas
    EXPECT_EQ(canvas_y(canvas_y(37, 520), 520), 37.0);
    std::mt19937_64 rng(1410);
    for (int i = 0; i < 100; ++i) {
        const Vec3 n = rand_vec(rng, -1, 1);
        const Vec3 back = window_to_ndc(ndc_to_window(n, *vp), *vp);
        EXPECT_LT(glm::length(back - n), 1e-14);
    }
}

TEST(ViewingViewport, BadInputsNameTheirArgument) {
    int arg = -1;
    expect_bad(make_viewport(0, 0, 0, 10, &arg), Errc::Invalid, 2, arg, "width 0");
    arg = -1;
    expect_bad(make_viewport(0, 0, 10, -1, &arg), Errc::Invalid, 3, arg, "height < 0");
    arg = -1;
    expect_bad(make_viewport(NAN, 0, 10, 10, &arg), Errc::Invalid, 0, arg, "x NaN");
    arg = -1;
    expect_bad(make_viewport(0, 0, kMaxViewportSize * 2, 10, &arg), Errc::Range, 2, arg, "too wide");
    EXPECT_TRUE(make_viewport(0, 0, kMaxViewportSize, kMaxViewportSize).ok());
}

// ---- 5. Depth -------------------------------------------------------------------------------------
TEST(ViewingDepth, NearToMinusOneFarToOneAsTheMatrixDoes) {
    for (auto kind : {Projection::Perspective, Projection::Orthographic}) {
        EXPECT_NEAR(*ndc_depth(-0.5, 0.5, 50, kind), -1, 1e-15);
        EXPECT_NEAR(*ndc_depth(-50, 0.5, 50, kind), 1, 1e-15);
    }
    auto p = perspective(50, 1.5, 0.5, 50);
    auto o = ortho(-1, 1, -1, 1, 0.5, 50);
    std::mt19937_64 rng(1411);
    std::uniform_real_distribution<double> z(-50, -0.5);
    for (int i = 0; i < 200; ++i) {
        const double ze = z(rng);
        EXPECT_NEAR(*ndc_depth(ze, 0.5, 50), divide(*p, Vec3(0.1, 0.2, ze)).z, 1e-12);
        EXPECT_NEAR(*ndc_depth(ze, 0.5, 50, Projection::Orthographic), divide(*o, Vec3(0.1, 0.2, ze)).z, 1e-12);
        EXPECT_NEAR(*eye_depth(*ndc_depth(ze, 0.5, 50), 0.5, 50), ze, 1e-9 * std::fabs(ze));
        EXPECT_NEAR(*eye_depth(*ndc_depth(ze, 0.5, 50, Projection::Orthographic), 0.5, 50, Projection::Orthographic), ze,
                    1e-12 * std::fabs(ze));
    }
}

TEST(ViewingDepth, OrderIsKeptForRandomPairsThroughTheWholePipeline) {
    std::mt19937_64 rng(1412);
    std::uniform_real_distribution<double> s(-1, 1), zz(0.1, 100);
    auto p = perspective(60, 1.3, 0.1, 100);
    ASSERT_TRUE(p.ok());
    for (int i = 0; i < 1000; ++i) {
        const Cam c = random_cam(rng);
        auto v = look_at(c.eye, c.target, c.up);
        ASSERT_TRUE(v.ok());
        const Mat4 inv_v = *inverse(*v);
        // two points in the view volume, at eye depths z1 != z2, anywhere across the picture
        const double d1 = zz(rng), d2 = zz(rng);
        if (std::fabs(d1 - d2) < 1e-6) continue;
        const Vec3 e1(s(rng) * d1 * 0.5, s(rng) * d1 * 0.5, -d1), e2(s(rng) * d2 * 0.5, s(rng) * d2 * 0.5, -d2);
        const Vec3 w1 = Vec3(inv_v * Vec4(e1, 1.0)), w2 = Vec3(inv_v * Vec4(e2, 1.0));
        const double z1 = divide(*p * *v, w1).z, z2 = divide(*p * *v, w2).z;
        EXPECT_EQ(d1 < d2, z1 < z2) << i << ": the nearer point must have the smaller depth";
    }
}

TEST(ViewingDepth, PrecisionIsLostTowardFar) {
    const double n = 0.1, f = 100;
    // the slope falls like 1/z^2, so one 24-bit depth step spans (z/n)^2 times more eye space at z than at near
    const double at_near = *depth_step_eye(-n, n, f), at_far = *depth_step_eye(-f, n, f);
    EXPECT_NEAR(at_far / at_near, (f / n) * (f / n), 1e-6 * (f / n) * (f / n));
    EXPECT_LT(at_near, 1e-8);
    EXPECT_GT(at_far, 5e-3);     // about 6 mm at 100 m with near at 10 cm
    double last = 0;
    for (double z = -n; z >= -f; z *= 1.5) {
        const double step = *depth_step_eye(z, n, f);
        EXPECT_GT(step, last) << z;
        last = step;
    }
    // half of the NDC depth range covers only the first 2n / (1 + n/f) of eye space
    EXPECT_NEAR(*ndc_depth(-2 * n * f / (f + n), n, f), 0, 1e-12);
    // orthographic: the same step everywhere
    EXPECT_DOUBLE_EQ(*depth_step_eye(-n, n, f, 24, Projection::Orthographic), *depth_step_eye(-f, n, f, 24, Projection::Orthographic));
    EXPECT_NEAR(*ndc_depth_slope(-1, 1, 3), -2 * 3 * 1 / 2.0, 1e-15);
}

TEST(ViewingDepth, BadInputsAreRefused) {
    EXPECT_EQ(ndc_depth(0, 1, 10).code(), Errc::Invalid);           // the eye's plane
    EXPECT_EQ(ndc_depth(-1, 0, 10).code(), Errc::Invalid);          // near 0
    EXPECT_EQ(ndc_depth(-1, 1, 1).code(), Errc::Invalid);           // near == far
    EXPECT_EQ(ndc_depth(NAN, 1, 10).code(), Errc::Invalid);
    EXPECT_TRUE(ndc_depth(0, -1, 1, Projection::Orthographic).ok());
    EXPECT_EQ(depth_step_eye(-1, 1, 10, 0).code(), Errc::Invalid);  // bits
    EXPECT_EQ(depth_step_eye(-1, 1, 10, 60).code(), Errc::Invalid);
    EXPECT_EQ(eye_depth(11.0 / 9.0, 1, 10).code(), Errc::Range);    // (f + n)/(f - n): z_eye at infinity
    EXPECT_EQ(eye_depth(INFINITY, 1, 10).code(), Errc::Invalid);
    EXPECT_NE(ndc_depth(0, 1, 10).error().find("z_eye"), std::string::npos);
}

// ---- 6. The pipeline ------------------------------------------------------------------------------
TEST(ViewingTrace, EachStageThenTheDivideThenPixels) {
    Pipeline pl;
    pl.model = translate3(1, 0, 0);
    pl.view = *look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    pl.projection = *perspective(90, 2, 1, 10);
    pl.viewport = *make_viewport(0, 0, 800, 400);
    auto t = trace_point(pl, {1, 1, 0, 1});
    ASSERT_TRUE(t.ok()) << t.error();
    EXPECT_EQ(t->world, Vec4(2, 1, 0, 1));
    EXPECT_EQ(t->eye, Vec4(2, 1, -5, 1));
    EXPECT_NEAR(t->clip.w, 5, 1e-15);
    EXPECT_EQ(t->divide.side, Side::Front);
    EXPECT_TRUE(t->divide.inside);
    EXPECT_NEAR(t->divide.ndc.x, 0.2, 1e-15);   // x / (aspect tan 45 * 5) = 2 / 10
    EXPECT_NEAR(t->divide.ndc.y, 0.2, 1e-15);
    ASSERT_TRUE(t->has_window);
    EXPECT_NEAR(t->window.x, 480, 1e-12);
    EXPECT_NEAR(t->window.y, 240, 1e-12);
    EXPECT_TRUE(t->notes.empty());
    // behind the eye: no pixel, a note
    auto b = trace_point(pl, {0, 0, 8, 1});
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->divide.side, Side::Behind);
    EXPECT_FALSE(b->has_window);
    ASSERT_EQ(b->notes.size(), 1u);
    // outside the view volume: a pixel (off the viewport) and a note
    auto o = trace_point(pl, {0, 0, -20, 1});
    ASSERT_TRUE(o.ok());
    EXPECT_FALSE(o->divide.inside);
    EXPECT_EQ(o->notes.size(), 1u);
    // on the eye's plane
    auto e = trace_point(pl, {0, 3, 5, 1});
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e->divide.side, Side::EyePlane);
    EXPECT_FALSE(e->has_window);
    // no viewport: stops at NDC
    pl.viewport.reset();
    EXPECT_FALSE(trace_point(pl, {1, 1, 0, 1})->has_window);
}

TEST(ViewingTrace, BadInputsAreRefused) {
    Pipeline pl;
    EXPECT_EQ(trace_point(pl, {NAN, 0, 0, 1}).code(), Errc::Invalid);
    pl.model = scale3(1e300);
    pl.view = scale3(1e300);
    auto r = trace_point(pl, {1, 1, 1, 1});
    EXPECT_EQ(r.code(), Errc::Range);
    EXPECT_NE(r.error().find("eye"), std::string::npos);
    pl.view[0][0] = INFINITY;
    EXPECT_EQ(trace_point(pl, {1, 1, 1, 1}).code(), Errc::Invalid);
    Pipeline po;
    po.projection = rpi_ortho();
    auto z = trace_point(po, {0, 0, 0, 0});
    ASSERT_TRUE(z.ok());
    EXPECT_TRUE(z->divide.vanishes);
    EXPECT_EQ(z->notes.size(), 1u);
}
}  // namespace t_viewing_test
