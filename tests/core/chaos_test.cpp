// chaos_test.cpp — the chaos game: RNG, map choice, determinism, the Sierpinski triangle containment,
// histograms (per-map planes, progressive runs, merging), runaway handling, framing, masks and IoU.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "chaos.hpp"
#include "ifs_file.hpp"
#include "ifs_test_util.hpp"

namespace t_chaos_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs library(const std::string& file, const std::string& name) { return test::library_entry(file, name); }
Ifs sierpinski() { return library("classic.ifs", "sierpinski"); }
Ifs fern() { return library("classic.ifs", "fern"); }
// Inside the triangle (0,0) (1,0) (1/2, sqrt3/2), with a tolerance.
bool in_triangle(double x, double y, double tol) {
    const double s3 = std::sqrt(3.0);
    return y >= -tol && y <= s3 * x + tol && y <= s3 * (1 - x) + tol;
}
uint64_t sum(const std::vector<uint32_t>& v) {
    uint64_t s = 0;
    for (uint32_t c : v) s += c;
    return s;
}
}  // namespace

TEST(Pcg32, MatchesTheReferenceImplementation) {
    // pcg32-demo of the PCG reference (pcg32_srandom_r(&rng, 42u, 54u)) prints these first outputs.
    Pcg32 g(42, 54);
    const uint32_t want[6] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
    for (uint32_t w : want) EXPECT_EQ(g.next_u32(), w);
}

TEST(Pcg32, StreamsAndRanges) {
    Pcg32 a(7, 0), b(7, 1), c(7, 0);
    int same = 0;
    for (int i = 0; i < 1000; ++i) {
        const uint32_t x = a.next_u32(), y = b.next_u32();
        same += x == y;
        EXPECT_EQ(c.next_u32(), x);
    }
    EXPECT_LT(same, 3);
    Pcg32 d(3);
    for (int i = 0; i < 10000; ++i) {
        const double u = d.next_double();
        const float f = d.next_float();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
    }
}

