// viewing_test_util.hpp — what the viewing tests share: seeded random vectors and cameras, and the check that
// a JSON report holds only finite numbers and no -0.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "viewing/viewing.hpp"
#include "../mat_test_util.hpp"

namespace tl::viewing::vtest {

// A vector with each coordinate uniform in [lo, hi).
inline Vec3 rand_vec(std::mt19937_64& rng, double lo, double hi) {
    std::uniform_real_distribution<double> u(lo, hi);
    return Vec3(u(rng), u(rng), u(rng));
}

// A random world-to-camera matrix: eye and target at least 2 apart, up at least 0.2 off the view direction.
inline Mat4 random_view(std::mt19937_64& rng) {
    for (;;) {
        const Vec3 eye = rand_vec(rng, -10, 10), target = rand_vec(rng, -3, 3), up = rand_vec(rng, -1, 1);
        if (glm::length(eye - target) < 2) continue;
        if (auto v = look_at(eye, target, up); v.ok() && glm::length(glm::cross(glm::normalize(eye - target), up)) > 0.2)
            return *v;
    }
}

// The 4x4 matrix of a figure's JSON rows [[m00, m01, m02, m03], …] (the inverse of matrix_rows_json).
inline Mat4 mat_from_rows(const nlohmann::json& rows) {
    std::array<double, 16> a{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a[r * 4 + c] = rows[r][c].get<double>();
    return from_rows4(a);
}
// The largest entry-wise difference of two 4x4 matrices.
using tl::test::max_diff;   // mat_test_util.hpp

// Every number in j is finite and not -0.
inline void expect_clean(const nlohmann::json& j) {
    if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << j;
        EXPECT_FALSE(j.get<double>() == 0 && std::signbit(j.get<double>())) << j;
    }
    if (j.is_array() || j.is_object())
        for (const auto& k : j) expect_clean(k);
}

}  // namespace tl::viewing::vtest
