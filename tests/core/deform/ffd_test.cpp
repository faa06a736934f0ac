// ffd_test.cpp — free-form deformation (src/core/deform/ffd.hpp): Bernstein weights sum to 1, the undisturbed
// lattice is the identity, an affinely moved lattice gives that affine map (linear precision), one moved control
// point moves a point by its weight, bend() is 0 for the affine and projective cases and > 0 once the FFD moves a
// control point, and bad inputs are named.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deform/ffd.hpp"

namespace t_ffd_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ffd;
using nlohmann::json;

namespace {
Vec2 rand_in_box(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 4);
    return Vec2(u(rng), u(rng));
}
json control_json(const Lattice& l) {
    json c = json::array();
    for (const Vec2& p : l.points) c.push_back({p.x, p.y});
    return c;
}
void expect_clean(const json& j) {
    if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << j;
        EXPECT_FALSE(j.get<double>() == 0 && std::signbit(j.get<double>())) << j;
    }
    if (j.is_array() || j.is_object())
        for (const auto& k : j) expect_clean(k);
}
}  // namespace

TEST(Ffd, BernsteinWeightsSumToOneAndAreNonNegative) {
    std::mt19937_64 rng(1986);
    std::uniform_real_distribution<double> u(0, 1);
    for (int n = 0; n <= 6; ++n)
        for (int trial = 0; trial < 50; ++trial) {
            const double t = u(rng);
            double s = 0;
            for (int i = 0; i <= n; ++i) {
                EXPECT_GE(bernstein(n, i, t), 0);
                s += bernstein(n, i, t);
            }
            EXPECT_NEAR(s, 1, 1e-14) << "n = " << n << ", t = " << t;
        }
    EXPECT_EQ(binomial(4, 2), 6);
    EXPECT_EQ(bernstein(3, 1, 0.5), 0.375);
    EXPECT_EQ(bernstein(3, 4, 0.5), 0);
    // the lattice's weights at one point sum to 1 too
    const Lattice l = undisturbed(4, 3);
    const Vec2 p = rand_in_box(rng);
    double s = 0;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) s += weight(l, i, j, p);
    EXPECT_NEAR(s, 1, 1e-14);
}

TEST(Ffd, TheUndisturbedLatticeIsTheIdentity) {
    std::mt19937_64 rng(7);
    for (int nu = kMinControl; nu <= kMaxControl; ++nu)
        for (int nv = kMinControl; nv <= kMaxControl; ++nv) {
            const Lattice l = undisturbed(nu, nv);
            for (int k = 0; k < 40; ++k) {
                const Vec2 p = rand_in_box(rng);
                EXPECT_LT(glm::length(deform(l, p) - p), 1e-13) << nu << "x" << nv;
            }
        }
}

TEST(Ffd, AnAffinelyMovedLatticeGivesThatAffineMap) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 30; ++trial) {
        const Mat3 a = affine(1 + u(rng), u(rng), 3 * u(rng), u(rng), 1 + u(rng), 3 * u(rng));
        const int nu = 2 + trial % 4, nv = 2 + (trial / 4) % 4;
        Lattice l = undisturbed(nu, nv);
        for (Vec2& p : l.points) p = apply_point(a, p).point;
        for (int k = 0; k < 20; ++k) {
            const Vec2 p = rand_in_box(rng);
            EXPECT_LT(glm::length(deform(l, p) - apply_point(a, p).point), 1e-12);
        }
        // and the figure's affine panel finds that map from the corners
        const auto ca = corner_affine(l);
        ASSERT_TRUE(ca.ok()) << ca.error();
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(at(*ca, r, c), at(a, r, c), 1e-12);
    }
}

TEST(Ffd, MovingOneControlPointMovesAPointByItsWeight) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 40; ++trial) {
        Lattice l = undisturbed(2 + trial % 4, 2 + (trial / 2) % 4);
        for (Vec2& p : l.points) p += Vec2(0.2 * u(rng), 0.2 * u(rng));   // an already bent lattice
        const int i = trial % l.nu, j = (trial / 3) % l.nv;
        const Vec2 delta(u(rng), u(rng)), p = rand_in_box(rng);
        const Vec2 before = deform(l, p);
        l.points[static_cast<std::size_t>(j * l.nu + i)] += delta;
        const Vec2 moved = deform(l, p) - before;
        const double w = weight(l, i, j, p);
        EXPECT_GT(w, 0);
        EXPECT_LT(glm::length(moved - w * delta), 1e-13);
    }
}