TEST(AliasTable, FrequenciesMatchProbabilities) {
    const std::vector<double> p = {0.5, 0.0, 0.2, 0.05, 0.25};
    AliasTable t = AliasTable::build(p);
    std::vector<int> n(p.size(), 0);
    Pcg32 g(11);
    const int N = 400000;
    for (int i = 0; i < N; ++i) ++n[t.pick(g.next_u32())];
    EXPECT_EQ(n[1], 0) << "a zero-probability map is never chosen";
    for (size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(double(n[i]) / N, p[i], 0.004) << i;
}

TEST(ChaosPoints, SameSeedSamePointsDifferentSeedDifferent) {
    auto a = chaos_points(fern(), 5, 1000);
    auto b = chaos_points(fern(), 5, 1000);
    auto c = chaos_points(fern(), 6, 1000);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    EXPECT_EQ(a.value(), b.value());
    EXPECT_NE(a.value(), c.value());
    EXPECT_EQ(points_fingerprint(a.value()), points_fingerprint(b.value()));
    EXPECT_NE(points_fingerprint(a.value()), points_fingerprint(c.value()));
    EXPECT_EQ(a->size(), 2000u);
    // the engine too (float, walkers round-robin)
    auto e1 = ChaosEngine::create(fern(), ChaosOptions{5});
    auto e2 = ChaosEngine::create(fern(), ChaosOptions{5});
    ASSERT_TRUE(e1.ok() && e2.ok());
    EXPECT_EQ(e1.value().sample(1000), e2.value().sample(1000));
}

TEST(ChaosPoints, ReferenceFollowsTheMapsItPicks) {
    // Recompute the reference by hand: the same RNG, the cumulative table, the start point.
    Ifs f = sierpinski();
    const int burn = 3;
    auto pts = chaos_points(f, 9, 50, burn);
    ASSERT_TRUE(pts.ok());
    Pcg32 g(9, 0);
    // the start: the fixed point of the most probable contractive map (all equal: map 1, the origin)
    Vec2 p(0, 0);
    auto step = [&] {
        const double u = g.next_double();
        const size_t k = u < 1.0 / 3 ? 0 : (u < 2.0 / 3 ? 1 : 2);
        p = f.maps[k].apply(p);
    };
    for (int i = 0; i < burn; ++i) step();
    for (int i = 0; i < 50; ++i) {
        step();
        EXPECT_NEAR(pts.value()[size_t(2 * i)], p.x, 1e-15);
        EXPECT_NEAR(pts.value()[size_t(2 * i + 1)], p.y, 1e-15);
    }
}

TEST(ChaosPoints, EverySierpinskiPointLiesInTheTriangle) {
    auto ref = chaos_points(sierpinski(), 1, 200000, 0);
    ASSERT_TRUE(ref.ok());
    for (size_t i = 0; i < ref->size(); i += 2)
        ASSERT_TRUE(in_triangle(ref.value()[i], ref.value()[i + 1], 1e-12)) << "point " << i / 2;
    auto eng = ChaosEngine::create(sierpinski(), ChaosOptions{1, 8, 0});
    ASSERT_TRUE(eng.ok());
    std::vector<float> pts = eng.value().sample(200000);
    for (size_t i = 0; i < pts.size(); i += 2)
        ASSERT_TRUE(in_triangle(pts[i], pts[i + 1], 1e-6)) << "engine point " << i / 2;
}

TEST(ChaosEngine, MapFrequenciesFollowTheProbabilities) {
    // <= 8 maps use the cumulative compare; more use the alias table: check both.
    for (int nmaps : {4, 12}) {
        Ifs f;
        std::vector<double> w;
        for (int k = 0; k < nmaps; ++k) {
            const double p = k == 1 ? 0.0 : 1.0 + k;  // map 2 has probability 0
            f.maps.push_back(IfsMap::from_2d(0.3, 0, 0, 0.3, k, 0, p));
            w.push_back(p);
        }
        double tot = 0;
        for (double v : w) tot += v;
        auto e = ChaosEngine::create(f, ChaosOptions{3});
        ASSERT_TRUE(e.ok()) << e.error();
        const size_t N = 300000;
        std::vector<float> pts(N * 2);
        std::vector<uint8_t> maps(N);
        e.value().points(pts.data(), N, maps.data());
        std::vector<int> n(size_t(nmaps), 0);
        for (uint8_t m : maps) ++n[m];
        EXPECT_EQ(n[1], 0) << nmaps << " maps";
        for (int k = 0; k < nmaps; ++k) EXPECT_NEAR(double(n[size_t(k)]) / N, w[size_t(k)] / tot, 0.005) << nmaps << " maps, map " << k;
    }
}

TEST(ChaosEngine, ProgressiveRunsAddUp) {
    auto e = ChaosEngine::create(fern(), ChaosOptions{1});
    ASSERT_TRUE(e.ok());
    auto bounds = attractor_bounds(fern());
    ASSERT_TRUE(bounds.ok());
    Histogram h = Histogram::make(128, 128, frame_view(bounds.value(), 128, 128), 4);
    e.value().run(h, 1000);
    e.value().run(h, 12345);
    e.value().run(h, 7);
    EXPECT_EQ(h.points(), 1000u + 12345u + 7u);
    EXPECT_EQ(e.value().iterations(), 1000u + 12345u + 7u);
    EXPECT_EQ(h.outside, 0u) << "the framed view holds the whole fern";
    EXPECT_EQ(sum(h.counts), h.plotted);
    EXPECT_EQ(sum(h.map_counts), h.plotted) << "every hit is in exactly one map plane";
    // per-map planes: plane k / total ~ probability of map k
    const size_t px = h.counts.size();
    const double probs[4] = {0.01, 0.85, 0.07, 0.07};
    for (int k = 0; k < 4; ++k) {
        uint64_t s = 0;
        for (size_t i = 0; i < px; ++i) s += h.map_counts[size_t(k) * px + i];
        EXPECT_NEAR(double(s) / double(h.plotted), probs[k], 0.01) << "map " << k;
    }
}

TEST(ChaosEngine, HistogramsFromTwoSeedsMerge) {
    Ifs f = sierpinski();
    const Bounds2 view{0, 1, 0, 1};
    Histogram a = Histogram::make(64, 64, view), b = Histogram::make(64, 64, view);
    auto ea = ChaosEngine::create(f, ChaosOptions{1}), eb = ChaosEngine::create(f, ChaosOptions{2});
    ASSERT_TRUE(ea.ok() && eb.ok());
    ea.value().run(a, 50000);
    eb.value().run(b, 70000);
    EXPECT_NE(a.counts, b.counts);
    Histogram m = a;
    auto r = merge(m, b);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(m.plotted, a.plotted + b.plotted);
    for (size_t i = 0; i < m.counts.size(); ++i) ASSERT_EQ(m.counts[i], a.counts[i] + b.counts[i]);
    Histogram other = Histogram::make(32, 64, view);
    auto bad = merge(m, other);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("size"), std::string::npos);
    Histogram moved = Histogram::make(64, 64, Bounds2{0, 2, 0, 1});
    EXPECT_FALSE(merge(m, moved).ok());
    Histogram planes = Histogram::make(64, 64, view, 3);
    EXPECT_FALSE(merge(m, planes).ok());
}

