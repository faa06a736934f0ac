// hutchinson_test.cpp — the deterministic algorithm: piece counts m^k and the cap message, composed
// maps, levels 0..k, the Sierpinski area law, agreement with the chaos game (IoU >= 0.9 at 256²) for
// fixed levels and for the adaptive pieces (every library entry, the fern included), the adaptive
// pieces' sizes, the Sierpinski 3^k law, and the cap / non-contraction errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hutchinson.hpp"
#include "ifs_file.hpp"
#include "ifs_test_util.hpp"

namespace t_hutchinson_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs library(const std::string& file, const std::string& name) { return test::library_entry(file, name); }
double area(const Polygon& p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 u = p[i], v = p[(i + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return std::fabs(a) / 2;
}
double diameter(const Polygon& p) {  // independent of polygon_diameter(): the farthest pair of vertices
    double d = 0;
    for (const Vec2& u : p)
        for (const Vec2& v : p) d = std::max(d, std::hypot(u.x - v.x, u.y - v.y));
    return d;
}
// The fern framed at 256² as the adaptive tests use it: its box, the view and one pixel's size.
struct FramedFern {
    Ifs fern;
    Bounds2 box, view;
    double pixel = 0;
};
FramedFern framed_fern(uint64_t bound_points) {
    FramedFern f;
    f.fern = library("classic.ifs", "fern");
    auto b = attractor_bounds(f.fern, bound_points);
    EXPECT_TRUE(b.ok());
    f.box = b.value();
    f.view = frame_view(f.box, 256, 256, 0.05);
    f.pixel = pixel_size(f.view, 256, 256);
    return f;
}
}  // namespace

TEST(PieceCount, PowersAndTheCap) {
    EXPECT_EQ(piece_count(3, 0).value(), 1u);
    EXPECT_EQ(piece_count(3, 5).value(), 243u);
    EXPECT_EQ(piece_count(20, 4).value(), 160000u);  // Menger level 4
    EXPECT_EQ(piece_count(1, 1000).value(), 1u);
    auto over = piece_count(3, 12, 100000);
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.error(), "level 12 of a 3-map IFS has 3^12 = 531441 pieces, more than the cap of 100000: choose level <= 10");
    auto huge = piece_count(20, 60);
    ASSERT_FALSE(huge.ok());
    EXPECT_NE(huge.error().find("20^60"), std::string::npos) << huge.error();
    EXPECT_FALSE(piece_count(0, 1).ok());
    EXPECT_FALSE(piece_count(2, -1).ok());
}

TEST(LevelPieces, CountsAndComposition) {
    Ifs f = library("classic.ifs", "fern");
    for (int k = 0; k <= 4; ++k) {
        auto p = level_pieces(f, k);
        ASSERT_TRUE(p.ok()) << p.error();
        EXPECT_EQ(p->size(), size_t(std::pow(4.0, k))) << "level " << k;
    }
    auto l2 = level_pieces(f, 2).value();
    // order: (i1, i2) lexicographic, piece = f_i1 ∘ f_i2
    const Vec2 q(0.3, 0.7);
    for (int i1 = 0; i1 < 4; ++i1)
        for (int i2 = 0; i2 < 4; ++i2) {
            const LevelPiece& p = l2[size_t(i1 * 4 + i2)];
            EXPECT_EQ(p.first, i1);
            const Vec2 want = f.maps[size_t(i1)].apply(f.maps[size_t(i2)].apply(q));
            const Vec2 got = p.map.apply(q);
            EXPECT_NEAR(got.x, want.x, 1e-14);
            EXPECT_NEAR(got.y, want.y, 1e-14);
        }
    auto l0 = level_pieces(f, 0).value();
    EXPECT_EQ(l0[0].first, -1);
    EXPECT_EQ(l0[0].map.apply(q).x, q.x);
    auto capped = level_pieces(f, 11, 1000);
    ASSERT_FALSE(capped.ok());
    EXPECT_NE(capped.error().find("choose level <= 4"), std::string::npos) << capped.error();
}

