// raster_test.cpp — convex hull, convex fill and the shaded 3D picture (raster.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chaos.hpp"
#include "ifs_file.hpp"
#include "ifs_test_util.hpp"
#include "raster.hpp"

namespace t_raster_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs library3d(const std::string& name) { return test::library_entry("classic3d.ifs", name); }
size_t filled(const RgbCanvas& c) {
    size_t n = 0;
    for (size_t i = 0; i < c.rgb.size(); i += 3) n += (c.rgb[i] | c.rgb[i + 1] | c.rgb[i + 2]) != 0;
    return n;
}
}  // namespace

TEST(ConvexHull, DropsInteriorAndCollinearPointsCounterClockwise) {
    const Polygon h = convex_hull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}});
    ASSERT_EQ(h.size(), 4u);
    double area2 = 0;   // shoelace: positive = counter-clockwise
    for (size_t i = 0; i < h.size(); ++i) area2 += h[i].x * h[(i + 1) % h.size()].y - h[(i + 1) % h.size()].x * h[i].y;
    EXPECT_DOUBLE_EQ(area2, 8.0);
    EXPECT_EQ(convex_hull({{1, 1}, {0, 0}}).size(), 2u);   // fewer than 3: sorted, kept
}

TEST(FillConvex, PixelCentreRuleFillsExactlyTheCoveredCentres) {
    RgbCanvas c(8, 8, Bounds2{0, 8, 0, 8});
    fill_convex(c, {{2, 2}, {6, 2}, {6, 5}, {2, 5}}, Rgb8{10, 20, 30});
    EXPECT_EQ(filled(c), 12u);                  // columns 2..5 × rows 2..4
    EXPECT_EQ(c.rgb[(3 * 8 + 4) * 3 + 1], 20);  // inside
    EXPECT_EQ(c.rgb[(5 * 8 + 4) * 3 + 1], 0);   // row 5's centre (5.5) is outside
}

TEST(FillConvex, HugeAndNonFiniteCoordinatesNeverCrash) {
    RgbCanvas c(16, 16, Bounds2{0, 16, 0, 16});
    fill_convex(c, {{-1e300, -1e300}, {1e300, -1e300}, {1e300, 1e300}, {-1e300, 1e300}}, Rgb8{1, 1, 1});
    EXPECT_EQ(filled(c), 256u);                 // covers the whole canvas, clipped
    RgbCanvas d(16, 16, Bounds2{0, 16, 0, 16});
    fill_convex(d, {{0, 0}, {NAN, 3}, {5, 5}}, Rgb8{1, 1, 1});
    EXPECT_EQ(filled(d), 0u);
}

TEST(RenderShaded, PointsAndBoxesCoverTheTetrahedronAndAgree) {
    const Ifs tet = library3d("tetrahedron");
    ShadedOptions o;
    o.size = 96;
    o.points = 300000;
    o.projection = oblique_projection(30, 20);
    auto pts = render3d_shaded(tet, o);
    ASSERT_TRUE(pts.ok()) << pts.error();
    EXPECT_EQ(pts->rgba.size(), size_t(96 * 96 * 4));
    EXPECT_GT(pts->covered, 96u * 96u / 10);    // a visible picture
    EXPECT_LT(pts->covered, 96u * 96u * 9 / 10);  // not a filled square
    o.level = 3;
    auto boxes = render3d_shaded(tet, o);
    ASSERT_TRUE(boxes.ok()) << boxes.error();
    EXPECT_GT(boxes->covered, pts->covered / 2);  // boxes contain the attractor: about as much ink or more
    // same seed, same picture
    auto again = render3d_shaded(tet, o);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->rgba, boxes->rgba);
}

TEST(RenderShaded, ErrorsAreResultsNotCrashes) {
    const Ifs tet = library3d("tetrahedron");
    ShadedOptions o;
    o.size = 0;
    auto bad_size = render3d_shaded(tet, o);
    ASSERT_FALSE(bad_size.ok());
    EXPECT_EQ(bad_size.code(), Errc::Range);
    o.size = 32;
    o.level = 40;                               // 4^40 pieces: over the cap
    auto too_deep = render3d_shaded(tet, o);
    ASSERT_FALSE(too_deep.ok());
    EXPECT_EQ(too_deep.code(), Errc::Budget);
}

TEST(RenderShaded, AHuge3DMapIsRefusedForPointsAndBoxes) {
    Ifs f;   // a 3D IFS with one map stretching by 1e300: its framing used to restart for ever
    f.dim = 3;
    f.maps = {IfsMap::from_3d({1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300, 0, 0, 0}, .5),
              IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, .5, 0, 0}, .5)};
    ShadedOptions o;
    o.size = 32;
    o.points = 10000;
    auto pts = render3d_shaded(f, o);
    ASSERT_FALSE(pts.ok());
    EXPECT_EQ(pts.code(), Errc::Degenerate);
    o.level = 2;
    auto boxes = render3d_shaded(f, o);
    ASSERT_FALSE(boxes.ok());
    EXPECT_EQ(boxes.code(), Errc::Degenerate);
    EXPECT_NE(boxes.error().find("map 1 stretches by 1e300"), std::string::npos) << boxes.error();
}
}  // namespace t_raster_test
