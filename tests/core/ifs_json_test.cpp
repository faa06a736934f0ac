// ifs_json_test.cpp — the JSON the CLI prints and the page parses (ifs_json.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ifs_file.hpp"
#include "ifs_json.hpp"

namespace t_ifs_json_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using nlohmann::json;

TEST(IfsJson, InfoOfTheSierpinskiTriangle) {
    auto f = read_ifs("s { .5 0 0 .5 0 0 1\n .5 0 0 .5 .5 0 1\n .5 0 0 .5 .25 .5 1 }");
    ASSERT_TRUE(f.ok());
    const json j = json::parse(json_text(ifs_info_json(f->entries[0])));
    EXPECT_TRUE(j["ok"].get<bool>());
    EXPECT_EQ(j["name"], "s");
    EXPECT_EQ(j["maps"].size(), 3u);
    EXPECT_EQ(j["maps"][1], json({0.5, 0, 0, 0.5, 0.5, 0}));
    EXPECT_NEAR(j["fractal_dimension"].get<double>(), std::log(3.0) / std::log(2.0), 1e-9);
    EXPECT_NEAR(j["probabilities"][0].get<double>(), 1.0 / 3, 1e-15);
    EXPECT_DOUBLE_EQ(j["det"][2].get<double>(), 0.25);
    EXPECT_TRUE(j["warnings"].empty());
    EXPECT_EQ(j["error"], "");
}

TEST(IfsJson, ErrorsWarningsAndNonFiniteNumbersAreNeverNaN) {
    Ifs ifs;
    ifs.name = "bad";
    ifs.maps = {IfsMap::from_2d(NAN, 0, 0, 0.5, 0, 0, 1), IfsMap::from_2d(1.5, 0, 0, 1.5, 0, 0, -1)};
    const std::string text = json_text(ifs_info_json(ifs));
    EXPECT_EQ(text.find("NaN"), std::string::npos) << text;
    const json j = json::parse(text);
    EXPECT_FALSE(j["ok"].get<bool>());
    EXPECT_TRUE(j["maps"][0][0].is_null());
    EXPECT_EQ(j["error"], j["errors"][0]);
    // typed rows (no reader): validation's negative-probability warning is shown
    ifs.maps[0].m[0] = 0.5;
    const json k = ifs_info_json(ifs);
    ASSERT_TRUE(k["ok"].get<bool>()) << k.dump();
    bool negative = false;
    for (const auto& w : k["warnings"]) negative |= w.get<std::string>().find("negative probability") != std::string::npos;
    EXPECT_TRUE(negative) << k.dump();
    EXPECT_EQ(k["non_contractive"], json({1}));
    EXPECT_DOUBLE_EQ(k["non_contractive_factors"][0].get<double>(), 1.5);
}

TEST(IfsJson, ReadNegativeProbabilityIsReportedOnce) {
    auto f = read_ifs("n { .5 0 0 .5 0 0 -0.25\n .5 0 0 .5 1 0 1 }");
    ASSERT_TRUE(f.ok());
    const Ifs& e = f->entries[0];
    EXPECT_EQ(reported_warnings(e, validate(e)).size(), 1u);
    const json j = ifs_info_json(e);
    ASSERT_EQ(j["warnings"].size(), 1u);
    EXPECT_EQ(j["warnings"][0], "map 1: negative probability -0.25 treated as 0");
}