TEST(Levels, SierpinskiTrianglesShrinkByThreeQuarters) {
    Ifs f = library("classic.ifs", "sierpinski");
    const Polygon start = unit_triangle();
    auto levels = hutchinson_levels(f, start, 6);
    ASSERT_TRUE(levels.ok()) << levels.error();
    ASSERT_EQ(levels->size(), 7u);
    const double a0 = area(start);
    for (int k = 0; k <= 6; ++k) {
        const Level& l = levels.value()[size_t(k)];
        EXPECT_EQ(l.level, k);
        ASSERT_EQ(l.pieces.size(), size_t(std::pow(3.0, k)));
        double total = 0;
        for (const auto& p : l.pieces) {
            total += area(p);
            for (const Vec2& v : p) {  // every piece stays inside the start triangle
                ASSERT_GE(v.y, -1e-12);
                ASSERT_LE(v.y, std::sqrt(3.0) * v.x + 1e-12);
                ASSERT_LE(v.y, std::sqrt(3.0) * (1 - v.x) + 1e-12);
            }
        }
        EXPECT_NEAR(total, a0 * std::pow(0.75, k), 1e-12) << "level " << k;
    }
    auto too_many = hutchinson_levels(f, start, 14, 100000);
    EXPECT_FALSE(too_many.ok());
}

TEST(Levels, ThreeDPieces) {
    Ifs m = library("classic3d.ifs", "menger");
    auto p = level_pieces(m, 2);
    ASSERT_TRUE(p.ok());
    ASSERT_EQ(p->size(), 400u);
    // each level-2 cube has side 1/9 and lies in the unit cube
    for (const auto& piece : p.value()) {
        EXPECT_NEAR(piece.map.m[0], 1.0 / 9, 1e-15);
        for (double t : piece.map.t) {
            EXPECT_GE(t, -1e-15);
            EXPECT_LE(t + 1.0 / 9, 1.0 + 1e-12);
        }
    }
}

TEST(Rasterize, FillsPixelCentresAndKeepsThinPieces) {
    Histogram h = Histogram::make(10, 10, Bounds2{0, 10, 0, 10}, 2);
    Level l;
    l.pieces = {rect_polygon(Bounds2{2.2, 4.8, 0.1, 1.9}), {Vec2(7.2, 8.3), Vec2(7.3, 8.3), Vec2(7.3, 8.4)}};  // 3x2 block, a speck
    l.first = {0, 1};
    rasterize_level(l, h);
    EXPECT_EQ(h.covered(), 7u);
    // y up: y in [0,2) is the bottom two rows (8, 9)
    EXPECT_GE(h.counts[9 * 10 + 2], 1u);
    EXPECT_GE(h.counts[8 * 10 + 4], 1u);
    EXPECT_EQ(h.counts[8 * 10 + 5], 0u);
    EXPECT_EQ(h.counts[7 * 10 + 2], 0u);
    EXPECT_GE(h.counts[1 * 10 + 7], 1u);                  // the speck marks its own pixel
    EXPECT_GE(h.map_counts[100 + 1 * 10 + 7], 1u);        // in the plane of map 2
    EXPECT_EQ(h.plotted, 2u);
}

TEST(Agreement, ChaosAndDeterministicCoverage) {
    // The deterministic level k started from the attractor's bounding box contains the attractor,
    // and converges to it; at 256² the covered pixels agree with the chaos game's (IoU >= 0.9).
    struct Case { const char* name; int level; };
    // (The fern converges slowly along its 0.85 frond map, 0.85^k, so fixed levels stay coarse there:
    // Adaptive.EveryLibraryEntryAgreesWithTheChaosGame covers it, and every other entry, adaptively.)
    for (const Case c : {Case{"sierpinski", 8}, Case{"carpet", 5}, Case{"dragon", 14}, Case{"maple", 8},
                         Case{"koch", 6}, Case{"cantor", 5}, Case{"levy", 14}}) {
        Ifs f = library("classic.ifs", c.name);
        auto b = attractor_bounds(f, 400000);
        ASSERT_TRUE(b.ok());
        const Bounds2 view = frame_view(b.value(), 256, 256, 0.05);
        auto chaos = coverage_mask(f, 256, 256, view, 256 * 256 * 60);
        ASSERT_TRUE(chaos.ok()) << chaos.error();
        auto det = deterministic_mask(f, rect_polygon(b.value()), c.level, 256, 256, view);
        ASSERT_TRUE(det.ok()) << det.error();
        const double j = iou(chaos.value(), det.value());
        EXPECT_GE(j, 0.9) << c.name << " level " << c.level << ": IoU " << j << " (chaos " << chaos->count()
                          << " px, deterministic " << det->count() << " px)";
    }
}

