// vanishing_figure_test.cpp — the #fig=vanishing numbers: the projected lines of each family meet at the
// reported vanishing point (random camera turns, fixed seed), the three presets have one, two and three finite
// vanishing points with the others at infinity, the horizon passes through the vanishing point of every
// horizontal family, no NaN/Infinity and no -0 for directions parallel to the image plane, and bad angles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viewing/vanishing.hpp"
#include "viewing/vanishing_figure.hpp"
#include "viewing_test_util.hpp"

namespace t_vanishing_figure_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;
using nlohmann::json;

namespace {
Vec2 pt(const json& a, int i = 0) { return Vec2(a[i].get<double>(), a[i + 1].get<double>()); }
// The distance of q from the infinite line through a and b.
double line_distance(Vec2 a, Vec2 b, Vec2 q) {
    const Vec2 d = b - a;
    return std::fabs(d.x * (q.y - a.y) - d.y * (q.x - a.x)) / glm::length(d);
}
const json& family(const json& j, const std::string& key) {
    for (const json& f : j["families"])
        if (f["key"] == key) return f;
    ADD_FAILURE() << "no family " << key;
    return j["families"][0];
}
std::pair<double, double> random_turn(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> yaw(-180, 180), pitch(-60, 60);
    return {yaw(rng), pitch(rng)};
}
}  // namespace

TEST(VanishingFigure, ProjectedLinesOfAFamilyMeetAtItsVanishingPoint) {
    std::mt19937_64 rng(2026);
    int checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const auto [yaw, pitch] = random_turn(rng);
        const json j = vanishing_figure(yaw, pitch);
        ASSERT_FALSE(j.contains("error")) << j;
        for (const json& f : j["families"]) {
            const json& v = f["vanishing"];
            if (v["at_infinity"].get<bool>()) continue;
            const Vec2 vp = pt(v["picture"]);
            int lines = 0;
            for (const json& s : f["segments"]) {
                const Vec2 a = pt(s, 0), b = pt(s, 2);
                if (glm::length(b - a) < 0.05) continue;   // too short to fix a direction
                EXPECT_LT(line_distance(a, b, vp), 1e-7 * (1 + glm::length(vp)))
                    << f["key"] << " yaw " << yaw << " pitch " << pitch;
                ++lines;
            }
            // each ray runs from a segment's end to the vanishing point (when it lies within the clipped picture)
            if (std::fabs(vp.x) < kVanishingPictureClip && std::fabs(vp.y) < kVanishingPictureClip) {
                for (const json& r : f["rays"]) EXPECT_LT(glm::length(pt(r, 2) - vp), 1e-9) << f["key"];
            }
            checked += lines;
        }
    }
    EXPECT_GT(checked, 300);   // many lines, of every family
}

TEST(VanishingFigure, PresetsHaveOneTwoAndThreeFiniteVanishingPoints) {
    const std::pair<const char*, int> want[3] = {{"one", 1}, {"two", 2}, {"three", 3}};
    ASSERT_EQ(vanishing_presets().size(), 3u);
    for (int i = 0; i < 3; ++i) {
        const VanishingPreset& p = vanishing_presets()[i];
        EXPECT_STREQ(p.name, want[i].first);
        const json j = vanishing_figure(p.yaw, p.pitch);
        EXPECT_EQ(j["finite_count"], want[i].second) << p.name;
        EXPECT_EQ(j["preset"], p.name);
        int finite = 0;
        for (const json& f : j["families"]) finite += f["vanishing"]["at_infinity"].get<bool>() ? 0 : 1;
        EXPECT_EQ(finite, want[i].second);
        expect_clean(j);
    }
    // one-point: the road's lines meet in the middle of the picture; across and vertical are at infinity
    const json one = vanishing_figure(0, 0);
    const json& z = family(one, "z");
    EXPECT_FALSE(z["vanishing"]["at_infinity"].get<bool>());
    EXPECT_LT(glm::length(pt(z["vanishing"]["picture"])), 1e-12);
    EXPECT_TRUE(z["vanishing"]["in_frame"].get<bool>());
    for (const char* k : {"x", "y"}) {
        const json& v = family(one, k)["vanishing"];
        EXPECT_TRUE(v["at_infinity"].get<bool>()) << k;
        EXPECT_TRUE(v["picture"].is_null()) << k;
        EXPECT_TRUE(family(one, k)["rays"].empty()) << k;
        EXPECT_NEAR(glm::length(pt(v["picture_direction"])), 1, 1e-12) << k;
    }
    EXPECT_NE(one["count_text"].get<std::string>().find("One finite vanishing point"), std::string::npos) << one["count_text"];
    EXPECT_NE(one["count_text"].get<std::string>().find("at infinity"), std::string::npos);
    // the cross lines' images are horizontal, the verticals' vertical (they stay parallel)
    EXPECT_NEAR(std::fabs(pt(family(one, "x")["vanishing"]["picture_direction"]).x), 1, 1e-12);
    EXPECT_NEAR(std::fabs(pt(family(one, "y")["vanishing"]["picture_direction"]).y), 1, 1e-12);
    // two-point: the verticals alone at infinity; a camera that is no preset names none
    const json two = vanishing_figure(35, 0);
    EXPECT_TRUE(family(two, "y")["vanishing"]["at_infinity"].get<bool>());
    EXPECT_TRUE(vanishing_figure(12, 3)["preset"].is_null());
}