TEST(ChaosEngine, RunawayPointsAreCountedAndDropped) {
    // map 2 stretches by 1e6, chosen once in a hundred steps: on average the maps contract
    // (0.99 log 0.5 + 0.01 log 1e6 < 0), yet a point it throws out twice in a row runs away
    Ifs f;
    f.maps = {IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0, 0.99), IfsMap::from_2d(1e6, 0, 0, 1e6, 1, 0, 0.01)};
    Validation v = validate(f);
    ASSERT_TRUE(v.ok());
    ASSERT_EQ(v.non_contractive.size(), 1u);
    auto e = ChaosEngine::create(f, ChaosOptions{1});
    ASSERT_TRUE(e.ok());
    Histogram h = Histogram::make(64, 64, Bounds2{-1, 2, -1, 2});
    e.value().run(h, 200000);
    EXPECT_GT(h.runaway, 0u);
    EXPECT_EQ(h.points() + h.runaway, 200000u);
    EXPECT_EQ(sum(h.counts), h.plotted);
    std::vector<float> pts = e.value().sample(100000);
    for (float x : pts) ASSERT_TRUE(std::isfinite(x) && std::fabs(x) < 1e7f) << x;
    auto bounds = attractor_bounds(f);
    ASSERT_TRUE(bounds.ok()) << bounds.error();
    EXPECT_TRUE(std::isfinite(bounds->xmin) && std::isfinite(bounds->xmax));
    EXPECT_DOUBLE_EQ(bounds->ymin, 0.0);  // every point stays on the x axis: a flat box
    EXPECT_TRUE(frame_view(bounds.value(), 64, 64).valid());
}

TEST(ChaosEngine, InvalidIfsIsRefused) {
    Ifs f;
    auto e = ChaosEngine::create(f);
    ASSERT_FALSE(e.ok());
    EXPECT_NE(e.error().find("no maps"), std::string::npos);
    f.maps = {IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0, 0)};
    EXPECT_FALSE(ChaosEngine::create(f).ok());
    EXPECT_FALSE(chaos_points(f, 1, 10).ok());
    Histogram h = Histogram::make(8, 8, Bounds2{});
    EXPECT_FALSE(run_one_walker(f, h, 10).ok());
}