TEST(Adaptive, EveryLibraryEntryAgreesWithTheChaosGame) {
    // Adaptive pieces of about one pixel, started from the attractor's bounding box: IoU >= 0.9 with the
    // chaos game at 256² for every entry of classic.ifs, the fern included (its frond pieces go to
    // level ~37, its stem pieces stop at level ~4).
    // 0.75 px rather than exactly 1: the Koch curve's level-5 pieces are 0.995 px across, so "1 px"
    // stops there and the conservative drawing of 1-px pieces thickens the curve (IoU 0.89); 0.75 px
    // takes level 6. The maple's maps overlap (sum of |det| = 1.21 > 1), so its piece count grows
    // faster than the area (about 1.4 million at 2 px, several million at 1 px): it is checked at 2 px.
    auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs");
    ASSERT_TRUE(f.ok()) << f.error();
    std::vector<std::string> names;
    for (const Ifs& e : f->entries) names.push_back(e.name);
    for (const char* want : {"sierpinski", "fern", "dragon", "levy", "koch", "carpet", "cantor", "maple", "spiral"})
        EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
    for (const Ifs& e : f->entries) {
        auto b = attractor_bounds(e, 400000);
        ASSERT_TRUE(b.ok()) << e.name;
        const Bounds2 view = frame_view(b.value(), 256, 256, 0.05);
        auto chaos = coverage_mask(e, 256, 256, view, 256 * 256 * 60);
        ASSERT_TRUE(chaos.ok()) << chaos.error();
        const double pixels = e.name == "maple" ? 2.0 : 0.75;
        auto det = deterministic_mask_adaptive(e, rect_polygon(b.value()), pixels * pixel_size(view, 256, 256), 256, 256, view);
        ASSERT_TRUE(det.ok()) << e.name << ": " << det.error();
        const double j = iou(chaos.value(), det.value());
        EXPECT_GE(j, 0.9) << e.name << " at " << pixels << " px: IoU " << j << " (chaos " << chaos->count()
                          << " px, adaptive " << det->count() << " px)";
    }
}

TEST(Adaptive, FernPiecesAreAtMostTheSizeAndCoverTheAttractor) {
    const FramedFern ff = framed_fern(400000);
    const Ifs& fern = ff.fern;
    const Bounds2 view = ff.view;
    const double s = ff.pixel;
    EXPECT_NEAR(s, view.width() / 256, 1e-15);
    auto l = hutchinson_adaptive(fern, rect_polygon(ff.box), s);
    ASSERT_TRUE(l.ok()) << l.error();
    const Level& lv = l.value();
    ASSERT_GT(lv.pieces.size(), 1000u);
    ASSERT_EQ(lv.first.size(), lv.pieces.size());
    ASSERT_EQ(lv.depth.size(), lv.pieces.size());
    double largest = 0;
    int shallow = 1 << 30, deep = 0;
    for (size_t k = 0; k < lv.pieces.size(); ++k) {
        const double d = diameter(lv.pieces[k]);
        ASSERT_LE(d, s) << "piece " << k << " at level " << lv.depth[k];
        EXPECT_NEAR(polygon_diameter(lv.pieces[k]), d, 1e-15);
        largest = std::max(largest, d);
        shallow = std::min(shallow, lv.depth[k]);
        deep = std::max(deep, lv.depth[k]);
        if (k > 0) {
            ASSERT_LE(lv.first[k - 1], lv.first[k]) << "lexicographic order";
        }
    }
    EXPECT_GT(largest, 0.5 * s) << "not subdivided further than needed";
    EXPECT_EQ(lv.level, deep);
    EXPECT_EQ(lv.first.front(), 0);
    EXPECT_EQ(lv.first.back(), 3);
    // adaptive: the stem (0.16) stops early, the frond (0.85) goes deep
    EXPECT_LE(shallow, 5);
    EXPECT_GE(deep, 30);
    // The pieces form a complete set of words, so they cover the attractor: (almost) every pixel the
    // chaos game hits is covered (the engine's float points may land a hair outside).
    auto chaos = coverage_mask(fern, 256, 256, view, 256 * 256 * 60);
    ASSERT_TRUE(chaos.ok());
    auto det = deterministic_mask_adaptive(fern, rect_polygon(ff.box), s, 256, 256, view);
    ASSERT_TRUE(det.ok()) << det.error();
    size_t missed = 0;
    for (size_t i = 0; i < chaos->on.size(); ++i) missed += chaos->on[i] && !det->on[i];
    EXPECT_LE(missed, chaos->count() / 1000) << missed << " chaos pixels not covered";
    // the streaming mask equals the stored pieces drawn with rasterize_level
    Histogram h = Histogram::make(256, 256, view);
    rasterize_level(lv, h);
    EXPECT_EQ(mask_from_histogram(h).on, det->on);
    Histogram h2 = Histogram::make(256, 256, view, 4);
    auto st = rasterize_adaptive(fern, rect_polygon(ff.box), s, h2);
    ASSERT_TRUE(st.ok()) << st.error();
    EXPECT_EQ(st->pieces, lv.pieces.size());
    EXPECT_EQ(st->min_level, shallow);
    EXPECT_EQ(st->max_level, deep);
    EXPECT_EQ(h2.counts, h.counts);
    EXPECT_EQ(h2.plotted, h.plotted);
}

