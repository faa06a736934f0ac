// viewing_cli_test.cpp — the real binary's viewing commands: `apply` with a projection (clip, the divide, NDC,
// behind the eye, at infinity), `unproject` (a pixel with a depth to a world point, without one to a ray) and
// `vanish` (a vanishing point, at infinity, the horizon), and their bad inputs, each error naming its argument.
//
// The numbers: perspective(90, 1, 1, 3) = [1 0 0 0; 0 1 0 0; 0 0 -2 -3; 0 0 -1 0] (k = 1/tan 45 = 1,
// (f + n)/(n - f) = -2, 2 f n/(n - f) = -3).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace t_viewing_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using tl::test::run_cli;

namespace {
// exit 0 and JSON, as parse_ok (cli_util.hpp) but without its empty-stderr check, and no nan or Infinity in it
json parse_ok_finite(const tl::test::Run& r) {
    EXPECT_EQ(r.code, 0) << r.err;
    json j = json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("Infinity"), std::string::npos) << r.out;
    return j;
}
using tl::test::expect_bad;
void expect_vec(const json& a, std::initializer_list<double> want, double tol = 1e-12) {
    ASSERT_TRUE(a.is_array()) << a.dump();
    ASSERT_EQ(a.size(), want.size()) << a.dump();
    size_t k = 0;
    for (double w : want) EXPECT_NEAR(a[k++].get<double>(), w, tol) << a.dump();
}
const char* kPersp = "perspective(90, 1, 1, 3)";
}  // namespace

