// cube_mesh_test.cpp — the visible-surface mesh of level pieces: shared faces removed (Menger's face
// count 2·20^n + 4·8^n and surface area 2(20/9)^n + 4(8/9)^n), greedy merging keeps the area and
// never merges across colours, outward winding, degenerate and non-axis-aligned pieces.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "chaos.hpp"
#include "cube_mesh.hpp"
#include "hutchinson.hpp"
#include "ifs_file.hpp"
#include "ifs_test_util.hpp"

namespace t_cube_mesh_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs library3d(const std::string& name) { return test::library_entry("classic3d.ifs", name); }
const Bounds3 kUnit{glm::dvec3(0.0), glm::dvec3(1.0)};

LevelPiece box_piece(glm::dvec3 t, glm::dvec3 s, int first) {  // x ↦ diag(s) x + t
    LevelPiece p;
    p.map.m = {s.x, 0, 0, 0, s.y, 0, 0, 0, s.z};
    p.map.t = {t.x, t.y, t.z};
    p.first = first;
    return p;
}

// Every triangle faces away from `inside` (a point inside the solid, for convex solids).
void expect_outward(const CubeMesh& m, glm::dvec3 inside) {
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        glm::dvec3 p[3];
        for (int i = 0; i < 3; ++i) {
            const size_t v = size_t(m.indices[t + size_t(i)]) * 4;
            p[i] = {m.vertices[v], m.vertices[v + 1], m.vertices[v + 2]};
        }
        const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        EXPECT_GT(glm::dot(n, (p[0] + p[1] + p[2]) / 3.0 - inside), 0) << "triangle " << t / 3;
    }
}
}  // namespace

TEST(CubeMesh, OneCubeIsSixOutwardFaces) {
    const CubeMesh m = build_cube_mesh({box_piece({0, 0, 0}, {1, 1, 1}, 0)}, kUnit);
    EXPECT_EQ(m.faces_total, 6u);
    EXPECT_EQ(m.faces_hidden, 0u);
    EXPECT_EQ(m.quads, 6u);
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_NEAR(m.area(), 6.0, 1e-12);
    expect_outward(m, {0.5, 0.5, 0.5});
}

TEST(CubeMesh, TwoTouchingCubesShareOneFaceAndMergeIntoABox) {
    const std::vector<LevelPiece> two = {box_piece({0, 0, 0}, {1, 1, 1}, 0), box_piece({1, 0, 0}, {1, 1, 1}, 0)};
    const Bounds3 box{glm::dvec3(0.0), glm::dvec3(1.0)};
    const CubeMesh raw = build_cube_mesh(two, box, {true, false});
    EXPECT_EQ(raw.faces_hidden, 2u);
    EXPECT_EQ(raw.faces_visible, 10u);
    EXPECT_EQ(raw.quads, 10u);
    EXPECT_NEAR(raw.area(), 10.0, 1e-12);
    const CubeMesh merged = build_cube_mesh(two, box);
    EXPECT_EQ(merged.quads, 6u) << "a 2x1x1 box";
    EXPECT_NEAR(merged.area(), 10.0, 1e-12);
    expect_outward(merged, {1.0, 0.5, 0.5});
    const CubeMesh kept = build_cube_mesh(two, box, {false, false});
    EXPECT_EQ(kept.quads, 12u) << "without removal both shared faces stay";
}

TEST(CubeMesh, DifferentColoursAreNotMerged) {
    const CubeMesh m = build_cube_mesh({box_piece({0, 0, 0}, {1, 1, 1}, 0), box_piece({1, 0, 0}, {1, 1, 1}, 1)}, kUnit);
    EXPECT_EQ(m.faces_visible, 10u);
    EXPECT_EQ(m.quads, 10u);
}

TEST(CubeMesh, CubesTouchingAtAnEdgeKeepAllFaces) {
    const CubeMesh m = build_cube_mesh({box_piece({0, 0, 0}, {1, 1, 1}, 0), box_piece({1, 1, 0}, {1, 1, 1}, 0)}, kUnit);
    EXPECT_EQ(m.faces_hidden, 0u);
    EXPECT_NEAR(m.area(), 12.0, 1e-12);
}

