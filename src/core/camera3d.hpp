// camera3d.hpp — the 3D renderers' orbit camera, on GLM (double precision):
//   OrbitCamera   yaw / pitch / distance around a target → eye → view matrix and projection
// Its matrices are gluLookAt and gluPerspective, written out in camera3d.cpp without error messages (the
// camera's own state is always valid); the lecture's checked versions are viewing/viewing.hpp's.
// Column vectors, p' = M p, GLM column-major storage (m[col][row]).
#pragma once
#include <glm/glm.hpp>

#include "result.hpp"

namespace tl {

using Mat4 = glm::dmat4;
using Vec3d = glm::dvec3;
using Vec4d = glm::dvec4;

// An orbit camera: the eye sits on a sphere of radius `distance` around `target`, at longitude
// `yaw` (about the world y axis, 0 = on the +z axis) and latitude `pitch` (clamped to ±89°, so the
// view direction never becomes parallel to the world up axis y and the view matrix is always defined).
class OrbitCamera {
public:
    OrbitCamera() = default;
    double yaw() const { return yaw_; }                  // radians
    double pitch() const { return pitch_; }              // radians, in [−max_pitch, max_pitch]
    double distance() const { return distance_; }
    Vec3d target() const { return target_; }
    double fovy() const { return fovy_; }                // radians

    void set_target(Vec3d t);                            // ignored when not finite
    void set_angles(double yaw, double pitch);           // yaw wrapped to (−π, π], pitch clamped
    void rotate(double dyaw, double dpitch);             // add to the angles (drag / arrow keys)
    void set_distance(double d);                         // clamped to [min_distance, max_distance]
    void zoom(double factor);                            // distance *= factor (factor > 0), clamped
    void set_distance_limits(double min_d, double max_d);// 0 < min_d ≤ max_d, else ignored
    void set_fovy(double fovy);                          // radians, clamped to [5°, 120°]
    // Aim at the sphere (center, radius) and pick the distance that fits it in the vertical field of view.
    void frame(Vec3d center, double radius);

    Vec3d eye() const;                                   // target + distance · (cos p sin y, sin p, cos p cos y)
    Mat4 view() const;                                   // look_at(eye, target, +y); always valid
    // perspective with near/far around the target sphere; fovy is the field of view of the shorter
    // side: on a portrait canvas (aspect < 1) the vertical one widens to 2·atan(tan(fovy/2) / aspect),
    // so the sphere frame() fits in the height also fits in the width.
    Mat4 projection(double aspect) const;
    Mat4 view_projection(double aspect) const { return projection(aspect) * view(); }

    static constexpr double max_pitch = 89.0 * 3.14159265358979323846 / 180.0;

private:
    Vec3d target_{0.0};
    double yaw_ = 0.6, pitch_ = 0.45, distance_ = 3.0, fovy_ = 45.0 * 3.14159265358979323846 / 180.0;
    double min_distance_ = 0.05, max_distance_ = 1000.0;
};

}  // namespace tl