// ---- apply with a projection ----------------------------------------------------------------------------------
TEST(ViewingCli, ApplyPerspectiveShowsClipDivideNdc) {
    const json j = parse_ok_finite(run_cli({"apply", kPersp, "1", "1", "-2", "--json"}));
    expect_vec(j["clip"], {1, 1, 1, 2});
    EXPECT_NEAR(j["w"].get<double>(), 2, 1e-12);
    expect_vec(j["ndc"], {0.5, 0.5, 0.5});
    EXPECT_EQ(j["divide"]["side"], "front");
    EXPECT_EQ(j["divide"]["inside"], true);
    expect_vec(j["point"], {0.5, 0.5, 0.5});   // the existing keys stay
    const auto t = run_cli({"apply", kPersp, "1", "1", "-2"});
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("clip (x, y, z, w) = (1, 1, 1, 2)"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("divide: by w = 2"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("ndc: (0.5, 0.5, 0.5)"), std::string::npos) << t.out;
}

TEST(ViewingCli, ApplyRpiPerspective) {
    // P(2): (3, 2, 4) -> (3, 2, 4, 2) -> (1.5, 1, 2): on the image plane z = 2
    const json j = parse_ok_finite(run_cli({"apply", "P(2)", "3", "2", "4", "--json"}));
    expect_vec(j["clip"], {3, 2, 4, 2});
    expect_vec(j["ndc"], {1.5, 1, 2});
    // Pa(2): (4, 2, 2) -> (4, 2, 0, 2) -> (2, 1, 0)
    const json k = parse_ok_finite(run_cli({"apply", "Pa(2)", "4", "2", "2", "--json"}));
    expect_vec(k["clip"], {4, 2, 0, 2});
    expect_vec(k["ndc"], {2, 1, 0});
}

TEST(ViewingCli, ApplyBehindTheEyeAndAtInfinity) {
    const json b = parse_ok_finite(run_cli({"apply", kPersp, "0", "0", "2", "--json"}));
    EXPECT_EQ(b["divide"]["side"], "behind");
    EXPECT_LT(b["w"].get<double>(), 0);
    ASSERT_TRUE(b.contains("notes")) << b.dump();
    EXPECT_FALSE(b["notes"].empty());
    const auto bt = run_cli({"apply", kPersp, "0", "0", "2"});
    ASSERT_EQ(bt.code, 0) << bt.err;
    EXPECT_NE(bt.out.find("note: "), std::string::npos) << bt.out;
    // on the eye's plane z = 0: w = 0, a point at infinity, never NaN
    const json e = parse_ok_finite(run_cli({"apply", kPersp, "1", "0", "0", "--json"}));
    EXPECT_EQ(e["divide"]["side"], "eye_plane");
    EXPECT_TRUE(e["ndc"].is_null()) << e.dump();
    EXPECT_EQ(e["at_infinity"], true);
    const auto et = run_cli({"apply", kPersp, "1", "0", "0"});
    ASSERT_EQ(et.code, 0) << et.err;
    EXPECT_NE(et.out.find("at infinity"), std::string::npos) << et.out;
    EXPECT_EQ(et.out.find("nan"), std::string::npos) << et.out;
}

TEST(ViewingCli, ApplyAffineUnchanged) {
    const json j = parse_ok_finite(run_cli({"apply", "T(1,2,3)", "1", "1", "1", "--json"}));
    EXPECT_FALSE(j.contains("clip")) << j.dump();
    EXPECT_FALSE(j.contains("ndc")) << j.dump();
}

// ---- unproject --------------------------------------------------------------------------------------------------
TEST(ViewingCli, UnprojectPointAndRay) {
    const json n = parse_ok_finite(run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "100", "100", "50", "50", "0", "--json"}));
    expect_vec(n["ndc"], {0, 0, -1});
    expect_vec(n["point"], {0, 0, -1}, 1e-9);
    const json f = parse_ok_finite(run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "100", "100", "100", "100", "1", "--json"}));
    expect_vec(f["point"], {3, 3, -3}, 1e-9);   // the far plane's corner: r f / n = 3
    // a view: the camera at (0, 0, 5) looking at the origin, so the near plane's centre is (0, 0, 4)
    const json v = parse_ok_finite(run_cli({"unproject", "--proj", kPersp, "--view", "lookat(0,0,5, 0,0,0, 0,1,0)", "--viewport", "0", "0",
                                     "100", "100", "50", "50", "0", "--json"}));
    expect_vec(v["point"], {0, 0, 4}, 1e-9);
    const json r = parse_ok_finite(run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "100", "100", "100", "50", "--json"}));
    ASSERT_TRUE(r.contains("ray")) << r.dump();
    expect_vec(r["ray"]["origin"], {1, 0, -1}, 1e-9);
    const double h = std::sqrt(0.5);
    expect_vec(r["ray"]["direction"], {h, 0, -h}, 1e-9);   // through the eye at the origin
    EXPECT_TRUE(r["depth"].is_null());
    const auto t = run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "100", "100", "50", "50", "0"});
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("world point: (0, 0, -1)"), std::string::npos) << t.out;
}

TEST(ViewingCli, UnprojectBadInputsNameTheArgument) {
    const std::vector<std::string> vp = {"--viewport", "0", "0", "100", "100"};
    auto with = [&](std::vector<std::string> head, std::vector<std::string> tail) {
        head.insert(head.end(), vp.begin(), vp.end());
        head.insert(head.end(), tail.begin(), tail.end());
        return run_cli(head);
    };
    expect_bad(with({"unproject", "--proj", "P(2)"}, {"50", "50", "0"}), "--proj");              // singular
    expect_bad(with({"unproject", "--proj", "perspective(200, 1, 1, 3)"}, {"50", "50"}), "--proj");
    expect_bad(with({"unproject", "--proj", "perspective(60,1,1"}, {"50", "50"}), "--proj: bad expression");
    expect_bad(with({"unproject", "--proj", kPersp, "--view", "Rz(90"}, {"50", "50"}), "--view: bad expression");
    expect_bad(with({"unproject", "--proj", kPersp}, {"50", "50", "2"}), "DEPTH");
    expect_bad(with({"unproject", "--proj", kPersp}, {"abc", "50"}), "PX");
    expect_bad(with({"unproject", "--proj", kPersp}, {"50", "1/0"}), "PY");
    expect_bad(with({"unproject", "--proj", kPersp}, {"50"}), "expected PX PY");
    expect_bad(run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "0", "100", "50", "50"}), "--viewport WIDTH");
    expect_bad(run_cli({"unproject", "--proj", kPersp, "--viewport", "0", "0", "100", "-5", "50", "50"}), "--viewport HEIGHT");
    expect_bad(run_cli({"unproject", "--proj", kPersp, "50", "50"}), "--viewport");               // required
}

