// tonemap_test.cpp — log-density with gamma and brightness, colour by map, ink on paper, and a golden
// statistic of a real render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ifs_file.hpp"
#include "tonemap.hpp"

namespace t_tonemap_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Histogram tiny() {
    Histogram h = Histogram::make(4, 1, Bounds2{0, 4, 0, 1}, 2);
    h.counts = {0, 1, 10, 1000};
    h.map_counts = {0, 1, 10, 0, /* plane 2 */ 0, 0, 0, 1000};
    return h;
}
const uint8_t* px(const std::vector<uint8_t>& img, int i) { return &img[size_t(i) * 4]; }
}  // namespace

TEST(Tonemap, DensityIsMonotoneAndTheMaxIsFullColour) {
    ToneOptions o;
    o.mode = ToneMode::Density;
    auto img = tonemap(tiny(), o);
    ASSERT_EQ(img.size(), 16u);
    EXPECT_EQ(px(img, 0)[0], 0);  // background
    EXPECT_LT(px(img, 1)[0], px(img, 2)[0]);
    EXPECT_LT(px(img, 2)[0], px(img, 3)[0]);
    EXPECT_EQ(px(img, 3)[0], 255);
    EXPECT_EQ(px(img, 3)[3], 255);
    // v = (log(1+c)/log(1+max))^(1/gamma)
    const double v = std::pow(std::log(11.0) / std::log(1001.0), 1 / 2.2);
    EXPECT_NEAR(px(img, 2)[0], 255 * v, 1.0);
}

TEST(Tonemap, GammaAndBrightness) {
    ToneOptions lo, hi;
    lo.mode = hi.mode = ToneMode::Density;
    lo.gamma = 1.0;
    hi.gamma = 4.0;
    EXPECT_LT(tonemap(tiny(), lo)[4], tonemap(tiny(), hi)[4]) << "a larger gamma lifts faint pixels";
    ToneOptions dim = lo;
    dim.brightness = 0.5;
    EXPECT_NEAR(tonemap(tiny(), dim)[12], 128, 1);
    ToneOptions bad = lo;
    bad.gamma = NAN;
    bad.brightness = -INFINITY;
    ToneOptions def;
    def.mode = ToneMode::Density;
    EXPECT_EQ(tonemap(tiny(), bad), tonemap(tiny(), def)) << "bad options fall back to the defaults";
    for (float f : log_density(tiny(), NAN, NAN)) EXPECT_TRUE(std::isfinite(f));
}

TEST(Tonemap, ColourByMapUsesThePalette) {
    ToneOptions o;
    o.mode = ToneMode::ColorByMap;
    o.palette = {{255, 0, 0}, {0, 0, 255}};
    o.gamma = 1e9;  // v = 1 for every covered pixel
    auto img = tonemap(tiny(), o);
    EXPECT_EQ(px(img, 2)[0], 255);  // map 1 only: red
    EXPECT_EQ(px(img, 2)[2], 0);
    EXPECT_EQ(px(img, 3)[0], 0);  // map 2 only: blue
    EXPECT_EQ(px(img, 3)[2], 255);
    // without planes it falls back to density
    Histogram h = tiny();
    h.planes = 0;
    h.map_counts.clear();
    ToneOptions d = o;
    d.mode = ToneMode::Density;
    EXPECT_EQ(tonemap(h, o), tonemap(h, d));
    EXPECT_NE(map_colour(0), map_colour(1));
    EXPECT_EQ(map_palette(12).size(), 12u);
    EXPECT_NE(map_colour(9), map_colour(10));
}

TEST(Tonemap, InkOnPaper) {
    ToneOptions o;
    o.mode = ToneMode::Ink;
    auto img = tonemap(tiny(), o);
    EXPECT_EQ(px(img, 0)[0], 255);  // paper
    EXPECT_LT(px(img, 1)[0], 255 * (1 - 0.55) + 1);  // a single hit is clearly inked
    EXPECT_GT(px(img, 1)[0], px(img, 3)[0]);         // denser is darker
    EXPECT_EQ(px(img, 3)[0], 0);
}

TEST(Tonemap, EmptyHistogramIsPlainBackground) {
    Histogram h = Histogram::make(3, 3, Bounds2{});
    auto img = tonemap(h, ToneOptions{});
    for (size_t i = 0; i < img.size(); i += 4) EXPECT_EQ(img[i], 0);
    ToneOptions ink;
    ink.mode = ToneMode::Ink;
    for (uint8_t v : tonemap(h, ink)) EXPECT_EQ(v, 255);
}