TEST(ChaosEngine, OneWalkerBaselineDrawsTheSamePicture) {
    Ifs f = fern();
    auto b = attractor_bounds(f);
    ASSERT_TRUE(b.ok());
    const Bounds2 view = frame_view(b.value(), 128, 128);
    Histogram h1 = Histogram::make(128, 128, view), h2 = Histogram::make(128, 128, view);
    auto r = run_one_walker(f, h1, 2000000, 1);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value(), h1.plotted);
    auto e = ChaosEngine::create(f, ChaosOptions{2});
    ASSERT_TRUE(e.ok());
    e.value().run(h2, 2000000);
    EXPECT_GE(iou(mask_from_histogram(h1), mask_from_histogram(h2)), 0.95);
}

TEST(ChaosEngine, ThreeDProjection) {
    Ifs t = library("classic3d.ifs", "tetrahedron");
    auto e = ChaosEngine::create(t, ChaosOptions{1});
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e.value().dim(), 3);
    std::vector<float> pts = e.value().sample(10000);
    ASSERT_EQ(pts.size(), 30000u);
    for (size_t i = 0; i < pts.size(); i += 3) {  // inside the tetrahedron: |x|,|y|,|z| <= 1 and x+y+z >= -1 ...
        ASSERT_LE(std::fabs(pts[i]), 1.0f + 1e-5f);
        ASSERT_GE(pts[i] + pts[i + 1] + pts[i + 2], -1.0f - 1e-5f);
    }
    auto b3 = attractor_bounds3(t);
    ASSERT_TRUE(b3.ok());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b3->lo[k], -1.0, 0.02);
        EXPECT_NEAR(b3->hi[k], 1.0, 0.02);
    }
    // viewed along z (identity projection) vs turned: different pictures, both non-empty
    Histogram a = Histogram::make(64, 64, Bounds2{-1.8, 1.8, -1.8, 1.8}), b = a;
    e.value().run(a, 100000);
    e.value().set_projection(oblique_projection(40, 25));
    e.value().run(b, 100000);
    EXPECT_GT(a.covered(), 200u);
    EXPECT_GT(b.covered(), 200u);
    EXPECT_LT(iou(mask_from_histogram(a), mask_from_histogram(b)), 0.9);
}

TEST(Framing, SierpinskiBoundsAndViews) {
    auto b = attractor_bounds(sierpinski());
    ASSERT_TRUE(b.ok());
    EXPECT_NEAR(b->xmin, 0.0, 1e-3);
    EXPECT_NEAR(b->xmax, 1.0, 1e-3);
    EXPECT_NEAR(b->ymin, 0.0, 1e-3);
    EXPECT_NEAR(b->ymax, std::sqrt(3.0) / 2, 1e-3);
    Bounds2 v = frame_view(b.value(), 200, 100, 0.05);
    EXPECT_NEAR(v.width() / v.height(), 2.0, 1e-12);
    EXPECT_LE(v.xmin, b->xmin);
    EXPECT_GE(v.ymax, b->ymax);
    // a single point (every map sends everything to (2,3)) still gives a usable view
    Ifs dot;
    dot.maps = {IfsMap::from_2d(0, 0, 0, 0, 2, 3, 1)};
    auto db = attractor_bounds(dot);
    ASSERT_TRUE(db.ok());
    Bounds2 dv = frame_view(db.value(), 64, 64);
    EXPECT_TRUE(dv.valid());
    EXPECT_TRUE(dv.xmin < 2 && dv.xmax > 2);
}

TEST(Masks, IouAndDilate) {
    Mask a;
    a.width = a.height = 4;
    a.on.assign(16, 0);
    Mask b = a;
    EXPECT_DOUBLE_EQ(iou(a, b), 1.0) << "both empty";
    a.on[5] = 1;
    EXPECT_DOUBLE_EQ(iou(a, b), 0.0);
    b.on[5] = 1;
    b.on[6] = 1;
    EXPECT_DOUBLE_EQ(iou(a, b), 0.5);
    Mask d = dilate(a, 1);
    EXPECT_EQ(d.count(), 9u);
    EXPECT_DOUBLE_EQ(iou(dilate(a, 1), dilate(b, 1)), 9.0 / 12.0);
    Mask c;
    c.width = 2;
    c.height = 8;
    c.on.assign(16, 1);
    EXPECT_DOUBLE_EQ(iou(a, c), 0.0) << "sizes differ";
}