TEST(CubeMesh, MengerFaceCountAndSurfaceArea) {
    // Level n of the sponge has 20^n cubes of side 3^-n; its surface is 2·20^n + 4·8^n faces of area
    // 9^-n, i.e. 2(20/9)^n + 4(8/9)^n.
    const Ifs menger = library3d("menger");
    for (int n = 0; n <= 3; ++n) {
        auto pieces = level_pieces(menger, n);
        ASSERT_TRUE(pieces.ok()) << pieces.error();
        const CubeMesh raw = build_cube_mesh(pieces.value(), kUnit, {true, false});
        EXPECT_EQ(raw.faces_visible, size_t(2 * std::pow(20, n) + 4 * std::pow(8, n))) << "level " << n;
        const double area = 2 * std::pow(20.0 / 9.0, n) + 4 * std::pow(8.0 / 9.0, n);
        EXPECT_NEAR(raw.area(), area, 1e-6 * area) << "level " << n;      // float vertices
        const CubeMesh merged = build_cube_mesh(pieces.value(), kUnit);
        EXPECT_NEAR(merged.area(), area, 1e-6 * area) << "level " << n;   // float vertices
        EXPECT_LE(merged.quads, raw.quads);
        if (n >= 2) {
            EXPECT_LT(merged.quads * 4, raw.quads * 3) << "merging must save a quarter at level " << n;
        }
    }
}

TEST(CubeMesh, MengerLevelFourSendsAFraction) {
    const Ifs menger = library3d("menger");
    auto pieces = level_pieces(menger, 4);
    ASSERT_TRUE(pieces.ok());
    const CubeMesh m = build_cube_mesh(pieces.value(), kUnit);
    EXPECT_EQ(m.pieces, 160000u);
    EXPECT_EQ(m.faces_visible, 2u * 160000u + 4u * 4096u);
    // instanced cubes: 12 triangles per piece; the mesh: 2 per quad, and about half face any one eye
    EXPECT_LT(m.quads * 2 * 4, size_t(160000) * 12) << m.quads << " quads";
    size_t sent = 0;
    for (const auto& r : visible_ranges(m, {2.5, 1.9, 3.1})) sent += r.count;
    EXPECT_LT(sent * 100, m.indices.size() * 55) << sent / 3 << " of " << m.indices.size() / 3 << " triangles";
    EXPECT_GT(sent * 100, m.indices.size() * 30);
    RecordProperty("menger4_quads", std::to_string(m.quads));
    RecordProperty("menger4_triangles_sent", std::to_string(sent / 3));
}

TEST(CubeMesh, TetrahedronCubesTouchOnlyAtEdges) {
    // The four half-size images of [-1,1]³ meet along edges, never a whole face: nothing is removed.
    const Ifs tet = library3d("tetrahedron");
    auto pieces = level_pieces(tet, 3);
    ASSERT_TRUE(pieces.ok());
    const Bounds3 box{glm::dvec3(-1.0), glm::dvec3(1.0)};
    const CubeMesh m = build_cube_mesh(pieces.value(), box, {true, false});
    EXPECT_EQ(m.faces_total, 64u * 6u);
    EXPECT_EQ(m.faces_hidden, 0u);
    EXPECT_NEAR(m.area(), 64 * 6 * 0.25 * 0.25, 1e-6);   // 64 cubes of side 2/8
}