TEST(VanishingFigure, HorizonPassesThroughTheVanishingPointsOfHorizontalFamilies) {
    std::mt19937_64 rng(77);
    for (int trial = 0; trial < 60; ++trial) {
        const auto [yaw, pitch] = random_turn(rng);
        const json j = vanishing_figure(yaw, pitch);
        const json& h = j["horizon"];
        ASSERT_FALSE(h["at_infinity"].get<bool>());
        const double a = h["ndc"]["a"], b = h["ndc"]["b"], c = h["ndc"]["c"];
        int on = 0;
        for (const char* k : {"z", "x"}) {   // the horizontal families
            const json& v = family(j, k)["vanishing"];
            if (v["at_infinity"].get<bool>()) continue;
            const Vec2 q = pt(v["ndc"]);
            EXPECT_LT(std::fabs(a * q.x + b * q.y + c), 1e-9 * (1 + glm::length(q))) << k << " yaw " << yaw;
            // and in picture coordinates it lies on the drawn horizon segment's line
            if (!h["segment"].is_null()) {
                EXPECT_LT(line_distance(pt(h["segment"], 0), pt(h["segment"], 2), pt(v["picture"])), 1e-7 * (1 + glm::length(q)));
            }
            ++on;
        }
        EXPECT_GE(on, 1);   // a level ground: at most one of two perpendicular horizontal families is at infinity
        // the vertical family is never on it (pitch != 0 puts it above or below)
        const json& vy = family(j, "y")["vanishing"];
        if (!vy["at_infinity"].get<bool>()) {
            const Vec2 q = pt(vy["ndc"]);
            EXPECT_GT(std::fabs(a * q.x + b * q.y + c), 1e-3);
        }
    }
    // a level camera: the horizon is y = 0 through the middle, in the frame
    const json lvl = vanishing_figure(20, 0)["horizon"];
    EXPECT_NEAR(std::fabs(lvl["ndc"]["b"].get<double>()), 1, 1e-12);
    EXPECT_NEAR(lvl["ndc"]["c"].get<double>(), 0, 1e-12);
    EXPECT_TRUE(lvl["in_frame"].get<bool>());
    // tilted up by 45°: tan 45 / tan 30 = 1.73 below the middle, out of the frame
    const json up = vanishing_figure(0, 45)["horizon"];
    EXPECT_NEAR(-up["ndc"]["c"].get<double>() / up["ndc"]["b"].get<double>(), -1 / std::tan(kVanishingFovy * M_PI / 360), 1e-9);
    EXPECT_FALSE(up["in_frame"].get<bool>());
}

TEST(VanishingFigure, NoNanForDirectionsParallelToTheImagePlane) {
    // yaw 90, -90, 180: the road's lines are parallel to the image plane; pitch 0: the verticals are
    for (double yaw : {0.0, 90.0, -90.0, 180.0, -180.0, 45.0})
        for (double pitch : {0.0, 60.0, -60.0}) {
            const json j = vanishing_figure(yaw, pitch);
            ASSERT_FALSE(j.contains("error"));
            expect_clean(j);
            const std::string s = j.dump();
            EXPECT_EQ(s.find("null,null"), std::string::npos);
            for (const json& f : j["families"]) {
                const json& v = f["vanishing"];
                EXPECT_NE(v["picture"].is_null(), v["picture_direction"].is_null()) << f["key"];   // exactly one
                for (const json& s2 : f["segments"])
                    for (const json& x : s2) EXPECT_LE(std::fabs(x.get<double>()), kVanishingPictureClip + 1e-9);
            }
            if (pitch == 0) {
                EXPECT_TRUE(family(j, "y")["vanishing"]["at_infinity"].get<bool>());
            }
        }
    const json side = vanishing_figure(90, 0);
    EXPECT_TRUE(family(side, "z")["vanishing"]["at_infinity"].get<bool>());
    EXPECT_FALSE(family(side, "x")["vanishing"]["at_infinity"].get<bool>());
    EXPECT_EQ(side["finite_count"], 1);
    // the road starts behind the eye (z = 4): its edges are clipped at the near plane, still drawn, finite
    const json ahead = vanishing_figure(0, 0);
    const json& z = family(ahead, "z");
    EXPECT_GE(z["segments"].size(), 2u);
    std::mt19937_64 rng(5);
    for (int t = 0; t < 100; ++t) {
        const auto [yaw, pitch] = random_turn(rng);
        expect_clean(vanishing_figure(yaw, pitch));
    }
}

TEST(VanishingFigure, BadAnglesAreNamed) {
    const struct { double yaw, pitch; const char* field; } bad[] = {
        {181, 0, "yaw"}, {-180.5, 0, "yaw"}, {NAN, 0, "yaw"}, {INFINITY, 0, "yaw"},
        {0, 61, "pitch"}, {0, -90, "pitch"}, {0, NAN, "pitch"}, {0, -INFINITY, "pitch"}};
    for (const auto& b : bad) {
        const json j = vanishing_figure(b.yaw, b.pitch);
        ASSERT_TRUE(j.contains("error")) << b.yaw << " " << b.pitch;
        EXPECT_EQ(j["field"], b.field);
        EXPECT_FALSE(j.dump().find("NaN") != std::string::npos || j.dump().find("nan") != std::string::npos);
    }
    EXPECT_FALSE(vanishing_figure(180, 60).contains("error"));
    EXPECT_FALSE(vanishing_figure(-180, -60).contains("error"));
}
}  // namespace t_vanishing_figure_test
