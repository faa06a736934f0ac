// viewing_report_test.cpp — the JSON shapes of viewing_report.hpp: a pipeline trace (each stage, the divide,
// NDC, pixels, notes) in front of, on the plane of and behind the eye; a ray and a hit or "no hit"; a
// vanishing point finite and at infinity; a horizon; depth; never NaN or infinity, never -0.
#include <gtest/gtest.h>

#include <cmath>

#include "viewing/viewing_report.hpp"
#include "viewing_test_util.hpp"

namespace t_viewing_report_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;
using nlohmann::json;

namespace {


Pipeline scene() {
    Pipeline pl;
    pl.view = *look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    pl.projection = *perspective(90, 2, 1, 10);
    pl.viewport = *make_viewport(0, 0, 800, 400);
    return pl;
}

}  // namespace

TEST(ViewingReport, ATraceInFrontHasEveryStageNdcAndPixels) {
    const json j = trace_json(*trace_point(scene(), {2, 1, 0, 1}));
    ASSERT_EQ(j["stages"].size(), 4u);
    EXPECT_EQ(j["stages"][0]["name"], "object");
    EXPECT_EQ(j["stages"][3]["name"], "clip");
    EXPECT_EQ(j["stages"][2]["vector"], json::array({2, 1, -5, 1}));
    EXPECT_EQ(j["divide"]["side"], "front");
    EXPECT_NEAR(j["divide"]["w"].get<double>(), 5, 1e-15);
    EXPECT_TRUE(j["divide"]["inside"].get<bool>());
    EXPECT_TRUE(j["divide"]["direction"].is_null());
    EXPECT_NEAR(j["ndc"][0].get<double>(), 0.2, 1e-15);
    EXPECT_NEAR(j["window"][0].get<double>(), 480, 1e-12);
    EXPECT_TRUE(j["notes"].empty());
    expect_clean(j);
}

TEST(ViewingReport, OnTheEyePlaneAndBehindTheEye) {
    const json e = trace_json(*trace_point(scene(), {0, 3, 5, 1}));
    EXPECT_EQ(e["divide"]["side"], "eye_plane");
    EXPECT_TRUE(e["ndc"].is_null());
    EXPECT_TRUE(e["window"].is_null());
    EXPECT_EQ(e["divide"]["direction"][0], 0.0);   // the clip xyz: in the picture, straight up (x 0, y 3)
    EXPECT_EQ(e["divide"]["direction"][1], 3.0);
    EXPECT_EQ(e["notes"].size(), 1u);
    expect_clean(e);
    const json b = trace_json(*trace_point(scene(), {0, 0, 8, 1}));
    EXPECT_EQ(b["divide"]["side"], "behind");
    EXPECT_FALSE(b["ndc"].is_null());
    EXPECT_TRUE(b["window"].is_null());
    EXPECT_EQ(b["notes"].size(), 1u);
    expect_clean(b);
}

TEST(ViewingReport, RaysHitsVanishingPointsHorizonsDepth) {
    const Ray r{{0, 0, 0}, {0, 0, -1}};
    EXPECT_EQ(ray_json(r)["direction"], json::array({0, 0, -1}));
    Scene s;
    s.boxes = {{{-1, -1, -4}, {1, 1, -2}}};
    const json h = hit_json(*pick(r, s));
    EXPECT_EQ(h["hit"], true);
    EXPECT_EQ(h["shape"], "box");
    EXPECT_EQ(h["index"], 0);
    EXPECT_EQ(h["t"], 2.0);
    EXPECT_EQ(hit_json(std::nullopt), json({{"hit", false}}));
    const Mat4 pv = *perspective(90, 1, 1, 10);
    const json v = vanishing_json(*vanishing_point({0, 0, -1}, pv, *make_viewport(0, 0, 100, 100)));
    EXPECT_EQ(v["at_infinity"], false);
    EXPECT_EQ(v["pixel"], json::array({50, 50}));
    EXPECT_TRUE(v["ndc_direction"].is_null());
    const json vi = vanishing_json(*vanishing_point({1, 0, 0}, pv));
    EXPECT_EQ(vi["at_infinity"], true);
    EXPECT_TRUE(vi["ndc"].is_null());
    EXPECT_EQ(vi["ndc_direction"], json::array({1, 0}));
    expect_clean(v);
    expect_clean(vi);
    const json hz = horizon_json(*horizon({0, 1, 0}, pv));
    EXPECT_EQ(hz["at_infinity"], false);
    EXPECT_TRUE(hz["ndc"].contains("a") && hz["ndc"].contains("point"));
    expect_clean(hz);
    EXPECT_TRUE(horizon_json(*horizon({0, 0, 1}, pv))["ndc"].is_null());
    auto d = depth_json(-1, 1, 10);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ((*d)["z_ndc"], -1.0);
    EXPECT_EQ((*d)["window_depth"], 0.0);
    EXPECT_GT((*d)["eye_step_24bit"].get<double>(), 0);
    EXPECT_EQ(depth_json(0, 1, 10).code(), Errc::Invalid);
    EXPECT_EQ(viewport_json(*make_viewport(0, 0, 10, 20))["y_axis"], "up");
}
}  // namespace t_viewing_report_test