TEST(CubeMesh, InvariantBoxIsTheExactBoundingBox) {
    const Bounds3 rough{glm::dvec3(0.01, -0.02, 0.003), glm::dvec3(0.97, 1.01, 0.99)};
    const Bounds3 b = invariant_box(library3d("menger"), rough);
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(b.lo[d], 0.0, 1e-14);
        EXPECT_NEAR(b.hi[d], 1.0, 1e-14);
    }
    const Bounds3 t = invariant_box(library3d("tetrahedron"), rough);
    for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(t.lo[d], -1.0, 1e-14);
        EXPECT_NEAR(t.hi[d], 1.0, 1e-14);
    }
    Ifs grow = library3d("menger");
    grow.maps[0].m = {2, 0, 0, 0, 2, 0, 0, 0, 2};        // not contractive: the start box comes back
    const Bounds3 g = invariant_box(grow, rough);
    EXPECT_EQ(g.lo, rough.lo);
    EXPECT_EQ(g.hi, rough.hi);
    // with the exact box the pieces share faces; with the rough one they do not touch exactly
    auto pieces = level_pieces(library3d("menger"), 2);
    ASSERT_TRUE(pieces.ok());
    EXPECT_EQ(build_cube_mesh(pieces.value(), b).faces_visible, 2u * 400u + 4u * 64u);
    EXPECT_EQ(build_cube_mesh(pieces.value(), rough).faces_hidden, 0u);
}

TEST(CubeMesh, StartBoxSnapsOnlyWhenTheIterationConfirmsTheEstimate) {
    const Bounds3 rough{glm::dvec3(0.001, -0.002, 0.0003), glm::dvec3(0.997, 1.001, 0.999)};
    const Bounds3 m = cube_start_box(library3d("menger"), rough);
    EXPECT_NEAR(m.lo.x, 0.0, 1e-14);
    EXPECT_NEAR(m.hi.y, 1.0, 1e-14);
    // the 3D fern's frond map turns the box, so the box iteration grows far past the attractor
    const Ifs fern = library3d("fern3d");
    auto est = attractor_bounds3(fern, 100000, 5);
    ASSERT_TRUE(est.ok());
    const Bounds3 inv = invariant_box(fern, est.value());
    EXPECT_GT(glm::length(inv.hi - inv.lo), 1.1 * glm::length(est->hi - est->lo));
    const Bounds3 f = cube_start_box(fern, est.value());
    EXPECT_EQ(f.lo, est->lo);
    EXPECT_EQ(f.hi, est->hi);
}

TEST(CubeMesh, VisibleRangesHoldEveryFrontFaceAndOnlyThose) {
    auto pieces = level_pieces(library3d("menger"), 2);
    ASSERT_TRUE(pieces.ok());
    const CubeMesh m = build_cube_mesh(pieces.value(), kUnit);
    for (const glm::dvec3& eye : {glm::dvec3(2.5, 1.9, 3.1), glm::dvec3(-1.5, 0.5, 0.4), glm::dvec3(0.5, 0.5, 0.5),
                                 glm::dvec3(0.2, -3, 0.9)}) {
        std::vector<char> sent(m.indices.size() / 3, 0);
        for (const auto& r : visible_ranges(m, eye)) {
            ASSERT_LE(r.first + r.count, m.indices.size());
            for (size_t i = r.first; i < r.first + r.count; i += 3) sent[i / 3] = 1;
        }
        for (size_t t = 0; t < sent.size(); ++t) {
            glm::dvec3 p[3];
            for (int i = 0; i < 3; ++i) {
                const size_t v = size_t(m.indices[t * 3 + size_t(i)]) * 4;
                p[i] = {m.vertices[v], m.vertices[v + 1], m.vertices[v + 2]};
            }
            const double facing = glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), eye - p[0]);
            if (facing > 1e-9) {
                EXPECT_TRUE(sent[t]) << "front-facing triangle " << t << " not drawn";
            }
            if (facing < -1e-9) {
                EXPECT_FALSE(sent[t]) << "back-facing triangle " << t << " sent";
            }
        }
    }
    // front to back: within a group the planes run from the eye's side inwards
    for (const auto& g : m.groups) {
        if (g.axis < 0) continue;
        for (size_t i = 1; i < g.planes.size(); ++i) {
            if (g.side == 1) {
                EXPECT_GE(g.planes[i - 1], g.planes[i]);
            } else {
                EXPECT_LE(g.planes[i - 1], g.planes[i]);
            }
        }
    }
    // one cube seen from far out on +x: only its +x face
    const CubeMesh one = build_cube_mesh({box_piece({0, 0, 0}, {1, 1, 1}, 0)}, kUnit);
    auto r = visible_ranges(one, {5, 0.5, 0.5});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].count, 6u);
    size_t corner = 0;
    for (const auto& x : visible_ranges(one, {5, 5, 5})) corner += x.count;
    EXPECT_EQ(corner, 18u);
}

