// transform_cli_test.cpp — the 2D transform subcommands of the real `transformlab` binary: eval, invert,
// apply, classify, decompose, solve; human and --json output (parsed with nlohmann), exit codes, and
// bad input (exit 2, message on stderr naming the problem).
#include <gtest/gtest.h>

#include <cctype>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace t_transform_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using tl::test::run_cli;
using nlohmann::json;

namespace {
using tl::test::expect_bad;
using tl::test::parse_ok;
void expect_matrix(const json& m, const std::array<double, 9>& rows, double eps = 0) {
    ASSERT_TRUE(m.is_array());
    ASSERT_EQ(m.size(), 3u);
    for (int r = 0; r < 3; ++r) {
        ASSERT_EQ(m[r].size(), 3u);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[r][c].get<double>(), rows[r * 3 + c], eps) << r << "," << c;
    }
}
}  // namespace

TEST(TransformCli, EvalJsonLectureTS) {
    json j = parse_ok(run_cli({"eval", "T(3,1) S(2,2)", "--json"}));
    expect_matrix(j["matrix"], {2, 0, 3, 0, 2, 1, 0, 0, 1});
    EXPECT_EQ(j["matrix"][0][2], 3.0);  // rows as printed: [0][2] is the x translation
    EXPECT_EQ(j["det"], 4.0);
    EXPECT_EQ(j["class"], "similarity");
    ASSERT_TRUE(j["preserves"].is_array());
    EXPECT_NE(std::find(j["preserves"].begin(), j["preserves"].end(), "angles"), j["preserves"].end());
    EXPECT_EQ(j["expression"], "T(3, 1) S(2, 2)");
    json st = parse_ok(run_cli({"eval", "--json", "S(2,2) T(3,1)"}));
    expect_matrix(st["matrix"], {2, 0, 6, 0, 2, 2, 0, 0, 1});
}

TEST(TransformCli, EvalJsonFullPrecisionAndNoNegativeZero) {
    auto r = run_cli({"eval", "R(37)", "--json"});
    json j = parse_ok(r);
    EXPECT_EQ(j["matrix"][0][0].get<double>(), std::cos(37 * (M_PI / 180) * (180 / M_PI) * (M_PI / 180)));
    json z = parse_ok(run_cli({"eval", "S(-1) S(0,1)", "--json"}));
    EXPECT_EQ(r.out.find("-0.0,"), std::string::npos);
    const std::string zs = z.dump();
    EXPECT_EQ(zs.find("-0.0"), std::string::npos) << zs;
    EXPECT_EQ(z["class"], "degenerate");
}