TEST(Adaptive, SierpinskiGivesThreeToTheKPieces) {
    // Similarities by 1/2: a level-k piece is 0.5^k · diam(start) across, so size s gives exactly the
    // 3^k pieces of level k for the first k with 0.5^k · diam < s, the same pieces as hutchinson_level.
    Ifs f = library("classic.ifs", "sierpinski");
    for (const Polygon& start : {unit_triangle(), unit_square()}) {
        const double diam = diameter(start);  // 1 and sqrt(2)
        for (double s : {3.0, 0.9 * diam, 0.3, 0.2, 0.1, 0.07, 0.01, 0.003}) {
            int k = 0;
            while (!(std::pow(0.5, k) * diam < s)) ++k;
            auto a = hutchinson_adaptive(f, start, s);
            ASSERT_TRUE(a.ok()) << a.error();
            ASSERT_EQ(a->pieces.size(), size_t(std::pow(3.0, k))) << "s " << s << ", k " << k;
            EXPECT_EQ(a->level, k);
            for (int d : a->depth) ASSERT_EQ(d, k);
            auto fixed = hutchinson_level(f, start, k);
            ASSERT_TRUE(fixed.ok());
            for (size_t i = 0; i < a->pieces.size(); ++i) {
                ASSERT_EQ(a->first[i], fixed->first[i]) << "piece " << i;
                for (size_t v = 0; v < start.size(); ++v) {
                    ASSERT_NEAR(a->pieces[i][v].x, fixed->pieces[i][v].x, 1e-12) << "piece " << i;
                    ASSERT_NEAR(a->pieces[i][v].y, fixed->pieces[i][v].y, 1e-12) << "piece " << i;
                }
            }
        }
    }
}

