// ifs_cli_test.cpp — the native tool's IFS subcommands run as a process: render (PNG, y up, seeds,
// deterministic levels, adaptive pieces, 3D, bad input), ifs-info (JSON shape, real files), bench, points.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "cli_util.hpp"

namespace t_ifs_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using tl::test::run_cli;

namespace {
const std::string kLib = std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs";
const std::string kLib3 = std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic3d.ifs";
// Project-owned file with the quirks of real Fractint files (the real ones are checked by
// tests/shared_data/ where that data exists).
const std::string kQuirks = std::string(TL_SOURCE_DIR) + "/tests/data/quirks.ifs";

std::string tmp(const std::string& name) { return "/tmp/tl_ifs_cli_" + std::to_string(getpid()) + "_" + name; }
std::string write_tmp(const std::string& name, const std::string& text) {
    const std::string p = tmp(name);
    std::ofstream(p) << text;
    return p;
}
std::string slurp(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
struct Png { int w = 0, h = 0; std::vector<uint8_t> rgba; };
Png load_png(const std::string& path) {
    Png p;
    int n = 0;
    unsigned char* d = stbi_load(path.c_str(), &p.w, &p.h, &n, 4);
    if (d) {
        p.rgba.assign(d, d + size_t(p.w) * size_t(p.h) * 4);
        stbi_image_free(d);
    }
    return p;
}
bool lit(const Png& p, int x, int y) {
    const uint8_t* q = &p.rgba[(size_t(y) * size_t(p.w) + size_t(x)) * 4];
    return (q[0] | q[1] | q[2]) != 0;
}
// Inked pixels (red channel < 200) of two ink-on-paper renders of one size: both, either.
struct Overlap {
    size_t inter = 0, uni = 0;
    double iou() const { return uni ? double(inter) / double(uni) : 1.0; }
};
Overlap ink_overlap(const Png& a, const Png& b) {
    Overlap o;
    for (size_t i = 0; i < size_t(a.w) * size_t(a.h) && i * 4 < b.rgba.size(); ++i) {
        const bool ia = a.rgba[i * 4] < 200, ib = b.rgba[i * 4] < 200;
        o.inter += ia && ib;
        o.uni += ia || ib;
    }
    return o;
}
size_t lit_count(const Png& p) {
    size_t n = 0;
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) n += lit(p, x, y);
    return n;
}
}  // namespace