TEST(TransformCli, EvalHumanOutputAligned) {
    auto r = run_cli({"eval", "T(3,1) S(2,2)"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("[ 2 0 3 ]\n  [ 0 2 1 ]\n  [ 0 0 1 ]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("det:       4"), std::string::npos);
    EXPECT_NE(r.out.find("class:     similarity"), std::string::npos);
    EXPECT_NE(r.out.find("preserves: angles, ratios of lengths"), std::string::npos);
    auto w = run_cli({"eval", "T(-10, 1) S(2)"});
    EXPECT_NE(w.out.find("[ 2 0 -10 ]\n  [ 0 2   1 ]"), std::string::npos) << w.out;
    auto rot = run_cli({"eval", "R(45) S(1,2) R(-45)"});
    EXPECT_NE(rot.out.find("[  1.5 -0.5 0 ]"), std::string::npos) << rot.out;  // round-off hidden for people
}

TEST(TransformCli, EvalBadExpressionNamesColumn) {
    auto r = run_cli({"eval", "T(3 1)"});
    expect_bad(r, "column 5: expected ',' or ')' in the arguments of T(tx, ty)");
    EXPECT_NE(r.err.find("  T(3 1)\n      ^"), std::string::npos) << r.err;
    expect_bad(run_cli({"eval", "Z(1)"}), "unknown transform 'Z'");
    expect_bad(run_cli({"eval", "Q(1)"}), "Q (rotation by a quaternion, scalar first (3D)) takes 4 arguments");
    expect_bad(run_cli({"eval", "R(1,2)"}), "R(deg), R(deg, cx, cy), R(deg, kx, ky, kz)");
    expect_bad(run_cli({"eval", "T(1/0, 1)", "--json"}), "column 4: division by zero");
    expect_bad(run_cli({"eval", ""}), "empty expression");
    EXPECT_EQ(run_cli({"eval"}).code, 2);  // missing EXPR
}

// Hostile expressions: 30,000-term flat chains (they once crashed the tool with SIGSEGV), many parts, deep
// chains: exit 2 and a message naming the limit and the column, never a crash.
TEST(TransformCli, EvalHugeChainsAreRefusedCleanly) {
    auto chain = [](int terms, const std::string& op) {
        std::string s = "1";
        for (int i = 1; i < terms; ++i) s += op + "1";
        return s;
    };
    for (const std::string op : {"+", "*", "-"}) {
        auto r = run_cli({"eval", "T(" + chain(30000, op) + ",0)"});
        expect_bad(r, "column 4097: the expression is too long");
        EXPECT_NE(r.err.find("more than the 4096 allowed"), std::string::npos) << r.err.substr(0, 300);
        auto j = run_cli({"eval", "--json", "T(" + chain(30000, op) + ",0)"});
        EXPECT_EQ(j.code, 2) << op;
        EXPECT_NE(j.err.find("too long"), std::string::npos) << j.err.substr(0, 300);
    }
    expect_bad(run_cli({"eval", "T(" + chain(700, "+") + ",0)"}), "column 1002: the expression is too large: more than 1000 parts");
    expect_bad(run_cli({"eval", "T(" + chain(300, "*") + ",0)"}), "nested or chained too deeply: more than 200 levels");
    expect_bad(run_cli({"invert", "T(" + chain(30000, "-") + ",0)"}), "too long");
}

TEST(TransformCli, Invert) {
    json j = parse_ok(run_cli({"invert", "T(3,1) S(2,2)", "--json"}));
    expect_matrix(j["matrix"], {0.5, 0, -1.5, 0, 0.5, -0.5, 0, 0, 1});
    EXPECT_EQ(j["det"], 0.25);
    json r = parse_ok(run_cli({"invert", "R(30)", "--json"}));
    json f = parse_ok(run_cli({"eval", "R(-30)", "--json"}));
    expect_matrix(r["matrix"], {f["matrix"][0][0], f["matrix"][0][1], 0, f["matrix"][1][0], f["matrix"][1][1], 0, 0, 0, 1}, 1e-16);
    auto h = run_cli({"invert", "S(2)"});
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("0.5"), std::string::npos);
    auto s = run_cli({"invert", "S(0)"});
    expect_bad(s, "not invertible: det = 0");
    EXPECT_NE(s.err.find("scale by 0"), std::string::npos);
    expect_bad(run_cli({"invert", "[1 2; 2 4]", "--json"}), "onto a line");
}

TEST(TransformCli, ApplyPointsDirectionsAndNegativeArguments) {
    auto r = run_cli({"apply", "T(3,1) S(2,2)", "1", "1"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(1, 1) -> (5, 3)"), std::string::npos) << r.out;
    json j = parse_ok(run_cli({"apply", "S(2,2) T(3,1)", "1", "1", "--json"}));
    EXPECT_EQ(j["point"], json::array({8.0, 4.0}));
    EXPECT_EQ(j["at_infinity"], false);
    // negative numbers as positional arguments
    json n = parse_ok(run_cli({"apply", "T(3,1)", "-1", "-2.5", "--json"}));
    EXPECT_EQ(n["point"], json::array({2.0, -1.5}));
    json e = parse_ok(run_cli({"apply", "T(3,1)", "-1e1", "2", "--json"}));
    EXPECT_EQ(e["point"][0], -7.0);
    json dashdash = parse_ok(run_cli({"apply", "--json", "R(90)", "--", "-pi", "0"}));
    EXPECT_NEAR(dashdash["point"][1].get<double>(), -M_PI, 1e-15);
    // homogeneous input: (7,1,1) and (14,2,2) are the same point
    json h1 = parse_ok(run_cli({"apply", "I", "14", "2", "2", "--json"}));
    EXPECT_EQ(h1["point"], json::array({7.0, 1.0}));
    // w = 0: a direction, translation does not move it
    json d = parse_ok(run_cli({"apply", "T(3,1)", "1", "0", "0", "--json"}));
    EXPECT_EQ(d["at_infinity"], true);
    EXPECT_TRUE(d["point"].is_null());
    EXPECT_EQ(d["direction"], json::array({1.0, 0.0}));
    auto dh = run_cli({"apply", "[1 0 0; 0 1 0; 1 0 0]", "0", "3"});
    EXPECT_EQ(dh.code, 0);
    EXPECT_NE(dh.out.find("point at infinity in the direction (0, 3)"), std::string::npos) << dh.out;
    // expressions as coordinates
    json ex = parse_ok(run_cli({"apply", "I", "sqrt(4)", "1/2", "--json"}));
    EXPECT_EQ(ex["point"], json::array({2.0, 0.5}));
}

TEST(TransformCli, ApplyBadInput) {
    expect_bad(run_cli({"apply", "T(1,1)", "1"}), "expected 2 or 3 coordinates in 2D (X Y, X Y W) or 3 or 4 in 3D");
    expect_bad(run_cli({"apply", "T(1,1)", "1", "2", "3", "4"}), "4 coordinates X Y Z W are a 3D point, but T(1, 1) is a 2D transform");
    expect_bad(run_cli({"apply", "T(1,1)", "1", "2", "3", "4", "5"}), "got 5");
    expect_bad(run_cli({"apply", "Rz(90)", "1", "2"}), "Rz(90) is a 3D transform: give X Y Z (a point) or X Y Z W");
    expect_bad(run_cli({"apply", "Rz(90)", "0", "0", "0", "0"}), "(0, 0, 0, 0) is not a point");
    expect_bad(run_cli({"apply", "T(1,1)", "1", "x"}), "bad Y: column 1: unknown name 'x'");
    expect_bad(run_cli({"apply", "T(1,1)", "1", "1/0"}), "bad Y: column 2: division by zero");
    expect_bad(run_cli({"apply", "T(1,1)", "0", "0", "0"}), "(0, 0, 0) is not a point");
    expect_bad(run_cli({"apply", "T(1,", "0", "0"}), "column 5: expected a number");
}

TEST(TransformCli, Classify) {
    json r = parse_ok(run_cli({"classify", "R(30) T(1,2)", "--json"}));
    EXPECT_EQ(r["class"], "rigid");
    EXPECT_EQ(r["reflection"], false);
    EXPECT_EQ(r["is_rigid"], true);
    EXPECT_EQ(r["is_linear"], false);
    json m = parse_ok(run_cli({"classify", "Rl(30)", "--json"}));
    EXPECT_EQ(m["reflection"], true);
    json p = parse_ok(run_cli({"classify", "[1 0 0; 0 1 0; 0.5 0 1]", "--json"}));
    EXPECT_EQ(p["class"], "projective");
    json d = parse_ok(run_cli({"classify", "S(1,0)", "--json"}));
    EXPECT_EQ(d["class"], "degenerate");
    EXPECT_EQ(d["invertible"], false);
    EXPECT_NE(d["summary"].get<std::string>().find("onto a line"), std::string::npos);
    // a looser tolerance accepts rounded hand-typed entries
    json loose = parse_ok(run_cli({"classify", "[0.7071 -0.7071 0; 0.7071 0.7071 0; 0 0 1]", "--tol", "1e-3", "--json"}));
    EXPECT_EQ(loose["class"], "rigid");
    json strict = parse_ok(run_cli({"classify", "[0.7071 -0.7071 0; 0.7071 0.7071 0; 0 0 1]", "--json"}));
    EXPECT_EQ(strict["class"], "similarity");
    auto h = run_cli({"classify", "Hx(1)"});
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("class:     linear"), std::string::npos) << h.out;
    EXPECT_NE(h.out.find("areas"), std::string::npos);
    expect_bad(run_cli({"classify", "T(1,1)", "--tol", "5"}), "--tol must be between 0 and 1");
    expect_bad(run_cli({"classify", "T(1,1"}), "column 6: expected ',' or ')'");
}

TEST(TransformCli, Decompose) {
    json j = parse_ok(run_cli({"decompose", "R(45) S(1,2) R(-45)", "--json"}));
    EXPECT_NEAR(j["svd"]["sigma1"].get<double>(), 2, 1e-12);
    EXPECT_NEAR(j["svd"]["sigma2"].get<double>(), 1, 1e-12);
    EXPECT_EQ(j["eigen"]["real"], true);
    EXPECT_NEAR(j["eigen"]["values"][0].get<double>(), 2, 1e-12);
    auto r = run_cli({"decompose", "R(90)"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("no real eigenvalues"), std::string::npos) << r.out;
    expect_bad(run_cli({"decompose", "X"}), "unknown transform 'X'");
}

TEST(TransformCli, SolveAffineAndProjective) {
    json a = parse_ok(run_cli({"solve", "0,0->3,1", "1,0->5,1", "1,1->5,3", "--json"}));
    expect_matrix(a["matrix"], {2, 0, 3, 0, 2, 1, 0, 0, 1}, 1e-15);
    EXPECT_EQ(a["kind"], "affine");
    EXPECT_EQ(a["pairs"].size(), 3u);
    json p = parse_ok(run_cli({"solve", "0,0->0,0", "1,0->2,0", "1,1->1.5,1", "0,1->0.5,1", "--json"}));
    EXPECT_EQ(p["kind"], "projective");
    EXPECT_EQ(p["matrix"][2][2], 1.0);
    EXPECT_EQ(p["class"], "projective");
    // check it maps the 4 points, through the tool itself
    std::string expr = "[";
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) expr += p["matrix"][r][c].dump() + (c < 2 ? " " : (r < 2 ? "; " : "]"));
    json img = parse_ok(run_cli({"apply", expr, "1", "1", "--json"}));
    EXPECT_NEAR(img["point"][0].get<double>(), 1.5, 1e-12);
    EXPECT_NEAR(img["point"][1].get<double>(), 1, 1e-12);
    // negative coordinates and expressions in pairs
    json n = parse_ok(run_cli({"solve", "-1,0->1,0", "0,-1->2,-1", "0,0->sqrt(4),atan2(0,1)", "--json"}));
    expect_matrix(n["matrix"], {1, 0, 2, 0, 1, 0, 0, 0, 1}, 1e-15);
    auto h = run_cli({"solve", "0,0->3,1", "1,0->5,1", "1,1->5,3"});
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("affine map from 3 pairs"), std::string::npos);
    EXPECT_NE(h.out.find("[ 2 0 3 ]"), std::string::npos) << h.out;
}

TEST(TransformCli, SolveBadInput) {
    expect_bad(run_cli({"solve", "0,0->1,1", "1,1->2,2"}), "expected 3 pairs (affine) or 4 pairs (projective)");
    expect_bad(run_cli({"solve", "0,0->1,1", "1,1->2,2", "1,0->2,2", "0,1->0,0", "2,2->3,3"}), "got 5");
    expect_bad(run_cli({"solve", "0,0->1,1", "1,1->2,2", "2,2->0,0"}), "source points 1, 2 and 3 are collinear");
    expect_bad(run_cli({"solve", "0,0->1,1", "1,0->2,2", "0,0->0,0"}), "source points 1 and 3 are the same point (0, 0)");
    expect_bad(run_cli({"solve", "0,0->0,0", "1,0->1,0", "1,1->2,0", "0,1->0,1"}), "image points 1, 2 and 3 are collinear");
    expect_bad(run_cli({"solve", "0,0=>1,1", "1,0->2,2", "0,1->0,0"}), "pair 1 \"0,0=>1,1\": expected x,y->u,v");
    expect_bad(run_cli({"solve", "0,0->1", "1,0->2,2", "0,1->0,0"}), "pair 1 \"0,0->1\": the image point needs 2 coordinates");
    expect_bad(run_cli({"solve", "0,0,0->1,1", "1,0->2,2", "0,1->0,0"}), "more than 2 coordinates");
    expect_bad(run_cli({"solve", "0,0->1,1", "1,q->2,2", "0,1->0,0"}), "pair 2 \"1,q->2,2\": source y \"q\": column 1: unknown name 'q'");
}

// ---- extreme inputs (issue 9): no NaN, inf or stray null anywhere, human or JSON ---------------------------
namespace {
// "nan" / "inf" as a word of their own, in any case ("infinity" in a sentence is fine).
bool names_nan_or_inf(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    auto word_at = [&](size_t p, size_t n) {
        return (p == 0 || !std::isalpha(static_cast<unsigned char>(s[p - 1]))) &&
               (p + n >= s.size() || !std::isalpha(static_cast<unsigned char>(s[p + n])));
    };
    for (size_t p = s.find("nan"); p != std::string::npos; p = s.find("nan", p + 1))
        if (word_at(p, 3)) return true;
    for (size_t p = s.find("inf"); p != std::string::npos; p = s.find("inf", p + 1))
        if (word_at(p, 3)) return true;
    return false;
}
// nulls only where the README's JSON schema allows them: "point"/"direction" of apply (one of them), "det" when
// "det_overflows" says so.
void expect_documented_nulls(const json& j, const std::string& where, const std::string& key = "") {
    if (j.is_null()) {
        EXPECT_TRUE(key == "point" || key == "direction" || key == "det") << where << ": null at " << key;
        return;
    }
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (it.key() == "det" && it.value().is_null()) EXPECT_TRUE(j.value("det_overflows", false)) << where;
            expect_documented_nulls(it.value(), where, it.key());
        }
    }
    if (j.is_array())
        for (const auto& v : j) expect_documented_nulls(v, where, key);
}
}  // namespace

