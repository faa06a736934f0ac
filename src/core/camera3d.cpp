// camera3d.cpp — see camera3d.hpp. The matrices are written out element by element as in the
// lecture (not delegated to glm::lookAt/perspective) so the code doubles as their derivation;
// the tests compare them with GLM's own.
#include "camera3d.hpp"

#include <algorithm>
#include <cmath>

namespace tl {
namespace {
constexpr double kPi = 3.14159265358979323846;
bool finite3(Vec3d v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

Result<Mat4> look_at(Vec3d eye, Vec3d target, Vec3d up) {
    if (!finite3(eye) || !finite3(target) || !finite3(up))
        return Result<Mat4>::fail("look_at: eye, target and up must be finite numbers");
    const Vec3d back = eye - target;                       // w axis points from the target to the eye
    const double len = glm::length(back);
    if (!(len > 1e-12)) return Result<Mat4>::fail("look_at: the eye is on the target (no view direction)");
    const Vec3d w = back / len;
    const Vec3d c = glm::cross(up, w);
    const double clen = glm::length(c);
    if (!(clen > 1e-9 * std::max(1.0, glm::length(up))))
        return Result<Mat4>::fail("look_at: up is parallel to the view direction (or zero)");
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

Result<Mat4> perspective(double fovy, double aspect, double n, double f) {
    if (!std::isfinite(fovy) || !(fovy > 0) || !(fovy < kPi))
        return Result<Mat4>::fail("perspective: the field of view must lie strictly between 0 and 180 degrees");
    if (!std::isfinite(aspect) || !(aspect > 0))
        return Result<Mat4>::fail("perspective: the aspect ratio (width / height) must be positive");
    if (!std::isfinite(n) || !std::isfinite(f) || !(n > 0) || !(f > n))
        return Result<Mat4>::fail("perspective: need 0 < near < far");
    const double t = 1.0 / std::tan(fovy / 2);             // cot(fovy / 2)
    Mat4 m(0.0);
    m[0][0] = t / aspect;
    m[1][1] = t;
    m[2][2] = -(f + n) / (f - n);
    m[3][2] = -2.0 * f * n / (f - n);
    m[2][3] = -1.0;                                        // w_clip = −z_eye
    return m;
}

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
    auto v = look_at(eye(), target_, Vec3d(0, 1, 0));
    return v.ok() ? v.value() : Mat4(1.0);                  // cannot fail: pitch < 90°, distance > 0
}

Mat4 OrbitCamera::projection(double aspect) const {
    if (!std::isfinite(aspect) || !(aspect > 0)) aspect = 1.0;
    // near/far bracket the scene around the target: generous in depth, never near ≤ 0
    const double n = std::max(distance_ * 0.01, 1e-4);
    const double f = distance_ * 10.0 + 10.0;
    // a portrait canvas: the field of view across is fovy, so what frame() fits also fits sideways
    const double fovy = aspect >= 1.0 ? fovy_ : 2.0 * std::atan(std::tan(fovy_ / 2) / aspect);
    auto p = perspective(fovy, aspect, n, f);
    return p.ok() ? p.value() : Mat4(1.0);
}

}  // namespace tl
