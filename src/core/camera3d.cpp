// camera3d.cpp — see camera3d.hpp. The view and projection are viewing::look_at and
// viewing::perspective (written out element by element there, and tested against GLM's own).
#include "camera3d.hpp"

#include "viewing/viewing.hpp"

#include <algorithm>
#include <cmath>

namespace tl {
namespace {
constexpr double kPi = 3.14159265358979323846;
bool finite3(Vec3d v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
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
    auto v = viewing::look_at(eye(), target_, Vec3d(0, 1, 0));
    return v.ok() ? v.value() : Mat4(1.0);                  // cannot fail: pitch < 90°, distance > 0
}

Mat4 OrbitCamera::projection(double aspect) const {
    if (!std::isfinite(aspect) || !(aspect > 0)) aspect = 1.0;
    // near/far bracket the scene around the target: generous in depth, never near ≤ 0
    const double n = std::max(distance_ * 0.01, 1e-4);
    const double f = distance_ * 10.0 + 10.0;
    // a portrait canvas: the field of view across is fovy, so what frame() fits also fits sideways
    const double fovy = aspect >= 1.0 ? fovy_ : 2.0 * std::atan(std::tan(fovy_ / 2) / aspect);
    auto p = viewing::perspective(fovy * 180.0 / kPi, aspect, n, f);
    return p.ok() ? p.value() : Mat4(1.0);
}

}  // namespace tl