TEST(Masks, CoverageOfTheCarpetMatchesItsArea) {
    // The carpet at 243x243 over the unit square: level-5 squares are exactly one pixel; a pixel is
    // covered when the attractor meets it, so coverage ~ (8/9)^5 of the pixels, a bit more for
    // the pixels that share boundary lines. Tolerance: 0.53..0.66 of the square.
    Ifs c = library("classic.ifs", "carpet");
    auto m = coverage_mask(c, 243, 243, Bounds2{0, 1, 0, 1});
    ASSERT_TRUE(m.ok()) << m.error();
    const double frac = double(m->count()) / (243.0 * 243.0);
    EXPECT_GT(frac, std::pow(8.0 / 9.0, 5) - 0.02);
    EXPECT_LT(frac, 0.66);
    // the centre hole is empty
    for (int y = 90; y < 150; ++y)
        for (int x = 90; x < 150; ++x) ASSERT_EQ(m->on[size_t(y) * 243 + size_t(x)], 0) << x << "," << y;
    EXPECT_FALSE(coverage_mask(c, 0, 10, Bounds2{}).ok());
    EXPECT_FALSE(coverage_mask(c, 10, 10, Bounds2{0, 0, 0, 1}).ok());
}

// ---- the SIMD lanes (2D, <= 8 maps, 8 walkers) and their 16-bit accumulation --------------------------
TEST(ChaosEngineSimd, SixteenBitAndThirtyTwoBitAccumulationAgree) {
    // one run of 600,000 points into 1024² accumulates in 16 bits (n >= pixels / 2); two runs of
    // 300,000 go straight to the 32-bit counts. The walkers take the same steps, so the pictures match.
    auto a = ChaosEngine::create(fern(), ChaosOptions{3});
    auto b = ChaosEngine::create(fern(), ChaosOptions{3});
    ASSERT_TRUE(a.ok() && b.ok());
    const Bounds2 v{-2.5, 3, -0.2, 10.2};
    Histogram h1 = Histogram::make(1024, 1024, v), h2 = Histogram::make(1024, 1024, v);
    a.value().run(h1, 600000);
    b.value().run(h2, 300000);
    b.value().run(h2, 300000);
    EXPECT_EQ(h1.plotted, h2.plotted);
    EXPECT_EQ(sum(h1.counts), h1.plotted);
    EXPECT_TRUE(h1.counts == h2.counts) << "the 16-bit path must give the same counts";
}

TEST(ChaosEngineSimd, CountsPastSixtyFiveThousandCarry) {
    // one map shrinking everything towards the origin: every point lands in one pixel
    Ifs f;
    f.maps = {IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0, 1)};
    auto e = ChaosEngine::create(f, ChaosOptions{1});
    ASSERT_TRUE(e.ok());
    Histogram h = Histogram::make(512, 512, Bounds2{-1, 1, -1, 1});   // 2^18 pixels: the 16-bit path
    e.value().run(h, 300000);
    EXPECT_EQ(h.plotted, 300000u);
    EXPECT_EQ(h.max_count(), 300000u) << "65,536 · 4 + 37,856: four carries";
    EXPECT_EQ(h.covered(), 1u);
    e.value().run(h, 300000);
    EXPECT_EQ(h.max_count(), 600000u) << "the 16-bit buffer starts from zero on every run";
}