TEST(Ffd, StraightLinesStayStraightOnlyUnderTheAffineAndProjectiveCases) {
    // a straight polyline has bend 0; a bent one its largest distance from the chord
    EXPECT_EQ(bend({{0, 0}, {1, 1}, {2, 2}}), 0);
    EXPECT_NEAR(bend({{0, 0}, {1, 1}, {2, 0}}), 1, 1e-15);
    // the undisturbed lattice: everything straight
    json j = ffd_figure(json{{"nu", 3}, {"nv", 3}});
    ASSERT_FALSE(j.contains("error")) << j;
    EXPECT_EQ(j["ffd"]["bend"], 0);
    EXPECT_EQ(j["affine"]["bend"], 0);
    EXPECT_EQ(j["projective"]["bend"], 0);
    EXPECT_EQ(j["shape"]["grid"].size(), 18u);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int trial = 0; trial < 20; ++trial) {
        const int nu = 3 + trial % 3, nv = 3 + (trial / 3) % 3;
        Lattice l = undisturbed(nu, nv);
        // a middle control point moved (the corners stay a convex quadrilateral: the homography is drawn)
        const int i = 1 + trial % (nu - 2), jj = 1 + trial % (nv - 2);
        l.points[static_cast<std::size_t>(jj * nu + i)] += Vec2(0.3 + std::fabs(u(rng)), u(rng));
        for (Vec2& p : l.points) p += Vec2(0.1 * u(rng), 0.1 * u(rng));
        j = ffd_figure(json{{"nu", nu}, {"nv", nv}, {"control", control_json(l)}});
        ASSERT_FALSE(j.contains("error")) << j;
        expect_clean(j);
        EXPECT_GT(j["ffd"]["bend"].get<double>(), 1e-3) << "the FFD bends a straight line";
        ASSERT_TRUE(j["affine"]["ok"].get<bool>());
        ASSERT_TRUE(j["projective"]["ok"].get<bool>()) << j["projective"];
        EXPECT_EQ(j["affine"]["bend"], 0);
        EXPECT_EQ(j["projective"]["bend"], 0);
        // the FFD's images are deform() of the shape's points
        const json& g = j["ffd"]["grid"][3][7];
        const Vec2 src(j["shape"]["grid"][3][7][0], j["shape"]["grid"][3][7][1]);
        EXPECT_LT(glm::length(Vec2(g[0], g[1]) - deform(l, src)), 1e-12);
    }
}

TEST(Ffd, TheProjectiveCaseMakesParallelsMeet) {
    Lattice l = undisturbed(3, 3);
    l.points[8] = Vec2(3, 3);   // the top right corner pulled in: a trapezoid-like quadrilateral
    l.points[6] = Vec2(1, 4);
    const json j = ffd_figure(json{{"nu", 3}, {"nv", 3}, {"control", control_json(l)}});
    ASSERT_TRUE(j["projective"]["ok"].get<bool>());
    // the images of the vertical grid lines x = 0 and x = 4 (index 0 and 16) are no longer parallel
    auto dir = [&](int k) {
        const json& line = j["projective"]["grid"][k];
        const Vec2 a(line.front()[0], line.front()[1]), b(line.back()[0], line.back()[1]);
        return glm::normalize(b - a);
    };
    const Vec2 d0 = dir(0), d1 = dir(16);
    EXPECT_GT(std::fabs(d0.x * d1.y - d0.y * d1.x), 1e-3);
    // while the affine images of parallel lines stay parallel
    auto adir = [&](int k) {
        const json& line = j["affine"]["grid"][k];
        const Vec2 a(line.front()[0], line.front()[1]), b(line.back()[0], line.back()[1]);
        return glm::normalize(b - a);
    };
    const Vec2 a0 = adir(0), a1 = adir(16);
    EXPECT_LT(std::fabs(a0.x * a1.y - a0.y * a1.x), 1e-12);
}

TEST(Ffd, BadInputsAreNamed) {
    EXPECT_EQ(ffd_figure(json{{"nu", 1}})["field"], "nu");
    EXPECT_EQ(ffd_figure(json{{"nv", 6}})["field"], "nv");
    EXPECT_EQ(ffd_figure(json{{"nu", 2.5}})["field"], "nu");
    EXPECT_EQ(ffd_figure(json{{"control", json::array({{0, 0}})}})["field"], "control");
    json c = control_json(undisturbed(3, 3));
    c[4] = {1e9, 0};
    const json e = ffd_figure(json{{"control", c}});
    EXPECT_EQ(e["field"], "control");
    EXPECT_EQ(e["index"], 4);
    EXPECT_EQ(e["code"], "range");
    c[4] = {"x", 0};
    EXPECT_EQ(ffd_figure(json{{"control", c}})["field"], "control");
    EXPECT_EQ(ffd_figure(json::array())["field"], "input");
    // three corners on one line: no affine map, no homography, but the FFD is still drawn
    Lattice l = undisturbed(2, 2);
    l.points[1] = Vec2(2, 2);
    l.points[2] = Vec2(4, 4);
    l.points[0] = Vec2(0, 0);
    const json d = ffd_figure(json{{"nu", 2}, {"nv", 2}, {"control", control_json(l)}});
    ASSERT_FALSE(d.contains("error")) << d;
    EXPECT_FALSE(d["affine"]["ok"].get<bool>());
    EXPECT_FALSE(d["projective"]["ok"].get<bool>());
    expect_clean(d);
}
}  // namespace t_ffd_test