TEST(TransformCli, ExtremeInputsNeverShowNanInfOrStrayNull) {
    const std::vector<std::string> vals = {"5e-324", "1e-300", "1e-13", "1e13", "1e300", "-1e300", "1.7e308"};
    int runs = 0, answered = 0;
    for (const auto& a : vals) {
        const std::vector<std::string> exprs = {"S(" + a + ")", "S(" + a + ", 1)", "T(" + a + ", " + a + ")",
                                                "[" + a + " 0 0; 0 " + a + " 0; 0 0 " + a + "]",
                                                "M(" + a + ", 1, 0, 1, " + a + ", 0, 1, 1, 1)", "R(30) S(" + a + ")"};
        std::vector<std::vector<std::string>> cmds;
        for (const auto& e : exprs) {
            for (const char* c : {"eval", "invert", "classify", "decompose"}) cmds.push_back({c, e});
            cmds.push_back({"apply", e, "1", "1"});
            cmds.push_back({"apply", e, "--", a, a, "0"});
        }
        cmds.push_back({"solve", "0,0->0,0", "1,0->" + a + ",0", "0,1->0," + a});
        cmds.push_back({"solve", "0,0->0,0", a + ",0->1,0", a + "," + a + "->1,1", "0," + a + "->0,1"});
        cmds.push_back({"apply", "S(2)", "--", a, a});
        for (auto args : cmds) {
            for (bool js : {false, true}) {
                auto full = args;
                if (js) full.insert(full.begin() + 1, "--json");
                const auto r = run_cli(full);
                ++runs;
                std::string where;
                for (const auto& x : full) where += x + " ";
                ASSERT_TRUE(r.code == 0 || r.code == 2) << where << r.err;
                EXPECT_FALSE(names_nan_or_inf(r.out)) << where << "\n" << r.out;
                EXPECT_FALSE(names_nan_or_inf(r.err)) << where << "\n" << r.err;
                if (r.code == 2) {
                    EXPECT_FALSE(r.err.empty()) << where;
                    continue;
                }
                ++answered;
                if (js) {
                    const json j = json::parse(r.out, nullptr, false);
                    ASSERT_FALSE(j.is_discarded()) << where << r.out;
                    expect_documented_nulls(j, where);
                }
            }
        }
    }
    EXPECT_GT(answered, runs / 2);
}

