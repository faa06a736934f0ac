// camera3d.cpp — see camera3d.hpp. The orbit camera's view and projection are gluLookAt and
// gluPerspective written out here without messages (its own state is always valid), not through
// viewing::look_at/perspective: their error texts would add 1.3 KiB gzipped to the 2D module, which
// holds the 3D IFS view and has a size budget (e2e.size-budget). camera3d_test compares both with GLM.
#include "camera3d.hpp"

#include <algorithm>
#include <cmath>

#include "numbers.hpp"
#include "transform2d.hpp"

namespace tl {
namespace {

// gluLookAt: rows u, v, w of the camera and -R·eye; identity when eye = target or up is along the view
Mat4 orbit_view(Vec3d eye, Vec3d target, Vec3d up) {
    const Vec3d back = eye - target;                       // w axis points from the target to the eye
    const double len = glm::length(back);
    if (!(len > 1e-12)) return Mat4(1.0);
    const Vec3d w = back / len;
    const Vec3d c = glm::cross(up, w);
    const double clen = glm::length(c);
    if (!(clen > 1e-9 * std::max(1.0, glm::length(up)))) return Mat4(1.0);
    const Vec3d u = c / clen;                              // right
    const Vec3d v = glm::cross(w, u);                      // true up
    Mat4 m(1.0);
    // rows of the rotation are u, v, w; GLM stores columns: m[col][row]
    m[0][0] = u.x; m[1][0] = u.y; m[2][0] = u.z; m[3][0] = -glm::dot(u, eye);
    m[0][1] = v.x; m[1][1] = v.y; m[2][1] = v.z; m[3][1] = -glm::dot(v, eye);
    m[0][2] = w.x; m[1][2] = w.y; m[2][2] = w.z; m[3][2] = -glm::dot(w, eye);
    m[0][3] = 0;   m[1][3] = 0;   m[2][3] = 0;   m[3][3] = 1;
    return m;
}

// gluPerspective (fovy in radians, in (0, π); aspect > 0; 0 < n < f: the callers keep these)
Mat4 orbit_projection(double fovy, double aspect, double n, double f) {
    const double t = 1.0 / std::tan(fovy / 2);             // cot(fovy / 2)
    Mat4 m(0.0);
    m[0][0] = t / aspect;
    m[1][1] = t;
    m[2][2] = -(f + n) / (f - n);
    m[3][2] = -2.0 * f * n / (f - n);
    m[2][3] = -1.0;                                        // w_clip = −z_eye
    return m;
}

}  // namespace

void OrbitCamera::set_target(Vec3d t) { if (finite3(t)) target_ = t; }

void OrbitCamera::set_angles(double yaw, double pitch) {
    if (!std::isfinite(yaw) || !std::isfinite(pitch)) return;
    yaw = std::remainder(yaw, 2 * kPi);                    // (−π, π]
    yaw_ = yaw;
    pitch_ = std::clamp(pitch, -max_pitch, max_pitch);
}

void OrbitCamera::rotate(double dyaw, double dpitch) { set_angles(yaw_ + dyaw, pitch_ + dpitch); }

void OrbitCamera::set_distance(double d) {
    if (!std::isfinite(d)) return;
    distance_ = std::clamp(d, min_distance_, max_distance_);
}

void OrbitCamera::zoom(double factor) {
    if (!std::isfinite(factor) || !(factor > 0)) return;
    set_distance(distance_ * factor);
}

void OrbitCamera::set_distance_limits(double min_d, double max_d) {
    if (!std::isfinite(min_d) || !std::isfinite(max_d) || !(min_d > 0) || !(max_d >= min_d)) return;
    min_distance_ = min_d;
    max_distance_ = max_d;
    set_distance(distance_);
}

void OrbitCamera::set_fovy(double fovy) {
    if (!std::isfinite(fovy)) return;
    fovy_ = std::clamp(fovy, 5.0 * kPi / 180.0, 120.0 * kPi / 180.0);
}

void OrbitCamera::frame(Vec3d center, double radius) {
    if (!finite3(center) || !std::isfinite(radius) || !(radius > 0)) return;
    target_ = center;
    set_distance_limits(radius * 0.2, radius * 100.0);
    set_distance(radius / std::sin(fovy_ / 2) * 1.05);     // the sphere just fits, 5 % margin
}

Vec3d OrbitCamera::eye() const {
    const double cp = std::cos(pitch_);
    return target_ + distance_ * Vec3d(cp * std::sin(yaw_), std::sin(pitch_), cp * std::cos(yaw_));
}

Mat4 OrbitCamera::view() const {
    return orbit_view(eye(), target_, Vec3d(0, 1, 0));     // never degenerate: pitch < 90°, distance > 0
}

Mat4 OrbitCamera::projection(double aspect) const {
    if (!std::isfinite(aspect) || !(aspect > 0)) aspect = 1.0;
    // near/far bracket the scene around the target: generous in depth, never near ≤ 0
    const double n = std::max(distance_ * 0.01, 1e-4);
    const double f = distance_ * 10.0 + 10.0;
    // a portrait canvas: the field of view across is fovy, so what frame() fits also fits sideways
    const double fovy = aspect >= 1.0 ? fovy_ : 2.0 * std::atan(std::tan(fovy_ / 2) / aspect);
    return orbit_projection(fovy, aspect, n, f);
}

}  // namespace tl