TEST(ChaosEngineSimd, PerMapPlanesSumToTheCounts) {
    auto e = ChaosEngine::create(fern(), ChaosOptions{9});
    ASSERT_TRUE(e.ok());
    Histogram h = Histogram::make(256, 256, Bounds2{-2.5, 3, -0.2, 10.2}, 4);
    e.value().run(h, 400000);
    const size_t px = 256 * 256;
    uint64_t stem = 0;
    for (size_t i = 0; i < px; ++i) {
        uint64_t s = 0;
        for (int k = 0; k < 4; ++k) s += h.map_counts[size_t(k) * px + i];
        ASSERT_EQ(s, h.counts[i]) << "pixel " << i;
        stem += h.map_counts[i];
    }
    // the stem map has probability 0.01
    EXPECT_NEAR(double(stem) / double(h.plotted), 0.01, 0.002);
}

TEST(ChaosEngineSimd, WalkersBeyondEightMixSimdAndScalar) {
    // 12 walkers: 8 in the SIMD lanes, 4 in the scalar loop; 20 maps (Menger-like 2D) take the scalar path
    for (int walkers : {8, 12, 16, 1}) {
        ChaosOptions o{5};
        o.walkers = walkers;
        auto e = ChaosEngine::create(sierpinski(), o);
        ASSERT_TRUE(e.ok());
        Histogram h = Histogram::make(128, 128, Bounds2{-0.05, 1.05, -0.05, 1.05});
        e.value().run(h, 100003);
        EXPECT_EQ(h.points() + h.runaway, 100003u) << walkers << " walkers";
        EXPECT_EQ(sum(h.counts), h.plotted);
        EXPECT_GT(h.covered(), 1500u) << walkers << " walkers";
    }
}

// ---- bounded work for IFS that run away (ifs_limits.hpp) ---------------------------------------------------
namespace {
// `huge { 1e300 0 0 1e300 0 0 .5  .5 0 0 .5 .5 0 .5 }`
Ifs huge_map() {
    Ifs f;
    f.name = "huge";
    f.maps = {IfsMap::from_2d(1e300, 0, 0, 1e300, 0, 0, .5), IfsMap::from_2d(.5, 0, 0, .5, .5, 0, .5)};
    return f;
}
// Average contraction, but a map that stretches by 1e10 one step in fifty: nearly every use of it runs away.
Ifs rare_blowup() {
    Ifs f;
    f.maps = {IfsMap::from_2d(.5, 0, 0, .5, 1, 0, .98), IfsMap::from_2d(1e10, 0, 0, 1e10, 0, 0, .02)};
    return f;
}
}  // namespace

TEST(ChaosBounded, AHugeMapIsRefusedEverywhereWithItsCode) {
    const Ifs f = huge_map();
    auto e = ChaosEngine::create(f);
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.code(), Errc::Degenerate);
    EXPECT_NE(e.error().find("map 1 stretches by 1e300"), std::string::npos) << e.error();
    auto pts = chaos_points(f, 1, 1000);                 // was: restarted forever
    ASSERT_FALSE(pts.ok());
    EXPECT_EQ(pts.code(), Errc::Degenerate);
    auto b = attractor_bounds(f, 60000, 3);              // was: restarted forever (the page's framing)
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.code(), Errc::Degenerate);
    EXPECT_NE(b.error().find("no bounded attractor"), std::string::npos) << b.error();
    Histogram h = Histogram::make(8, 8, Bounds2{0, 1, 0, 1});
    EXPECT_EQ(run_one_walker(f, h, 1000).code(), Errc::Degenerate);
    EXPECT_EQ(coverage_mask(f, 8, 8, Bounds2{0, 1, 0, 1}, 1000).code(), Errc::Degenerate);
    Ifs f3;                                              // the 3D path
    f3.dim = 3;
    f3.maps = {IfsMap::from_3d({1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300, 0, 0, 0}, .5),
               IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, 1, 0, 0}, .5)};
    auto b3 = attractor_bounds3(f3, 100000, 5);
    ASSERT_FALSE(b3.ok());
    EXPECT_EQ(b3.code(), Errc::Degenerate);
    EXPECT_EQ(attractor_bounds(f3, 1000, 1, oblique_projection()).code(), Errc::Degenerate);
}