TEST(TransformCli, IssueNineExamples) {
    for (const char* e : {"T(10000,0)", "S(1e-6)", "S(1e13)"}) EXPECT_EQ(run_cli({"invert", e}).code, 0) << e;
    EXPECT_EQ(parse_ok(run_cli({"classify", "--json", "S(1e6,1)"}))["class"], "linear");
    EXPECT_EQ(parse_ok(run_cli({"classify", "--json", "S(1e10)"}))["class"], "similarity");
    EXPECT_EQ(parse_ok(run_cli({"classify", "--json", "R(30) S(1e10)"}))["class"], "similarity");
    EXPECT_EQ(parse_ok(run_cli({"classify", "--json", "--tol", "1e-5", "S(1e6,1)"}))["class"], "degenerate");
    EXPECT_EQ(parse_ok(run_cli({"invert", "--json", "S(1e8)"}))["invertible"], true);
    EXPECT_NE(run_cli({"apply", "S(1e-13)", "1", "1"}).out.find("(1, 1) -> (1e-13, 1e-13)"), std::string::npos);
    EXPECT_NE(run_cli({"eval", "S(1e-7)"}).out.find("det:       1e-14"), std::string::npos);
    expect_bad(run_cli({"apply", "S(0)", "1", "1", "0"}), "(0, 0, 0)");
    const auto d = run_cli({"decompose", "[5e-324 0 0; 0 5e-324 0; 0 0 5e-324]"});
    EXPECT_EQ(d.code, 0) << d.err;
    EXPECT_NE(d.out.find("SVD:    A = R(0) S(1, 1) R(0)"), std::string::npos) << d.out;
    const auto big = run_cli({"decompose", "S(1e155)"});
    EXPECT_NE(big.out.find("eigen:  1e155 along (1, 0)"), std::string::npos) << big.out;
    const auto s = parse_ok(run_cli({"solve", "--json", "1e6,1e6->0,0", "1000001,1e6->1,0", "1000001,1000001->1,1",
                                     "1e6,1000001->0,1"}));
    EXPECT_EQ(s["invertible"], true);
    EXPECT_EQ(s["class"], "rigid");
}