TEST(CliRender, FernWritesAValidPng) {
    const std::string out = tmp("fern.png");
    auto r = run_cli({"render", kLib, "--entry", "fern", "--out", out, "--size", "200", "--points", "500000"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string bytes = slurp(out);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    Png p = load_png(out);
    ASSERT_EQ(p.w, 200);
    ASSERT_EQ(p.h, 200);
    const size_t n = lit_count(p);
    EXPECT_GT(n, 200u * 200u / 20) << "the fern covers a good part of the frame";
    EXPECT_LT(n, 200u * 200u / 2);
    EXPECT_NE(r.out.find("pixels covered"), std::string::npos);
}

TEST(CliRender, YIsUpTopRowIsYmax) {
    // One map sending everything to (0.25, 0.9): with bounds 0..1 x 0..1 the dot is near the top left.
    const std::string f = write_tmp("dot.ifs", "dot { 0 0 0 0 0.25 0.9 1 }\n");
    const std::string out = tmp("dot.png");
    auto r = run_cli({"render", f, "--out", out, "--size", "100", "--bounds", "0,1,0,1", "--points", "1000"});
    ASSERT_EQ(r.code, 0) << r.err;
    Png p = load_png(out);
    ASSERT_EQ(p.w, 100);
    EXPECT_TRUE(lit(p, 25, 10)) << "x 0.25 -> column 25, y 0.9 -> row 10 from the top";
    EXPECT_EQ(lit_count(p), 1u);
}

TEST(CliRender, SameSeedSameImageOtherSeedDiffers) {
    const std::string a = tmp("s1.png"), b = tmp("s1b.png"), c = tmp("s2.png");
    for (auto [out, seed] : {std::pair{a, "1"}, std::pair{b, "1"}, std::pair{c, "2"}}) {
        auto r = run_cli({"render", kLib, "--entry", "maple", "--out", out, "--size", "96", "--points", "20000", "--seed", seed});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_EQ(slurp(a), slurp(b));
    EXPECT_NE(slurp(a), slurp(c));
}

TEST(CliRender, DeterministicLevelsAndAgreementWithChaos) {
    const std::string d = tmp("det.png"), c = tmp("chaos.png");
    auto r1 = run_cli({"render", kLib, "--entry", "sierpinski", "--out", d, "--size", "128", "--deterministic", "7",
                       "--bounds", "-0.05,1.05,-0.1,1", "--colour", "ink"});
    ASSERT_EQ(r1.code, 0) << r1.err;
    auto r2 = run_cli({"render", kLib, "--entry", "sierpinski", "--out", c, "--size", "128", "--bounds",
                       "-0.05,1.05,-0.1,1", "--colour", "ink"});
    ASSERT_EQ(r2.code, 0) << r2.err;
    Png a = load_png(d), b = load_png(c);
    ASSERT_EQ(a.w, 128);
    ASSERT_EQ(b.w, 128);
    const Overlap o = ink_overlap(a, b);
    ASSERT_GT(o.uni, 1000u);
    EXPECT_GE(o.iou(), 0.85);
    // the piece cap says what to do
    auto big = run_cli({"render", kLib, "--entry", "carpet", "--out", tmp("x.png"), "--deterministic", "12"});
    EXPECT_EQ(big.code, 2);
    EXPECT_NE(big.err.find("8^12"), std::string::npos) << big.err;
    EXPECT_NE(big.err.find("choose level <="), std::string::npos) << big.err;
}

TEST(CliRender, AdaptiveFernAgreesWithChaos) {
    // --adaptive subdivides every piece down to one pixel: the fern, which fixed levels leave coarse,
    // covers the same pixels as the chaos game (both frame the attractor the same way: same view).
    const std::string d = tmp("fern_adaptive.png"), c = tmp("fern_chaos.png");
    auto r1 = run_cli({"render", kLib, "--entry", "fern", "--out", d, "--size", "256", "--adaptive", "--colour", "ink"});
    ASSERT_EQ(r1.code, 0) << r1.err;
    auto r2 = run_cli({"render", kLib, "--entry", "fern", "--out", c, "--size", "256", "--colour", "ink"});
    ASSERT_EQ(r2.code, 0) << r2.err;
    auto view = [](const std::string& out) { const size_t a = out.find("view"), b = out.find(", ", out.find(", y")); return out.substr(a, b - a); };
    EXPECT_EQ(view(r1.out), view(r2.out));
    // "adaptive: 201037 pieces, each at most 1 px (0.042) across, levels 3..35"
    const size_t at = r1.out.find("adaptive: ");
    ASSERT_NE(at, std::string::npos) << r1.out;
    unsigned long pieces = 0;
    double px = 0, world = 0;
    int lo = -1, hi = -1;
    ASSERT_EQ(std::sscanf(r1.out.c_str() + at, "adaptive: %lu pieces, each at most %lf px (%lf) across, levels %d..%d",
                          &pieces, &px, &world, &lo, &hi), 5) << r1.out;
    EXPECT_GT(pieces, 50000u);
    EXPECT_EQ(px, 1.0);
    EXPECT_LT(lo + 20, hi) << "the frond goes much deeper than the stem";
    Png a = load_png(d), b = load_png(c);
    ASSERT_EQ(a.w, 256);
    ASSERT_EQ(b.w, 256);
    const Overlap o = ink_overlap(a, b);
    ASSERT_GT(o.uni, 5000u);
    EXPECT_GE(o.iou(), 0.9) << o.inter << " / " << o.uni;
    // a finer --piece-size makes more pieces
    auto fine = run_cli({"render", kLib, "--entry", "fern", "--out", tmp("fern_fine.png"), "--size", "128", "--adaptive",
                         "--piece-size", "0.5"});
    ASSERT_EQ(fine.code, 0) << fine.err;
    EXPECT_NE(fine.out.find("each at most 0.5 px"), std::string::npos) << fine.out;
}

TEST(CliRender, AdaptiveBadValuesExit2) {
    const std::string out = tmp("bad_adaptive.png");
    for (const char* v : {"0", "-1", "nan", "inf", "abc", "1x", ""}) {
        auto r = run_cli({"render", kLib, "--entry", "fern", "--out", out, "--adaptive", "--piece-size", v});
        EXPECT_EQ(r.code, 2) << "'" << v << "'";
        EXPECT_NE(r.err.find("--piece-size: must be a finite number greater than 0"), std::string::npos) << r.err;
    }
    auto cap = run_cli({"render", kLib, "--entry", "fern", "--out", out, "--adaptive", "--max-pieces", "100"});
    EXPECT_EQ(cap.code, 2);
    EXPECT_NE(cap.err.find("needs more than 100 pieces"), std::string::npos) << cap.err;
    EXPECT_NE(cap.err.find("--max-pieces N"), std::string::npos) << cap.err;
    for (const char* v : {"0", "-5", "x", "99999999999"}) {
        auto r = run_cli({"render", kLib, "--entry", "fern", "--out", out, "--adaptive", "--max-pieces", v});
        EXPECT_EQ(r.code, 2) << v;
        EXPECT_NE(r.err.find("--max-pieces"), std::string::npos) << r.err;
    }
    auto nc = run_cli({"render", kQuirks, "--entry", "flip", "--out", out, "--size", "64", "--adaptive"});
    EXPECT_EQ(nc.code, 2);
    EXPECT_NE(nc.err.find("map 2 does not contract"), std::string::npos) << nc.err;
    EXPECT_NE(nc.err.find("--adaptive: the adaptive deterministic algorithm"), std::string::npos) << nc.err;
    auto both = run_cli({"render", kLib, "--out", out, "--adaptive", "--deterministic", "3"});
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
    auto alone = run_cli({"render", kLib, "--out", out, "--piece-size", "1"});
    EXPECT_EQ(alone.code, 2);
    EXPECT_NE(alone.err.find("only with --adaptive"), std::string::npos) << alone.err;
    auto three = run_cli({"render", kLib3, "--entry", "menger", "--out", out, "--adaptive"});
    EXPECT_EQ(three.code, 2);
    EXPECT_NE(three.err.find("2D IFS only"), std::string::npos) << three.err;
}

TEST(CliRender, ThreeDEntries) {
    for (const char* e : {"menger", "tetrahedron", "fern3d"}) {
        const std::string out = tmp(std::string(e) + ".png");
        auto r = run_cli({"render", kLib3, "--entry", e, "--out", out, "--size", "96", "--points", "200000"});
        ASSERT_EQ(r.code, 0) << e << ": " << r.err;
        EXPECT_GT(lit_count(load_png(out)), 300u) << e;
    }
    auto r = run_cli({"render", kLib3, "--entry", "menger", "--out", tmp("m2.png"), "--size", "96", "--deterministic", "2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GT(lit_count(load_png(tmp("m2.png"))), 2000u);
}

TEST(CliRender, NonContractiveAndNegativeProbabilityFilesStillRender) {
    const std::string out = tmp("td081.png");
    auto r = run_cli({"render", kQuirks, "--entry", "flip", "--out", out, "--size", "96", "--points", "200000"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("map 2 does not contract"), std::string::npos) << r.err;
    EXPECT_GT(lit_count(load_png(out)), 100u);
    auto n = run_cli({"render", kQuirks, "--entry", "negp", "--out", tmp("dc.png"), "--size", "64", "--points", "50000"});
    ASSERT_EQ(n.code, 0) << n.err;
    EXPECT_NE(n.err.find("negative probability"), std::string::npos) << n.err;
}

TEST(CliRender, BadInputExits2WithAMessage) {
    const std::string bad = write_tmp("bad.ifs", "good { 1 0 0 1 0 0 1 }\nfern {\n  0 0 x 0.16 0 0 .01\n}\n");
    auto r = run_cli({"render", bad, "--out", tmp("b.png")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("line 3, column 7"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("entry 'fern'"), std::string::npos) << r.err;
    auto missing = run_cli({"render", kLib, "--entry", "nope", "--out", tmp("b.png")});
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("sierpinski, fern"), std::string::npos) << missing.err;
    auto bounds = run_cli({"render", kLib, "--out", tmp("b.png"), "--bounds", "1,0,0,1"});
    EXPECT_EQ(bounds.code, 2);
    EXPECT_NE(bounds.err.find("--bounds"), std::string::npos) << bounds.err;
    auto zero = write_tmp("zero.ifs", "z { .5 0 0 .5 0 0 0 .5 0 0 .5 1 0 0 }");
    auto z = run_cli({"render", zero, "--out", tmp("z.png")});
    EXPECT_EQ(z.code, 2);
    EXPECT_NE(z.err.find("sum to 0"), std::string::npos) << z.err;
    auto zeq = run_cli({"render", zero, "--out", tmp("z.png"), "--mode", "equal", "--size", "32"});
    EXPECT_EQ(zeq.code, 0) << zeq.err;
    auto nofile = run_cli({"render", "/nonexistent.ifs", "--out", tmp("b.png")});
    EXPECT_EQ(nofile.code, 2);
    EXPECT_NE(nofile.err.find("cannot open"), std::string::npos);
    auto size = run_cli({"render", kLib, "--out", tmp("b.png"), "--size", "0"});
    EXPECT_EQ(size.code, 2);
}

TEST(CliIfsInfo, JsonShapeForTheLibrary) {
    auto r = run_cli({"ifs-info", kLib, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << r.out;
    ASSERT_TRUE(j["entries"].is_array());
    ASSERT_EQ(j["entries"].size(), 9u);
    for (const auto& e : j["entries"]) {
        ASSERT_TRUE(e["name"].is_string());
        EXPECT_EQ(e["dim"], 2);
        ASSERT_TRUE(e["maps"].is_array());
        EXPECT_EQ(e["probabilities"].size(), e["maps"].size());
        EXPECT_EQ(e["contraction"].size(), e["maps"].size());
        EXPECT_TRUE(e["fractal_dimension"].is_null() || e["fractal_dimension"].is_number());
        EXPECT_TRUE(e["warnings"].is_array());
        for (const auto& m : e["maps"]) EXPECT_EQ(m.size(), 6u);
    }
    const auto& sier = j["entries"][0];
    EXPECT_EQ(sier["name"], "sierpinski");
    EXPECT_NEAR(sier["fractal_dimension"].get<double>(), std::log(3.0) / std::log(2.0), 1e-12);
    EXPECT_NEAR(sier["contraction"][0].get<double>(), 0.5, 1e-15);
    const auto& fern = j["entries"][1];
    EXPECT_EQ(fern["name"], "fern");
    EXPECT_TRUE(fern["fractal_dimension"].is_null());
    EXPECT_NEAR(fern["probabilities"][1].get<double>(), 0.85, 1e-12);
    EXPECT_NEAR(fern["maps"][1][5].get<double>(), 1.6, 1e-15);
}

TEST(CliIfsInfo, RealFilesWarnings3DAndText) {
    auto r = run_cli({"ifs-info", kQuirks, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    bool saw_negative = false, saw_td = false;
    for (const auto& e : j["entries"]) {
        if (e["name"] == "negp") {
            for (const auto& w : e["warnings"]) saw_negative |= w.get<std::string>().find("negative probability") != std::string::npos;
            EXPECT_EQ(e["probabilities"][0].get<double>(), 0.0);
        }
        if (e["name"] == "flip") {
            saw_td = true;
            ASSERT_EQ(e["non_contractive"].size(), 1u);
            EXPECT_EQ(e["non_contractive"][0], 1);
            EXPECT_NEAR(e["contraction"][1].get<double>(), 1.0, 1e-12);
        }
    }
    EXPECT_TRUE(saw_negative);
    EXPECT_TRUE(saw_td);
    auto id = run_cli({"ifs-info", kQuirks, "--json"});
    ASSERT_EQ(id.code, 0) << id.err;
    auto k = nlohmann::json::parse(id.out, nullptr, false);
    bool saw3d = false;
    for (const auto& e : k["entries"])
        if (e["name"] == "fern3") {
            saw3d = true;
            EXPECT_EQ(e["dim"], 3);
            EXPECT_EQ(e["maps"][0].size(), 12u);
        }
    EXPECT_TRUE(saw3d);
    auto text = run_cli({"ifs-info", kLib3});
    ASSERT_EQ(text.code, 0);
    EXPECT_NE(text.out.find("menger (3D, 20 maps)  similarity dimension 2.72683"), std::string::npos) << text.out;
    auto bad = run_cli({"ifs-info", write_tmp("bad2.ifs", "a {\n 1 2 3\n}")});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("line 3, column 1"), std::string::npos) << bad.err;
}

TEST(CliBench, JsonKeys) {
    auto r = run_cli({"bench", "--json", "--points", "300000", "--reps", "1"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << r.out;
    ASSERT_TRUE(j["native_one_walker_mpts"].is_number());
    ASSERT_TRUE(j["native_engine_mpts"].is_number());
    EXPECT_GT(j["native_one_walker_mpts"].get<double>(), 0.0);
    EXPECT_GT(j["native_engine_mpts"].get<double>(), 0.0);
    auto bad = run_cli({"bench", "--points", "5"});
    EXPECT_EQ(bad.code, 2);
}

TEST(CliPoints, ReferencePointsAreReproducible) {
    auto a = run_cli({"points", kLib, "--entry", "fern", "--n", "100", "--seed", "7"});
    auto b = run_cli({"points", kLib, "--entry", "fern", "--n", "100", "--seed", "7"});
    auto c = run_cli({"points", kLib, "--entry", "fern", "--n", "100", "--seed", "8"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out, c.out);
    auto j = nlohmann::json::parse(a.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["points"].size(), 200u);
    EXPECT_EQ(j["fingerprint"].get<std::string>().size(), 16u);
    // the first point is the image of a point on the fern: inside the fern's box
    const double x = j["points"][0].get<double>(), y = j["points"][1].get<double>();
    EXPECT_TRUE(x > -2.2 && x < 2.7 && y >= 0 && y < 10.0) << x << "," << y;
    auto e = run_cli({"points", kLib3, "--entry", "menger", "--n", "10", "--engine"});
    ASSERT_EQ(e.code, 0) << e.err;
    auto k = nlohmann::json::parse(e.out, nullptr, false);
    EXPECT_EQ(k["points"].size(), 30u);
    EXPECT_EQ(k["source"], "engine");
}

TEST(CliPoints, EngineHistogramFingerprint) {
    // `points --engine --histogram N`: the engine's run() into an N² histogram (the wasm parity test
    // compares it with the browser's); every point is accounted for, the same seed repeats
    auto a = run_cli({"points", kLib, "--entry", "fern", "--engine", "--n", "600000", "--seed", "5", "--histogram", "1024"});
    auto b = run_cli({"points", kLib, "--entry", "fern", "--engine", "--n", "600000", "--seed", "5", "--histogram", "1024"});
    auto c = run_cli({"points", kLib, "--entry", "fern", "--engine", "--n", "600000", "--seed", "6", "--histogram", "1024"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    auto j = nlohmann::json::parse(a.out, nullptr, false), k = nlohmann::json::parse(c.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["fingerprint"].get<std::string>().size(), 16u);
    EXPECT_NE(j["fingerprint"], k["fingerprint"]);
    EXPECT_EQ(j["plotted"].get<uint64_t>() + j["outside"].get<uint64_t>() + j["runaway"].get<uint64_t>(), 600000u);
    EXPECT_EQ(j["view"].size(), 4u);
    EXPECT_EQ(j["size"], 1024);
    // bad values: a message naming the option, exit 2
    struct Bad { std::vector<std::string> args; const char* says; };
    for (const Bad& x : {Bad{{"points", kLib, "--entry", "fern", "--histogram", "256"}, "--histogram needs --engine"},
                         Bad{{"points", kLib, "--entry", "fern", "--engine", "--histogram", "8"}, "--histogram: must be a whole number from 16 to 4096, not 8"},
                         Bad{{"points", kLib, "--entry", "fern", "--engine", "--histogram", "5000"}, "--histogram: must be a whole number from 16 to 4096, not 5000"},
                         Bad{{"points", kLib3, "--entry", "menger", "--engine", "--histogram", "256"}, "2D entries only"},
                         Bad{{"points", kLib, "--entry", "fern", "--engine", "--histogram", "256", "--n", "300000000"},
                             "--n: must be a whole number from 0 to 200000000, not 300000000"}}) {
        auto r = run_cli(x.args);
        EXPECT_EQ(r.code, 2) << x.says;
        EXPECT_NE(r.err.find(x.says), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

// ---- golden images ---------------------------------------------------------------------------------------
// tests/data/golden/<entry>-128.png are `render --size 128 --points 400000 --seed 1` (2D in ink on paper,
// the Menger sponge shaded) made by this engine. Regenerate them with the commands in golden_args()
// after a change that is meant to alter the pictures, and look at them.
// Tolerances, from what these four measure: the same seed gives IoU 1 and difference 0 (the engine is
// deterministic; the slack is for a future engine that draws the same picture). Another seed gives
// coverage IoU 0.987-0.992 and a mean grey difference of 2.8-4.4 levels over the covered pixels (the
// chaos game's noise; the shaded Menger points 22.6, from depth and lighting). The picture upside down
// gives IoU 0.06-0.53 and 112-231 levels, the fern's frond map moved by 5% of the frame IoU 0.84 and
// 39.6 levels (tested below). So: IoU >= 0.93 and a mean difference <= 12 (shaded 3D: 35) admit noise
// and reject a wrong picture.
namespace {
struct Compare { double iou = 0, mean_diff = 0; };
uint8_t grey(const Png& p, size_t i) { return uint8_t((p.rgba[4 * i] + p.rgba[4 * i + 1] + p.rgba[4 * i + 2]) / 3); }
Compare compare(const Png& a, const Png& b, uint8_t background) {
    Compare c;
    if (a.w != b.w || a.h != b.h || a.rgba.empty()) return c;
    size_t inter = 0, uni = 0;
    double diff = 0;
    for (size_t i = 0; i < size_t(a.w) * size_t(a.h); ++i) {
        const bool ia = std::abs(int(grey(a, i)) - background) > 6, ib = std::abs(int(grey(b, i)) - background) > 6;
        inter += ia && ib;
        uni += ia || ib;
        if (ia || ib) diff += std::abs(int(grey(a, i)) - int(grey(b, i)));
    }
    c.iou = uni ? double(inter) / double(uni) : 1.0;
    c.mean_diff = uni ? diff / double(uni) : 0.0;
    return c;
}
struct Golden { const char* entry; bool three_d; };
const Golden kGoldens[] = {{"sierpinski", false}, {"fern", false}, {"dragon", false}, {"menger", true}};
std::vector<std::string> golden_args(const Golden& g, const std::string& out, int seed, const std::string& file = "") {
    std::vector<std::string> a = {"render", file.empty() ? (g.three_d ? kLib3 : kLib) : file, "--entry", g.entry, "--size", "128",
                                  "--points", "400000", "--seed", std::to_string(seed), "--out", out};
    if (!g.three_d) { a.push_back("--colour"); a.push_back("ink"); }
    return a;
}
std::string golden_path(const Golden& g) { return std::string(TL_SOURCE_DIR) + "/tests/data/golden/" + g.entry + "-128.png"; }
// the background grey of each mode: ink on white paper; the shaded 3D view on its light background
uint8_t background_of(const Png& p) { return grey(p, 0); }
}  // namespace

TEST(CliGolden, RendersMatchTheGoldenImages) {
    for (const Golden& g : kGoldens) {
        const Png want = load_png(golden_path(g));
        ASSERT_EQ(want.w, 128) << "missing or unreadable golden " << golden_path(g);
        const std::string out = tmp(std::string("golden_") + g.entry + ".png");
        auto r = run_cli(golden_args(g, out, 1));
        ASSERT_EQ(r.code, 0) << r.err;
        const Png got = load_png(out);
        const Compare c = compare(want, got, background_of(want));
        const double max_diff = g.three_d ? 35.0 : 12.0;   // shaded points: depth and lighting noise per pixel
        EXPECT_GE(c.iou, 0.93) << g.entry;
        EXPECT_LE(c.mean_diff, max_diff) << g.entry;
        // another seed passes too: the tolerance is wide enough for the chaos game's noise
        const std::string out2 = tmp(std::string("golden2_") + g.entry + ".png");
        ASSERT_EQ(run_cli(golden_args(g, out2, 2)).code, 0);
        const Compare c2 = compare(want, load_png(out2), background_of(want));
        EXPECT_GE(c2.iou, 0.93) << g.entry << " seed 2";
        EXPECT_LE(c2.mean_diff, max_diff) << g.entry << " seed 2";
        std::cout << g.entry << ": IoU " << c.iou << ", mean grey difference " << c.mean_diff << " (seed 2: IoU " << c2.iou
                  << ", " << c2.mean_diff << ")\n";
    }
}

TEST(CliGolden, AWrongPictureFailsTheTolerance) {
    // upside down (a y-axis bug) and one map moved (a coefficient bug) both fall outside
    for (const Golden& g : kGoldens) {
        if (g.three_d) continue;
        const Png want = load_png(golden_path(g));
        ASSERT_EQ(want.w, 128);
        Png flipped = want;
        for (int y = 0; y < want.h; ++y)
            std::copy_n(&want.rgba[size_t(want.h - 1 - y) * size_t(want.w) * 4], size_t(want.w) * 4,
                        &flipped.rgba[size_t(y) * size_t(want.w) * 4]);
        const Compare cf = compare(want, flipped, background_of(want));
        EXPECT_TRUE(cf.iou < 0.93 || cf.mean_diff > 12.0) << g.entry << " flipped: IoU " << cf.iou;
        std::cout << g.entry << " flipped: IoU " << cf.iou << ", mean grey difference " << cf.mean_diff << "\n";
    }
    // the fern with its main frond map's translation f moved from 1.6 to 2.1 (5% of the frame)
    const std::string moved = write_tmp("fern_moved.ifs", "fern {\n 0 0 0 .16 0 0 .01\n .85 .04 -.04 .85 0 2.1 .85\n"
                                                         " .2 -.26 .23 .22 0 1.6 .07\n -.15 .28 .26 .24 0 .44 .07\n}\n");
    const std::string out = tmp("golden_moved.png");
    ASSERT_EQ(run_cli(golden_args(kGoldens[1], out, 1, moved)).code, 0);
    const Compare cm = compare(load_png(golden_path(kGoldens[1])), load_png(out), 255);
    EXPECT_TRUE(cm.iou < 0.93 || cm.mean_diff > 12.0) << "moved map: IoU " << cm.iou << ", diff " << cm.mean_diff;
    std::cout << "moved map: IoU " << cm.iou << ", mean grey difference " << cm.mean_diff << "\n";
}

// ---- hostile IFS: no hang, a message and exit 2 ------------------------------------------------------------
namespace {
// run_cli under `timeout`: a guard only (a hang shows as exit 124 instead of stalling the suite).
tl::test::Run run_cli_guarded(std::vector<std::string> args) {
    const std::string base = tmp("guard_" + std::to_string(args.size()));
    std::string cmd = "timeout -k 5 120 " + tl::test::quote(TL_BINARY);
    for (const auto& a : args) cmd += " " + tl::test::quote(a);
    cmd += " >" + base + ".out 2>" + base + ".err";
    tl::test::Run r;
    const int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}
}  // namespace

TEST(CliHostile, AHugeMapExitsTwoWithTheMessageInsteadOfRunningForEver) {
    // 52 bytes that made `render` and `points` run until killed
    const std::string f = write_tmp("huge.ifs", "huge { 1e300 0 0 1e300 0 0 .5\n .5 0 0 .5 .5 0 .5 }");
    const std::string out = tmp("huge.png");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"render", f, "--out", out, "--size", "64"},
          std::vector<std::string>{"render", f, "--out", out, "--size", "64", "--deterministic", "3"},
          std::vector<std::string>{"render", f, "--out", out, "--size", "64", "--adaptive"},
          std::vector<std::string>{"points", f, "--n", "100"},
          std::vector<std::string>{"points", f, "--n", "100", "--engine"},
          std::vector<std::string>{"points", f, "--n", "1000", "--engine", "--histogram", "64"}}) {
        auto r = run_cli_guarded(args);
        EXPECT_EQ(r.code, 2) << args[0] << " " << args.back() << ": " << r.err;
        EXPECT_NE(r.err.find("no bounded attractor: map 1 stretches by 1e300"), std::string::npos) << r.err;
    }
    // a 3D entry: the shaded points and boxes
    const std::string f3 = write_tmp("huge3.ifs", "h(3D) { 1e300 0 0 0 1e300 0 0 0 1e300 0 0 0 .5\n"
                                                  " .5 0 0 0 .5 0 0 0 .5 .5 0 0 .5 }");
    for (const std::vector<std::string>& args : {std::vector<std::string>{"render", f3, "--out", out, "--size", "64"},
                                                 std::vector<std::string>{"render", f3, "--out", out, "--size", "64",
                                                                          "--deterministic", "2"}}) {
        auto r = run_cli_guarded(args);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find("no bounded attractor"), std::string::npos) << r.err;
    }
    auto r3 = run_cli_guarded({"points", f3, "--n", "10"});
    EXPECT_EQ(r3.code, 2) << r3.err;
    // ifs-info shows the same error in its report, and exits 2 as for every entry with errors
    auto info = run_cli_guarded({"ifs-info", f, "--json"});
    ASSERT_EQ(info.code, 2) << info.err;
    auto j = nlohmann::json::parse(info.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["entries"][0]["code"], "degenerate");
}

TEST(CliHostile, ScaleTenThousandAndHugeTranslationsExitTwo) {
    const std::string out = tmp("h.png");
    const std::string s = write_tmp("s1e4.ifs", "s { 1e4 0 0 1e4 0 0 .5\n .5 0 0 .5 1 0 .5 }");
    auto r = run_cli_guarded({"render", s, "--out", out, "--size", "64"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("map 1 stretches by 10000"), std::string::npos) << r.err;
    const std::string t = write_tmp("t1e300.ifs", "t { .5 0 0 .5 1e300 0 .5\n .5 0 0 .5 0 0 .5 }");
    auto q = run_cli_guarded({"render", t, "--out", out, "--size", "64"});
    EXPECT_EQ(q.code, 2);
    EXPECT_NE(q.err.find("map 1: number 5 (e) = 1e300 is too large"), std::string::npos) << q.err;
}

TEST(CliHostile, FilesPastTheReaderLimitsExitTwoWithTheLine) {
    std::string many;
    for (int i = 0; i < 10001; ++i) many += "e" + std::to_string(i) + "{.5 0 0 .5 0 0 1}\n";
    auto e = run_cli_guarded({"ifs-info", write_tmp("many.ifs", many)});
    EXPECT_EQ(e.code, 2);
    EXPECT_NE(e.err.find("line 10001, column 1: expected at most 10000 entries in one file"), std::string::npos) << e.err;
    auto z = run_cli_guarded({"render", write_tmp("big.ifs", std::string(5 << 20, ' ')), "--out", tmp("z.png")});
    EXPECT_EQ(z.code, 2);
    EXPECT_NE(z.err.find("5242880 bytes, more than the 4 MiB"), std::string::npos) << z.err;   // the tool refuses it before reading
}
}  // namespace t_ifs_cli_test
