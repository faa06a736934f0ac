// mat_test_util.hpp — the tests' one measure of how far apart two matrices are: the largest |difference|
// of an entry, for 3x3 and 4x4 matrices alike.
#pragma once
#include <algorithm>
#include <cmath>

#include "transform3d.hpp"

namespace tl::test {

inline double max_diff(const Mat3& a, const Mat3& b) {
    double d = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(at(a, r, c) - at(b, r, c)));
    return d;
}

inline double max_diff(const Mat4& a, const Mat4& b) {
    double d = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d = std::max(d, std::fabs(at(a, r, c) - at(b, r, c)));
    return d;
}

}  // namespace tl::test
