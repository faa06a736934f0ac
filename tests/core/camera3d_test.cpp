// camera3d_test.cpp — the orbit camera: its matrices against GLM's own, the eye on its sphere, the
// clamps, garbage ignored, and frame() fitting a sphere at every aspect.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "camera3d.hpp"
#include "numbers.hpp"

namespace t_camera3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace {
using tl::Mat4;
using tl::Vec3d;
using tl::Vec4d;
using tl::kPi;

void expect_mat_near(const Mat4& a, const Mat4& b, double tol = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "element row " << r << " col " << c;
}
Vec3d apply(const Mat4& m, Vec3d p) {
    Vec4d h = m * Vec4d(p, 1.0);
    return Vec3d(h) / h.w;
}
}  // namespace

// The orbit camera's matrices are gluLookAt with up = +y and gluPerspective (viewing::look_at and
// viewing::perspective, tested against GLM in viewing/viewing_test.cpp): here against GLM directly.
TEST(Camera3d, OrbitViewAndProjectionAreGluLookAtAndGluPerspective) {
    tl::OrbitCamera cam;
    cam.set_target(Vec3d(0.5, -1, 0.25));
    cam.set_distance(6.0);
    cam.set_angles(0.7, -0.4);
    expect_mat_near(cam.view(), glm::lookAtRH(cam.eye(), cam.target(), Vec3d(0, 1, 0)));
    const double n = std::max(cam.distance() * 0.01, 1e-4), f = cam.distance() * 10.0 + 10.0;
    expect_mat_near(cam.projection(16.0 / 9.0), glm::perspectiveRH_NO(cam.fovy(), 16.0 / 9.0, n, f));
    // the eye maps to the origin, the target onto the -z axis at its distance
    EXPECT_NEAR(glm::length(apply(cam.view(), cam.eye())), 0.0, 1e-12);
    EXPECT_NEAR(apply(cam.view(), cam.target()).z, -6.0, 1e-12);
}

TEST(Camera3d, OrbitEyeLiesOnTheSphereAndViewLooksAtTarget) {
    tl::OrbitCamera cam;
    cam.set_target(Vec3d(1, 2, 3));
    cam.set_distance(4.0);
    cam.set_angles(0.0, 0.0);
    EXPECT_NEAR(cam.eye().x, 1.0, 1e-12);
    EXPECT_NEAR(cam.eye().z, 7.0, 1e-12);                  // yaw 0, pitch 0: on the +z side
    for (double yaw : {-2.5, 0.3, 1.7}) {
        for (double pitch : {-1.2, 0.0, 0.9}) {
            cam.set_angles(yaw, pitch);
            EXPECT_NEAR(glm::length(cam.eye() - cam.target()), 4.0, 1e-12);
            Vec3d t = apply(cam.view(), cam.target());
            EXPECT_NEAR(t.x, 0.0, 1e-12);
            EXPECT_NEAR(t.y, 0.0, 1e-12);
            EXPECT_NEAR(t.z, -4.0, 1e-12);
        }
    }
}

TEST(Camera3d, OrbitClampsPitchAndDistanceAndIgnoresGarbage) {
    tl::OrbitCamera cam;
    cam.set_angles(0.0, 0.0);
    cam.rotate(0.0, 10.0);                                  // far past the pole
    EXPECT_DOUBLE_EQ(cam.pitch(), tl::OrbitCamera::max_pitch);
    cam.rotate(7.0, -20.0);
    EXPECT_DOUBLE_EQ(cam.pitch(), -tl::OrbitCamera::max_pitch);
    EXPECT_LE(std::abs(cam.yaw()), kPi);                    // wrapped
    EXPECT_NEAR(cam.yaw(), 7.0 - 2 * kPi, 1e-12);
    cam.set_distance_limits(1.0, 10.0);
    cam.zoom(1e6);
    EXPECT_DOUBLE_EQ(cam.distance(), 10.0);
    cam.zoom(1e-9);
    EXPECT_DOUBLE_EQ(cam.distance(), 1.0);
    cam.zoom(-2.0);
    cam.zoom(NAN);
    cam.set_distance(INFINITY);
    cam.set_angles(NAN, 0.1);
    EXPECT_DOUBLE_EQ(cam.distance(), 1.0);
    EXPECT_NEAR(cam.pitch(), -tl::OrbitCamera::max_pitch, 1e-15);
    // the view is always a valid rigid motion, even at the pole
    glm::dmat3 r(cam.view());
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-9);
}

TEST(Camera3d, FrameFitsTheSphereInTheFieldOfView) {
    tl::OrbitCamera cam;
    cam.frame(Vec3d(0.5, 0.5, 0.5), std::sqrt(3.0) / 2);
    // the 8 corners of the unit cube (inside the sphere) all land inside the clip volume, also on a
    // portrait canvas (a phone: 390 × 844 CSS px), where the field of view across is the 45° one
    for (const double aspect : {1.0, 16.0 / 9.0, 390.0 / 844.0, 0.2}) {
        const Mat4 vp = cam.view_projection(aspect);
        double widest = 0;
        for (int i = 0; i < 8; ++i) {
            Vec3d c(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            Vec3d ndc = apply(vp, c);
            EXPECT_LE(std::abs(ndc.x), 1.0) << "aspect " << aspect;
            EXPECT_LE(std::abs(ndc.y), 1.0) << "aspect " << aspect;
            EXPECT_LE(std::abs(ndc.z), 1.0);
            widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
        }
        EXPECT_GT(widest, 0.5) << "aspect " << aspect;      // fitted (across or up), not shrunk to a speck
    }
    EXPECT_GT(cam.distance(), std::sqrt(3.0) / 2);
    // landscape keeps the vertical field of view of gluPerspective; portrait widens it
    const double n = std::max(cam.distance() * 0.01, 1e-4), f = cam.distance() * 10.0 + 10.0;
    expect_mat_near(cam.projection(16.0 / 9.0), glm::perspectiveRH_NO(cam.fovy(), 16.0 / 9.0, n, f));
    const double a = 0.5;
    expect_mat_near(cam.projection(a), glm::perspectiveRH_NO(2 * std::atan(std::tan(cam.fovy() / 2) / a), a, n, f));
}
}  // namespace t_camera3d_test
