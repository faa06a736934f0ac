// expmap.hpp — the exponential map: a rotation vector r (axis r/|r|, angle θ = |r|, in degrees) <-> a
// rotation matrix.
//   exp: R = Rodrigues(|r|, r/|r|), the identity for r = 0
//   log: θ = acos((tr R - 1) / 2), axis from (R - R^T) / (2 sin θ); the shells handled:
//        θ = 0 (any axis: reported as (0, 0, 0) and axis (1, 0, 0) with `at_zero`), θ = 180 (the axis from
//        the diagonal of (R + I) / 2, sign chosen with its largest component positive, `at_pi`), and
//        near both a formula with no cancellation. Never NaN.
#pragma once

#include "../transform2d.hpp"

namespace tl {

Mat3 exp_map(Vec3 r_deg);

struct AxisAngle {
    Vec3 axis{1, 0, 0};                                // unit
    double angle_deg = 0;                              // in [0, 180]
    Vec3 rotation_vector_deg{0.0};                     // axis * angle
    bool at_zero = false;                              // the identity: the axis is arbitrary
    bool at_pi = false;                                // a half turn: axis and -axis are the same rotation
};
// Precondition: m a rotation matrix (within a small tolerance).
AxisAngle log_map(const Mat3& m);

}  // namespace tl