// The same subcommands on 3D expressions: 4x4 JSON with "matrix" as 4 rows, points X Y Z [W], notes.
TEST(TransformCli, ThreeDExpressionsEvalApplyInvertClassifyDecompose) {
    auto e = run_cli({"eval", "T(1, 2, 3) Rz(90)", "--json"});
    ASSERT_EQ(e.code, 0) << e.err;
    json j = json::parse(e.out);
    ASSERT_EQ(j["matrix"].size(), 4u);
    EXPECT_EQ(j["matrix"][0][3], 1.0);
    EXPECT_EQ(j["matrix"][1][0], 1.0);
    EXPECT_EQ(j["class"], "rigid");
    auto a = run_cli({"apply", "Rz(90)", "1", "0", "0", "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    j = json::parse(a.out);
    EXPECT_NEAR(j["point"][1].get<double>(), 1, 1e-15);
    EXPECT_EQ(j["input"].size(), 4u);
    auto d = run_cli({"apply", "T(5, 0, 0) Rz(90)", "1", "0", "0", "0"});
    ASSERT_EQ(d.code, 0) << d.err;
    EXPECT_NE(d.out.find("a point at infinity in the direction (0, 1, 0)"), std::string::npos) << d.out;
    auto inv = run_cli({"invert", "T(1, 2, 3)", "--json"});
    ASSERT_EQ(inv.code, 0) << inv.err;
    EXPECT_EQ(json::parse(inv.out)["matrix"][2][3], -3.0);
    auto sing = run_cli({"invert", "S(1, 1, 0)"});
    EXPECT_EQ(sing.code, 2);
    EXPECT_NE(sing.err.find("not invertible"), std::string::npos) << sing.err;
    auto c = run_cli({"classify", "Rx(30) S(2)", "--json"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(json::parse(c.out)["class"], "similarity");
    auto dec = run_cli({"decompose", "Rz(30) S(1, 2, 3)", "--json"});
    ASSERT_EQ(dec.code, 0) << dec.err;
    EXPECT_EQ(json::parse(dec.out)["matrix"].size(), 4u);
    // a non-unit quaternion is normalized, with a note
    auto q = run_cli({"eval", "Q(1, 1, 0, 0)", "--json"});
    ASSERT_EQ(q.code, 0) << q.err;
    j = json::parse(q.out);
    ASSERT_TRUE(j.contains("notes"));
    EXPECT_NE(j["notes"][0].get<std::string>().find("is not a unit quaternion"), std::string::npos);
    // a 2D/3D mix names both parts and the column
    expect_bad(run_cli({"eval", "T(1,2) Rz(3)"}), "this mixes 2D and 3D transforms: T(1, 2) (column 1) is 2D and Rz(3) (column 8) is 3D");
    // an "either" expression with 4 coordinates is taken in 3D
    auto s = run_cli({"apply", "S(2)", "1", "1", "1", "1", "--json"});
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_EQ(json::parse(s.out)["point"][2], 2.0);
}
}  // namespace t_transform_cli_test