TEST(ChaosBounded, PointsWhereEveryStepRunsAwayEndInTheStartPoint) {
    // every point of this attractor has |x| + |y| = 2, beyond an escape radius of 1e-3: every step "runs
    // away". points() used to restart for ever; now each point gets kMaxTriesPerPoint tries, then the start
    // point, the fixed point (2, 0) of map 1.
    Ifs f;
    f.maps = {IfsMap::from_2d(.5, 0, 0, .5, 1, 0, .6), IfsMap::from_2d(.5, 0, 0, .5, 0, 1, .4)};
    ChaosOptions o;
    o.escape_radius = 1e-3;
    o.burn_in = 10000;
    auto e = ChaosEngine::create(f, o);
    ASSERT_TRUE(e.ok()) << e.error();
    const size_t n = 2000;
    std::vector<float> pts = e.value().sample(n);
    ASSERT_EQ(pts.size(), 2 * n);
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(pts[2 * i], 2.0f) << i;
        ASSERT_EQ(pts[2 * i + 1], 0.0f) << i;
    }
    EXPECT_EQ(e.value().fallbacks(), n);
    EXPECT_EQ(e.value().runaways(), n * kMaxTriesPerPoint);
    // the work: one step per try, restart burn-ins only within the budget (not 10,000 per restart)
    EXPECT_LE(e.value().work(), n * kMaxTriesPerPoint + n * kRestartWorkPerPoint + kRestartWorkFloor);
    // run(): every point is a runaway, counted and dropped, at most n + the budget steps
    e.value().reseed(1);
    Histogram h = Histogram::make(16, 16, Bounds2{0, 1, 0, 1});
    const uint64_t m = 200000;
    e.value().run(h, m);
    EXPECT_EQ(h.runaway, m);
    EXPECT_EQ(h.points(), 0u);
    EXPECT_LE(e.value().work(), m + m * kRestartWorkPerPoint + kRestartWorkFloor);   // was m · (1 + 10000)
}

TEST(ChaosBounded, RestartsOfARareBlowUpStayWithinTheBudget) {
    const Ifs f = rare_blowup();
    ASSERT_TRUE(validate(f).ok()) << validate(f).message();
    ChaosOptions o;
    o.burn_in = 10000;
    auto e = ChaosEngine::create(f, o);
    ASSERT_TRUE(e.ok());
    Histogram h = Histogram::make(64, 64, Bounds2{-1, 3, -1, 3});
    const uint64_t n = 1000000;
    e.value().run(h, n);
    EXPECT_GT(h.runaway, n / 100);                       // about one step in fifty runs away
    EXPECT_EQ(h.points() + h.runaway, n);
    EXPECT_LE(e.value().work(), n + n * kRestartWorkPerPoint + kRestartWorkFloor);   // was about 200 n
    EXPECT_GT(h.plotted, n / 2);                         // and the picture is still drawn
    // the one-walker reference does not silently change its points: past the budget it is an error
    auto pts = chaos_points(f, 1, 100000, 10000);
    ASSERT_FALSE(pts.ok());
    EXPECT_EQ(pts.code(), Errc::Budget);
    EXPECT_NE(pts.error().find("the chaos game's points keep running away"), std::string::npos) << pts.error();
    // with the default burn-in the same IFS is within the budget
    auto ok = chaos_points(f, 1, 100000);
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_EQ(ok->size(), 200000u);
    auto b = attractor_bounds(f);
    ASSERT_TRUE(b.ok()) << b.error();
    EXPECT_TRUE(frame_view(b.value(), 64, 64).valid());   // (a flat box: every point is on the x axis)
}
}  // namespace t_chaos_test
