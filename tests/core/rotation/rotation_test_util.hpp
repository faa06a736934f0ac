// rotation_test_util.hpp — seeded random rotations and matrix comparisons for the rotation tests
// (max_diff: mat_test_util.hpp).
#pragma once
#include <cmath>
#include <random>

#include "rotation/quaternion.hpp"
#include "transform2d.hpp"
#include "../mat_test_util.hpp"

namespace tl::test {

constexpr int kSamples = 2000;   // random cases per property
constexpr unsigned kSeed = 20261216;

inline bool finiteq(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// |a - b| for angles in degrees, modulo 360.
inline double angle_diff(double a, double b) {
    const double d = std::fmod(std::fabs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

// Reference rotations with the standard library's sin/cos (no snapping to multiples of 30/45 degrees:
// an angle 1e-9 degrees off 90 stays off 90).
inline Mat3 ref_axis_rotation(int axis, double deg) {
    const double r = deg * (3.14159265358979323846 / 180), s = std::sin(r), c = std::cos(r);
    if (axis == 0) return from_rows({1, 0, 0, 0, c, -s, 0, s, c});
    if (axis == 1) return from_rows({c, 0, s, 0, 1, 0, -s, 0, c});
    return from_rows({c, -s, 0, s, c, 0, 0, 0, 1});
}

// Uniformly distributed rotations: a normalized 4D Gaussian.
class RandomRotations {
public:
    explicit RandomRotations(unsigned seed = kSeed) : gen_(seed) {}
    Quat quat() {
        for (;;) {
            Quat q{g_(gen_), g_(gen_), g_(gen_), g_(gen_)};
            const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
            if (n < 1e-3) continue;
            return Quat{q.w / n, q.x / n, q.y / n, q.z / n};
        }
    }
    Mat3 matrix() { return to_matrix(quat()); }
    Vec3 unit_vector() {
        for (;;) {
            Vec3 v(g_(gen_), g_(gen_), g_(gen_));
            const double n = std::sqrt(glm::dot(v, v));
            if (n > 1e-3) return v / n;
        }
    }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    std::mt19937& gen() { return gen_; }

private:
    std::mt19937 gen_;
    std::normal_distribution<double> g_{0.0, 1.0};
};

}  // namespace tl::test