TEST(CubeMesh, SkewedAndFlatPiecesStayFinite) {
    const Ifs fern = library3d("fern3d");               // rotated, sheared and one flat (stem) map
    auto pieces = level_pieces(fern, 3);
    ASSERT_TRUE(pieces.ok());
    const Bounds3 box{glm::dvec3(-3, 0, -1), glm::dvec3(3, 10, 1)};
    const CubeMesh m = build_cube_mesh(pieces.value(), box);
    EXPECT_GT(m.quads, 0u);
    for (float v : m.vertices) ASSERT_TRUE(std::isfinite(v));
    EXPECT_LT(m.faces_visible, m.faces_total) << "the flat stem pieces drop their zero-area faces";
    LevelPiece flat = box_piece({0, 0, 0}, {1, 0, 1}, 0);
    const CubeMesh f = build_cube_mesh({flat}, kUnit);
    EXPECT_EQ(f.faces_visible, 2u) << "a flat box is its two sides";
    EXPECT_NEAR(f.area(), 2.0, 1e-12);
    LevelPiece bad = box_piece({NAN, 0, 0}, {1, 1, 1}, 0);
    EXPECT_EQ(build_cube_mesh({bad}, kUnit).quads, 0u);
    EXPECT_EQ(build_cube_mesh({}, kUnit).quads, 0u);
}

TEST(CubeMesh, LevelsOfAHugeMapStayFiniteAndTheBoxIterationEnds) {
    // validate() refuses this IFS (no bounded attractor); the mesh and the box iteration, called on
    // their own, still finish with finite numbers: overflowed pieces are dropped, the box iteration
    // stops where the box runs away
    Ifs f;
    f.dim = 3;
    f.maps = {IfsMap::from_3d({1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300, 0, 0, 0}, .5),
              IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, .5, 0, 0}, .5)};
    EXPECT_EQ(validate(f).code, Errc::Degenerate);
    auto pieces = level_pieces(f, 3);
    ASSERT_TRUE(pieces.ok());
    const CubeMesh m = build_cube_mesh(pieces.value(), kUnit);
    for (float v : m.vertices) ASSERT_TRUE(std::isfinite(v));
    EXPECT_GT(m.quads, 0u);                              // the pieces that never use map 1 twice
    const Bounds3 b = invariant_box(f, kUnit);
    EXPECT_EQ(b.lo, kUnit.lo);                           // not settled: the start box back
    EXPECT_EQ(b.hi, kUnit.hi);
}