TEST(Adaptive, CapAndBadInputErrors) {
    Ifs fern = library("classic.ifs", "fern");
    const Polygon box = rect_polygon(Bounds2{-2.2, 2.7, 0, 10});
    // too small a size for the cap
    auto small = hutchinson_adaptive(fern, box, 1e-4, 100000);
    ASSERT_FALSE(small.ok());
    EXPECT_EQ(small.code(), Errc::Budget);
    EXPECT_EQ(small.error(), "the adaptive deterministic algorithm needs more than 100000 pieces to make every piece "
                             "at most 0.0001 across: choose a larger piece size or raise the cap");
    auto small_mask = deterministic_mask_adaptive(fern, box, 1e-4, 64, 64, Bounds2{-3, 3, 0, 10}, 100000);
    ASSERT_FALSE(small_mask.ok());
    EXPECT_EQ(small_mask.code(), Errc::Budget);
    EXPECT_EQ(small_mask.error(), small.error());
    EXPECT_TRUE(hutchinson_adaptive(fern, box, 0.2, 100000).ok());  // a larger size fits
    // a map with det = 0 alone (the fern's stem) is fine: one chain that shrinks by 0.16
    Ifs stem;
    stem.maps = {fern.maps[0]};
    auto st = hutchinson_adaptive(stem, box, 0.01);
    ASSERT_TRUE(st.ok()) << st.error();
    EXPECT_EQ(st->pieces.size(), 1u);
    EXPECT_EQ(st->level, 4);  // the box is 11.1 across, then a segment 1.6, 0.256, 0.041, 0.0066
    // maps that do not contract end with an error, not a hang
    Ifs still;  // the identity next to a contraction: the identity's pieces never shrink
    still.maps = {IfsMap::from_2d(1, 0, 0, 1, 0, 0), IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0)};
    auto e1 = hutchinson_adaptive(still, unit_square(), 0.01);
    ASSERT_FALSE(e1.ok());
    EXPECT_NE(e1.error().find("map 1 does not contract (factor 1 >= 1)"), std::string::npos) << e1.error();
    Ifs grow;   // an expansion after a contraction: the cap or the level limit, whichever comes first
    grow.maps = {IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0), IfsMap::from_2d(2, 0, 0, 2, 1, 0)};
    auto e2 = hutchinson_adaptive(grow, unit_square(), 0.01, 10000);
    ASSERT_FALSE(e2.ok());
    EXPECT_NE(e2.error().find("map 2 does not contract (factor 2 >= 1)"), std::string::npos) << e2.error();
    Ifs turn;   // one rotation: a single chain of equal pieces
    turn.maps = {IfsMap::from_2d(0, -1, 1, 0, 0, 0)};
    auto e3 = deterministic_mask_adaptive(turn, unit_square(), 0.5, 32, 32, Bounds2{-1, 1, -1, 1});
    ASSERT_FALSE(e3.ok());
    EXPECT_NE(e3.error().find("reached level 100000 with a piece still 1.41421 across"), std::string::npos) << e3.error();
    // bad sizes and inputs
    for (double s : {0.0, -1.0, std::nan(""), double(INFINITY)}) {
        auto r = hutchinson_adaptive(fern, box, s);
        ASSERT_FALSE(r.ok()) << s;
        EXPECT_NE(r.error().find("must be a finite number > 0"), std::string::npos) << r.error();
    }
    EXPECT_FALSE(hutchinson_adaptive(Ifs{}, box, 0.1).ok());
    EXPECT_FALSE(hutchinson_adaptive(fern, Polygon{Vec2(0, 0)}, 0.1).ok());
    Ifs nan_map;
    nan_map.maps = {IfsMap::from_2d(0.5, 0, 0, std::nan(""), 0, 0)};
    auto n = hutchinson_adaptive(nan_map, box, 0.1);
    ASSERT_FALSE(n.ok());
    EXPECT_NE(n.error().find("map 1"), std::string::npos) << n.error();
    EXPECT_FALSE(deterministic_mask_adaptive(fern, box, 0.1, 0, 64, Bounds2{-3, 3, 0, 10}).ok());
    // an overflowed (NaN) vertex never counts as small enough
    EXPECT_TRUE(std::isnan(polygon_diameter({Vec2(0, 0), Vec2(std::nan(""), 0), Vec2(3, 4)})));
    EXPECT_EQ(polygon_diameter({Vec2(0, 0), Vec2(1, 0), Vec2(3, 4)}), 5.0);
}

TEST(Adaptive, CountingMatchesDrawing) {
    // count_adaptive walks the same pieces as rasterize_adaptive without drawing them (the page uses it
    // to find a size under the cap before drawing)
    const FramedFern ff = framed_fern(200000);
    const Ifs& fern = ff.fern;
    const double s = ff.pixel;
    Histogram h = Histogram::make(256, 256, ff.view);
    auto drawn = rasterize_adaptive(fern, rect_polygon(ff.box), s, h);
    auto counted = count_adaptive(fern, rect_polygon(ff.box), s);
    ASSERT_TRUE(drawn.ok() && counted.ok());
    EXPECT_EQ(counted->pieces, drawn->pieces);
    EXPECT_EQ(counted->min_level, drawn->min_level);
    EXPECT_EQ(counted->max_level, drawn->max_level);
    auto over = count_adaptive(fern, rect_polygon(ff.box), s, drawn->pieces - 1);
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.code(), Errc::Budget) << over.error();   // callers branch on the code, never the text
    EXPECT_NE(over.error().find("needs more than"), std::string::npos) << over.error();
}
}  // namespace t_hutchinson_test
