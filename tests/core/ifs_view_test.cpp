// ifs_view_test.cpp — start shapes, the adaptive size search and render_ifs_histogram (ifs_view.hpp).
#include <gtest/gtest.h>

#include <string>

#include "ifs_file.hpp"
#include "ifs_test_util.hpp"
#include "ifs_view.hpp"

namespace t_ifs_view_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs library(const std::string& file, const std::string& name) { return test::library_entry(file, name); }
}  // namespace

TEST(StartShape, NamesAndFlatBoxes) {
    EXPECT_EQ(parse_start_shape("box").value(), StartShape::Box);
    EXPECT_EQ(parse_start_shape("triangle").value(), StartShape::Triangle);
    EXPECT_FALSE(parse_start_shape("circle").ok());
    const Polygon flat = start_polygon(StartShape::Box, Bounds2{0, 1, 2, 2});   // a segment attractor
    ASSERT_EQ(flat.size(), 4u);
    EXPECT_NEAR(flat[2].y - flat[0].y, 2e-3, 1e-12);   // grown by 1e-3 on each side
    EXPECT_EQ(start_polygon(StartShape::Square, Bounds2{}).size(), 4u);
}

TEST(AdaptiveFit, DoublesTheSizeUntilTheCapFitsAndOnlyThen) {
    const Ifs fern = library("classic.ifs", "fern");
    auto box = attractor_bounds(fern, 100000);
    ASSERT_TRUE(box.ok());
    const Polygon start = rect_polygon(box.value());
    Histogram h = Histogram::make(200, 200, frame_view(box.value(), 200, 200, 0.04));
    const double unit = pixel_size(h.view, h.width, h.height);
    auto one = count_adaptive(fern, start, 1 * unit);
    ASSERT_TRUE(one.ok());
    const size_t cap = one->pieces / 3;         // 1 px needs more than the cap
    auto fixed = rasterize_adaptive_fit(fern, start, h, 1, 1, cap);   // no doubling allowed
    ASSERT_FALSE(fixed.ok());
    EXPECT_EQ(fixed.code(), Errc::Budget);
    Histogram h2 = Histogram::make(200, 200, h.view);
    auto fit = rasterize_adaptive_fit(fern, start, h2, 1, 32, cap);
    ASSERT_TRUE(fit.ok()) << fit.error();
    EXPECT_GT(fit->pixels, 1.0);
    EXPECT_LE(fit->stats.pieces, cap);
    auto smaller = count_adaptive(fern, start, fit->pixels / 2 * unit, cap);
    EXPECT_FALSE(smaller.ok());                 // the size used is the smallest power of two that fits
    EXPECT_GT(h2.covered(), 0u);
    Histogram h3 = Histogram::make(200, 200, h.view);
    auto roomy = rasterize_adaptive_fit(fern, start, h3, 1, 32, one->pieces);
    ASSERT_TRUE(roomy.ok());
    EXPECT_EQ(roomy->pixels, 1.0);              // fits at once: not coarsened
}

TEST(RenderIfsHistogram, EachAlgorithmDrawsTheSierpinskiTriangle) {
    const Ifs s = library("classic.ifs", "sierpinski");
    ImageRequest q;
    q.width = q.height = 128;
    q.points = 200000;
    auto chaos = render_ifs_histogram(s, q);
    ASSERT_TRUE(chaos.ok()) << chaos.error();
    EXPECT_EQ(chaos->hist.points(), 200000u);
    q.algorithm = ImageAlgorithm::Level;
    q.level = 5;
    auto level = render_ifs_histogram(s, q);
    ASSERT_TRUE(level.ok()) << level.error();
    EXPECT_EQ(level->pieces, 243u);             // 3^5
    q.algorithm = ImageAlgorithm::Adaptive;
    auto adaptive = render_ifs_histogram(s, q);
    ASSERT_TRUE(adaptive.ok()) << adaptive.error();
    EXPECT_GT(adaptive->adaptive.stats.pieces, 243u);
    EXPECT_EQ(adaptive->adaptive.pixels, 1.0);
    // the chaos game and the adaptive pieces agree on what is covered
    const double iou_ca = iou(mask_from_histogram(chaos->hist), mask_from_histogram(adaptive->hist));
    EXPECT_GT(iou_ca, 0.85);
}

TEST(RenderIfsHistogram, GivenViewIsKeptAndBadRequestsFail) {
    const Ifs s = library("classic.ifs", "sierpinski");
    ImageRequest q;
    q.width = 64;
    q.height = 32;
    q.view = Bounds2{0, 2, 0, 1};
    q.points = 10000;
    auto r = render_ifs_histogram(s, q);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->hist.view.xmax, 2.0);
    EXPECT_EQ(r->hist.width, 64);
    q.width = 0;
    EXPECT_EQ(render_ifs_histogram(s, q).code(), Errc::Range);
    q.width = 64;
    q.view = Bounds2{1, 0, 0, 1};
    EXPECT_FALSE(render_ifs_histogram(s, q).ok());
    const Ifs tet = [] {
        auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic3d.ifs");
        return find_entry(f.value(), "tetrahedron").value();
    }();
    ImageRequest a;
    a.algorithm = ImageAlgorithm::Adaptive;
    EXPECT_FALSE(render_ifs_histogram(tet, a).ok());   // adaptive is 2D only
}

TEST(RenderIfsHistogram, UnboundedOrOutOfRangeIfsFailWithTheirCodeForEveryAlgorithm) {
    Ifs huge;   // `huge { 1e300 0 0 1e300 0 0 .5  .5 0 0 .5 .5 0 .5 }`: used to restart for ever while framing
    huge.maps = {IfsMap::from_2d(1e300, 0, 0, 1e300, 0, 0, .5), IfsMap::from_2d(.5, 0, 0, .5, .5, 0, .5)};
    Ifs far;    // a 1e300 translation: beyond the single-precision engine
    far.maps = {IfsMap::from_2d(.5, 0, 0, .5, 1e300, 0, .5), IfsMap::from_2d(.5, 0, 0, .5, 0, 0, .5)};
    for (ImageAlgorithm alg : {ImageAlgorithm::Chaos, ImageAlgorithm::Level, ImageAlgorithm::Adaptive}) {
        ImageRequest q;
        q.width = q.height = 32;
        q.points = 10000;
        q.level = 3;
        q.algorithm = alg;
        auto h = render_ifs_histogram(huge, q);
        ASSERT_FALSE(h.ok());
        EXPECT_EQ(h.code(), Errc::Degenerate);
        EXPECT_NE(h.error().find("no bounded attractor"), std::string::npos) << h.error();
        auto f = render_ifs_histogram(far, q);
        ASSERT_FALSE(f.ok());
        EXPECT_EQ(f.code(), Errc::Range);
        EXPECT_NE(f.error().find("map 1: number 5 (e) = 1e300 is too large"), std::string::npos) << f.error();
    }
}
}  // namespace t_ifs_view_test