TEST(IfsJson, ReadOutcomeRowsAndTheFailureShape) {
    const json ok = ifs_read_json(read_ifs_detailed("a { 1 2 3 4 5 6 7 }\nb(3D) { 1 2 3 4 5 6 7 8 9 10 11 12 13 }"));
    ASSERT_TRUE(ok["ok"].get<bool>());
    EXPECT_EQ(ok["entries"][0]["rows"], json({1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(ok["entries"][1]["dim"], 3);
    EXPECT_EQ(ok["entries"][1]["rows"].size(), 13u);
    const json bad = ifs_read_json(read_ifs_detailed("a { 1 2 x }"));
    EXPECT_FALSE(bad["ok"].get<bool>());
    EXPECT_EQ(bad["code"], "syntax");
    EXPECT_EQ(bad["line"], 1);
    EXPECT_EQ(bad["column"], 9);
    EXPECT_EQ(bad["entry"], "a");
    EXPECT_FALSE(bad["error"].get<std::string>().empty());
    const json budget = failure_json(Error{Errc::Budget, "too many", -1});
    EXPECT_EQ(budget["code"], "budget");
}

TEST(IfsJson, InvalidUtf8InANameIsReplacedNotThrown) {
    Ifs ifs;
    ifs.name = std::string("caf\xe9");   // Latin-1 bytes from an old .ifs file
    ifs.maps = {IfsMap::from_2d(0.5, 0, 0, 0.5, 0, 0, 1)};
    std::string text;
    EXPECT_NO_THROW(text = json_text(ifs_info_json(ifs)));
    EXPECT_TRUE(json::accept(text)) << text;
}

TEST(IfsJson, ViewAdaptiveMeshAndCamera) {
    EXPECT_EQ(bounds_json(Bounds2{0, 1, 2, 3}), json({{"xmin", 0.0}, {"xmax", 1.0}, {"ymin", 2.0}, {"ymax", 3.0}}));
    AdaptiveFit fit;
    fit.stats.pieces = 10;
    fit.stats.min_level = 2;
    fit.stats.max_level = 5;
    fit.pixels = 4;
    const json a = adaptive_json(fit, 100);
    EXPECT_EQ(a["pixels"], 4.0);
    EXPECT_EQ(a["max_level"], 5);
    EXPECT_EQ(a["cap"], 100);
    CubeMesh m;
    m.pieces = 3;
    m.indices.resize(36);
    const json c = cube_mesh_json(m, -1, CubeMesh{}, 1.5);
    EXPECT_EQ(c["triangles"], 12);
    EXPECT_EQ(c["coarse_level"], -1);
    OrbitCamera cam;
    cam.set_angles(0.5, 0.25);
    const json k = camera_json(cam);
    EXPECT_DOUBLE_EQ(k["yaw"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(k["pitch"].get<double>(), 0.25);
}

TEST(IfsJson, LimitsTravelWithEveryParsedFile) {
    const json ok = ifs_read_json(read_ifs_detailed("a { .5 0 0 .5 0 0 1 }"));
    ASSERT_TRUE(ok["ok"].get<bool>());
    EXPECT_EQ(ok["limits"], ifs_limits_json());
    EXPECT_EQ(ok["limits"]["max_file_bytes"], 4194304);
    EXPECT_EQ(ok["limits"]["max_entries"], 10000);
    EXPECT_EQ(ok["limits"]["max_maps"], 255);
    EXPECT_EQ(ok["limits"]["max_translation"], 1e12);
    std::string rows;
    for (int i = 0; i < 256; ++i) rows += ".5 0 0 .5 0 0 1\n";
    const json over = ifs_read_json(read_ifs_detailed("m {\n" + rows + "}"));
    EXPECT_FALSE(over["ok"].get<bool>());
    EXPECT_EQ(over["code"], "budget");                   // a limit, not a syntax error
    EXPECT_EQ(over["line"], 257);
    EXPECT_EQ(over["limits"]["max_maps"], 255);
}

TEST(IfsJson, RowsBeyondTheMapLimitAndUnboundedIfsCarryTheirCodes) {
    std::vector<double> rows;
    for (int i = 0; i < 10000; ++i) rows.insert(rows.end(), {.5, 0, 0, .5, double(i), 0, 1});   // the page's 10,000 maps
    auto many = ifs_from_rows(rows, 2, "given");
    ASSERT_FALSE(many.ok());
    EXPECT_EQ(many.code(), Errc::Budget);
    EXPECT_NE(many.error().find("10000 maps, more than the lab's limit of 255"), std::string::npos) << many.error();
    rows.resize(255 * 7);
    EXPECT_TRUE(ifs_from_rows(rows, 2, "given").ok());
    auto huge = ifs_from_rows({1e300, 0, 0, 1e300, 0, 0, .5, .5, 0, 0, .5, .5, 0, .5}, 2, "given");
    ASSERT_TRUE(huge.ok());
    const json info = ifs_info_json(huge.value());
    EXPECT_FALSE(info["ok"].get<bool>());
    EXPECT_EQ(info["code"], "degenerate");
    EXPECT_NE(info["error"].get<std::string>().find("map 1 stretches by 1e300"), std::string::npos) << info.dump();
    EXPECT_FALSE(ifs_info_json(ifs_from_rows({.5, 0, 0, .5, 0, 0, 1}, 2, "given").value()).contains("code"));
    const json pts = chaos_points_json(huge.value(), 1, 100, 20);
    EXPECT_FALSE(pts["ok"].get<bool>());
    EXPECT_EQ(pts["code"], "degenerate");
}
}  // namespace t_ifs_json_test