TEST(Tonemap, GoldenFernStatistics) {
    // A golden statistic instead of a stored image: the fern, 128², 2M points, seed 1, density mode.
    // Tolerances: covered fraction of the frame 17%..24% (measured 20.3%: the fern's leaf area; a change of framing
    // or of the map choice moves it by more), the stem's plane holds ~1% of hits (±0.3%), and the
    // brightest pixel is on the main frond (map 2 dominates it).
    auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs");
    ASSERT_TRUE(f.ok());
    Ifs fern = find_entry(f.value(), "fern").value();
    auto b = attractor_bounds(fern);
    ASSERT_TRUE(b.ok());
    Histogram h = Histogram::make(128, 128, frame_view(b.value(), 128, 128), 4);
    auto e = ChaosEngine::create(fern, ChaosOptions{1});
    ASSERT_TRUE(e.ok());
    e.value().run(h, 2000000);
    const double covered = double(h.covered()) / (128.0 * 128.0);
    EXPECT_GT(covered, 0.17);
    EXPECT_LT(covered, 0.24);
    uint64_t stem = 0;
    for (size_t i = 0; i < h.counts.size(); ++i) stem += h.map_counts[i];
    EXPECT_NEAR(double(stem) / double(h.plotted), 0.01, 0.003);
    size_t best = 0;
    for (size_t i = 0; i < h.counts.size(); ++i)
        if (h.counts[i] > h.counts[best]) best = i;
    EXPECT_GT(h.map_counts[h.counts.size() + best], h.counts[best] / 2);
    auto img = tonemap(h, ToneOptions{});
    int lit = 0;
    for (size_t i = 0; i < img.size(); i += 4) lit += (img[i] | img[i + 1] | img[i + 2]) != 0;
    EXPECT_EQ(size_t(lit), h.covered()) << "every covered pixel is visible, no other";
}

// ---- fast_tonemap: the live preview's tone mapping against tonemap() ------------------------------------
namespace {
int worst_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    if (a.size() != b.size()) return 256;
    int worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
}
}  // namespace

TEST(FastTonemap, MatchesTonemapWithinOneOnARealRenderInEveryMode) {
    auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs");
    ASSERT_TRUE(f.ok()) << f.error();
    auto fern = find_entry(f.value(), "fern");
    ASSERT_TRUE(fern.ok());
    auto e = ChaosEngine::create(fern.value(), {});
    ASSERT_TRUE(e.ok()) << e.error();
    Histogram h = Histogram::make(160, 120, Bounds2{-2.5, 3, 0, 10}, 4);
    e.value().run(h, 400000);
    ASSERT_GT(h.max_count(), 50u);   // a real spread of counts, not all ones
    std::vector<float> lut;
    for (ToneMode m : {ToneMode::Density, ToneMode::ColorByMap, ToneMode::Ink})
        for (double gamma : {1.0, 2.2, 4.0}) {
            ToneOptions o;
            o.mode = m;
            o.gamma = gamma;
            o.brightness = 1.3;
            std::vector<uint8_t> fast;
            fast_tonemap(h, o, fast, lut);
            const auto ref = tonemap(h, o);
            EXPECT_LE(worst_difference(fast, ref), 1) << tone_mode_name(m) << " gamma " << gamma;
            EXPECT_NE(fast, std::vector<uint8_t>(fast.size(), 255)) << "not blank";
        }
}

TEST(FastTonemap, CountsBeyondTheLookupTableAndBadOptionsStayInRange) {
    Histogram h = Histogram::make(3, 1, Bounds2{0, 3, 0, 1});
    h.counts = {0, 70000, 1u << 24};   // above the 65,536-entry table: computed directly
    ToneOptions o;
    o.mode = ToneMode::Density;
    o.gamma = std::nan("");          // clamped to the default, never NaN
    o.brightness = -1;
    std::vector<uint8_t> fast;
    std::vector<float> lut;
    fast_tonemap(h, o, fast, lut);
    const auto ref = tonemap(h, o);
    ASSERT_EQ(fast.size(), 12u);
    EXPECT_LE(worst_difference(fast, ref), 1);
    EXPECT_EQ(fast[8], 255);         // the largest count is full colour
    EXPECT_LT(fast[4], fast[8]);
    EXPECT_EQ(fast[0], 0);           // background
}

TEST(FastTonemap, EmptyHistogramIsBackgroundOnly) {
    Histogram h = Histogram::make(4, 4, Bounds2{0, 1, 0, 1});
    ToneOptions o;
    o.mode = ToneMode::Ink;
    std::vector<uint8_t> fast;
    std::vector<float> lut;
    fast_tonemap(h, o, fast, lut);
    EXPECT_EQ(fast, tonemap(h, o));
    EXPECT_EQ(fast, std::vector<uint8_t>(64, 255));   // paper white, alpha 255
}
}  // namespace t_tonemap_test