// The 3D fern's "level 7" once drew its frond tip as one slab: f₁⁷(box) with f₁ the frond map (0.85)
// is a third of the fern. The cube level splits the largest piece first: the same 4^7 pieces, none
// of them more than a fraction of that slab.
TEST(CubeMesh, FernCubeLevelHasNoGiantSlab) {
    const Ifs fern = library3d("fern3d");
    auto est = attractor_bounds3(fern, 100000, 5);
    ASSERT_TRUE(est.ok());
    const Bounds3 box = cube_start_box(fern, est.value());
    const double diag = glm::length(box.hi - box.lo);
    auto largest = [&](const std::vector<LevelPiece>& ps) {
        double d = 0;
        for (const auto& p : ps) d = std::max(d, piece_diameter(p.map, box));
        return d;
    };
    auto fixed = level_pieces(fern, 7);
    ASSERT_TRUE(fixed.ok());
    EXPECT_GT(largest(fixed.value()), 0.25 * diag);       // the slab: 0.85^7 ≈ 0.32 of the fern
    auto balanced = cube_level_pieces(fern, box, 7);
    ASSERT_TRUE(balanced.ok());
    EXPECT_EQ(balanced.value().size(), 16384u);           // 4^7, like the fixed level
    EXPECT_LT(largest(balanced.value()), 0.06 * diag);
    // every map still colours its part: all four first maps occur
    std::set<int> firsts;
    for (const auto& p : balanced.value()) firsts.insert(p.first);
    EXPECT_EQ(firsts, (std::set<int>{0, 1, 2, 3}));
    // the pieces still cover the attractor: chaos-game points lie in some piece's image of the box
    ChaosOptions opt;
    opt.seed = 7;
    auto engine = ChaosEngine::create(fern, opt);
    ASSERT_TRUE(engine.ok());
    const std::vector<float> xyz = engine.value().sample(2000);
    ASSERT_EQ(xyz.size(), 6000u);
    size_t covered = 0;
    for (size_t i = 0; i < 2000; ++i) {
        const glm::dvec3 q(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        for (const auto& p : balanced.value()) {
                        const auto& M = p.map.m;
            const glm::dmat3 A(M[0], M[3], M[6], M[1], M[4], M[7], M[2], M[5], M[8]);
            const glm::dvec3 t(p.map.t[0], p.map.t[1], p.map.t[2]);
            const glm::dvec3 tol = (box.hi - box.lo) * 1e-4;
            bool in = false;
            if (std::fabs(glm::determinant(A)) > 1e-12) {
                const glm::dvec3 b = glm::inverse(A) * (q - t);
                in = glm::all(glm::greaterThanEqual(b, box.lo - tol)) && glm::all(glm::lessThanEqual(b, box.hi + tol));
            } else {                                      // a flat piece (the stem map): its image's bounding box
                glm::dvec3 lo(1e300), hi(-1e300);
                for (int c = 0; c < 8; ++c) {
                    const glm::dvec3 v = A * glm::dvec3((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                                                        (c & 4) ? box.hi.z : box.lo.z) + t;
                    lo = glm::min(lo, v);
                    hi = glm::max(hi, v);
                }
                in = glm::all(glm::greaterThanEqual(q, lo - tol)) && glm::all(glm::lessThanEqual(q, hi + tol));
            }
            if (in) { ++covered; break; }
        }
    }
    EXPECT_GT(double(covered), 0.95 * 2000.0);  // points of the flat stem map are not counted
}

// Maps that shrink alike: the cube level is exactly the fixed level, in its order (mesh counts unchanged).
TEST(CubeMesh, CubeLevelOfEqualRatiosIsTheFixedLevel) {
    for (const char* name : {"menger", "tetrahedron"}) {
        const Ifs f = library3d(name);
        for (int k = 0; k <= 3; ++k) {
            auto a = level_pieces(f, k);
            auto b = cube_level_pieces(f, kUnit, k);
            ASSERT_TRUE(a.ok() && b.ok());
            ASSERT_EQ(a.value().size(), b.value().size()) << name << " level " << k;
            for (size_t i = 0; i < a.value().size(); ++i) {
                EXPECT_EQ(a.value()[i].map.m, b.value()[i].map.m);
                EXPECT_EQ(a.value()[i].map.t, b.value()[i].map.t);
                EXPECT_EQ(a.value()[i].first, b.value()[i].first);
            }
        }
    }
    auto capped = cube_level_pieces(library3d("menger"), kUnit, 5, 400000);   // 3.2 M > the cap
    ASSERT_FALSE(capped.ok());
    EXPECT_EQ(capped.err().code, Errc::Budget);
    // a map that collapses the box to a point is never split (no endless loop); one map: the fixed level
    Ifs dot;
    IfsMap zero;
    zero.m = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    dot.maps = {zero, zero};
    auto d = cube_level_pieces(dot, kUnit, 6);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d.value().size(), 2u);                     // the box split once; its two images are points
}
}  // namespace t_cube_mesh_test