// ---- vanish -------------------------------------------------------------------------------------------------
TEST(ViewingCli, VanishingPointAndAtInfinity) {
    // (1, 0, -1, 0) -> (1, 0, 2, 1): ndc (1, 0), on a 100 x 100 viewport the pixel (100, 50)
    const json j = parse_ok_finite(run_cli({"vanish", "--proj", kPersp, "--viewport", "0", "0", "100", "100", "1", "0", "-1", "--json"}));
    EXPECT_EQ(j["vanishing"]["at_infinity"], false);
    expect_vec(j["vanishing"]["ndc"], {1, 0});
    expect_vec(j["vanishing"]["pixel"], {100, 50});
    // two parallel directions of different length: the same point
    const json k = parse_ok_finite(run_cli({"vanish", "--proj", kPersp, "3", "0", "-3", "--json"}));
    expect_vec(k["vanishing"]["ndc"], {1, 0});
    // parallel to the image plane: at infinity
    const json i = parse_ok_finite(run_cli({"vanish", "--proj", kPersp, "1", "0", "0", "--json"}));
    EXPECT_EQ(i["vanishing"]["at_infinity"], true);
    EXPECT_TRUE(i["vanishing"]["ndc"].is_null());
    const auto t = run_cli({"vanish", "--proj", kPersp, "1", "0", "0"});
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("at infinity"), std::string::npos) << t.out;
}

TEST(ViewingCli, Horizon) {
    // the ground plane (normal y) seen by a camera at the origin looking down -z: the horizon is y_ndc = 0
    const json j = parse_ok_finite(run_cli({"vanish", "--proj", kPersp, "--horizon", "0", "1", "0", "--json"}));
    EXPECT_EQ(j["horizon"]["at_infinity"], false);
    EXPECT_NEAR(j["horizon"]["ndc"]["a"].get<double>(), 0, 1e-12);
    EXPECT_NEAR(std::fabs(j["horizon"]["ndc"]["b"].get<double>()), 1, 1e-12);
    EXPECT_NEAR(j["horizon"]["ndc"]["c"].get<double>(), 0, 1e-12);
    // planes parallel to the image plane (normal z) have no horizon in the picture
    const json z = parse_ok_finite(run_cli({"vanish", "--proj", kPersp, "--horizon", "0", "0", "1", "--json"}));
    EXPECT_EQ(z["horizon"]["at_infinity"], true);
}

TEST(ViewingCli, VanishBadInputsNameTheArgument) {
    expect_bad(run_cli({"vanish", "--proj", kPersp, "0", "0", "0"}), "DX DY DZ");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "1", "0"}), "DIRECTION");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "1", "0", "x"}), "DZ");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "1", "0", "-1", "--horizon", "0", "1", "0"}), "not both");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "--horizon", "0", "0", "0"}), "--horizon");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "--horizon", "0", "q", "0"}), "--horizon NY");
    expect_bad(run_cli({"vanish", "--proj", "frustum(1,1,-1,1,1,3)", "1", "0", "-1"}), "--proj");
    expect_bad(run_cli({"vanish", "--proj", kPersp, "--viewport", "0", "0", "100", "0", "1", "0", "-1"}), "--viewport HEIGHT");
    expect_bad(run_cli({"vanish", "1", "0", "-1"}), "--proj");                                  // required
}
}  // namespace t_viewing_cli_test
