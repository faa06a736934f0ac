// check3d_test.cpp — the 3D worksheet engine (installed for this binary by install3d_env.cpp): each new
// kind's reference passes as cells, each built-in 3D mistake is diagnosed as itself with its headline,
// q ≡ −q, any equivalent Euler triple (also at gimbal lock), a 2D name in a 3D sheet, bad cells named, the
// verdict JSON of the new kinds, and the worked solutions (4x4 products, quaternion products, Euler).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/check.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"
#include "worksheet/solution.hpp"
#include "worksheet/space3d.hpp"
#include "worksheet/validate.hpp"

namespace t_check3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;

namespace {

json sheet(const json& steps, const json& params = json::array()) {
    return {{"id", "t"}, {"title", "t"}, {"section", "t"}, {"space", "3d"}, {"params", params}, {"steps", steps}};
}
json step(const std::string& kind, const json& answer, const json& extra = json::object()) {
    json s = {{"kind", kind}, {"title", "s"}, {"prompt", "p"}, {"answer", answer}};
    for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
    return s;
}
Worksheet load1(const json& st, const json& params = json::array()) {
    Loaded l = load_worksheet(sheet(json::array({st}), params).dump(2));
    EXPECT_TRUE(l.ok()) << (l.problems.empty() ? "" : l.problems[0].message);
    return l.ws;
}
json values(const std::vector<std::string>& v) { return {{"values", v}}; }
json valuesd(const std::vector<double>& v) { return {{"values", v}}; }
std::string diag(const json& r) { return r["diagnosis"].is_object() ? r["diagnosis"]["id"].get<std::string>() : ""; }
std::string headline(const json& r) { return r["diagnosis"].is_object() ? r["diagnosis"]["headline"].get<std::string>() : ""; }
bool correct(const json& r) { return r.value("correct", false); }

const double s2 = std::sqrt(0.5);

}  // namespace

// ---- matrix steps -----------------------------------------------------------------------------------
TEST(Check3d, RxAs3x3CellsAndLeftHanded) {
    Worksheet ws = load1(step("matrix", {{"expr", "Rx(90)"}}, {{"size", 3}, {"mistakes", {"left_handed", "transpose"}}}));
    json ok = check_step(ws, 1, 0, json{{"cells", {{"1", "0", "0"}, {"0", "cos(90)", "-1"}, {"0", "1", "0"}}}});
    EXPECT_TRUE(correct(ok)) << ok.dump();
    json lh = check_step(ws, 1, 0, json{{"cells", {{"1", "0", "0"}, {"0", "0", "1"}, {"0", "-1", "0"}}}});
    EXPECT_EQ(diag(lh), "left_handed") << lh.dump();
    EXPECT_NE(headline(lh).find("left-handed"), std::string::npos);
    EXPECT_NE(std::find(lh["also"].begin(), lh["also"].end(), "transpose"), lh["also"].end()) << lh.dump();
}

TEST(Check3d, Matrix4x4ByDefaultAndNumbersPolicy) {
    Worksheet ws = load1(step("matrix", {{"expr", "T(1, 2, 3) Rz(90)"}}));
    json ok = check_step(ws, 1, 0, json{{"cells", {{"0", "-1", "0", "1"}, {"1", "0", "0", "2"}, {"0", "0", "1", "3"}, {"0", "0", "0", "1"}}}});
    EXPECT_TRUE(correct(ok)) << ok.dump();
    EXPECT_EQ(ok["other_way"]["text"], "T(1, 2, 3) Rz(90)");
    json refused = check_step(ws, 1, 0, json{{"expression", "T(1, 2, 3) Rz(90)"}});
    EXPECT_EQ(refused["status"], "refused") << refused.dump();
}

TEST(Check3d, WrongAxisOrderAndReversedOrder) {
    Worksheet ws = load1(step("matrix", {{"expr", "Rx(90) Ry(90)"}}, {{"size", 3}, {"mistakes", {"wrong_axis_order", "reversed_order"}}}));
    // Ry(90) Rx(90) = [0 1 0; 0 0 -1; -1 0 0]
    json r = check_step(ws, 1, 0, json{{"cells", {{"0", "1", "0"}, {"0", "0", "-1"}, {"-1", "0", "0"}}}});
    EXPECT_FALSE(correct(r));
    EXPECT_EQ(diag(r), "wrong_axis_order") << r.dump();
    EXPECT_EQ(headline(r), "The rotations are in the wrong order");
    EXPECT_NE(std::find(r["also"].begin(), r["also"].end(), "reversed_order"), r["also"].end());
}

TEST(Check3d, IntrinsicExtrinsicOfAnEulerFactor) {
    Worksheet ws = load1(step("matrix", {{"expr", "Euler(XYZ, 30, 40, 50)"}}, {{"size", 3}, {"mistakes", {"intrinsic_extrinsic"}}}));
    auto v = validate_worksheet(ws, sheet(json::array({step("matrix", {{"expr", "Euler(XYZ, 30, 40, 50)"}},
                                                            {{"size", 3}, {"mistakes", {"intrinsic_extrinsic"}}})})).dump(2), 2);
    for (const auto& p : v) ADD_FAILURE() << p.message;
}

TEST(Check3d, TwoDNameInA3dSheetIsALoadErrorWithItsLine) {
    const std::string text = sheet(json::array({step("matrix", {{"expr", "R(30)"}})})).dump(2);
    Loaded l = load_worksheet(text);
    ASSERT_FALSE(l.ok());
    EXPECT_EQ(l.problems[0].line, line_of(text, "/steps/0/answer/expr")) << l.problems[0].message;
    EXPECT_NE(l.problems[0].message.find("2D"), std::string::npos) << l.problems[0].message;
    Loaded t = load_worksheet(sheet(json::array({step("matrix", {{"expr", "T(1, 2)"}})})).dump(2));
    EXPECT_FALSE(t.ok());
    Loaded either = load_worksheet(sheet(json::array({step("matrix", {{"expr", "S(2) I"}})})).dump(2));
    EXPECT_TRUE(either.ok()) << (either.problems.empty() ? "" : either.problems[0].message);
}

TEST(Check3d, BadCellsAreNamed) {
    Worksheet ws = load1(step("matrix", {{"expr", "Rx(90)"}}, {{"size", 3}}));
    json r = check_step(ws, 1, 0, json{{"cells", {{"1", "0", "0"}, {"0", "1/0", "x"}, {"0", "1", "0"}}}});
    EXPECT_EQ(r["status"], "input_error");
    ASSERT_EQ(r["cell_errors"].size(), 2u) << r.dump();
    EXPECT_EQ(r["cell_errors"][0]["message"].get<std::string>().rfind("row 2, column 2", 0), 0u) << r.dump();
    EXPECT_EQ(r["cell_errors"][1]["col"], 2);
    Worksheet q = load1(step("quaternion", {{"quaternion", "Rz(90)"}}));
    json rq = check_step(q, 1, 0, values({"1/0", "0", "0", "1"}));
    EXPECT_EQ(rq["status"], "input_error");
    EXPECT_EQ(rq["cell_errors"][0]["message"].get<std::string>().rfind("w:", 0), 0u) << rq.dump();
    json rt = check_step(q, 1, 0, values({"one", "0", "0", "1"}));
    EXPECT_EQ(rt["status"], "input_error");
    EXPECT_EQ(rt["detail"].get<std::string>().find("nan"), std::string::npos);
}

// ---- points -------------------------------------------------------------------------------------------
TEST(Check3d, PointsDirectionsAndHomogeneous) {
    Worksheet p = load1(step("point", {{"apply", "T(1, 2, 3) Rz(90)"}, {"to", {1, 0, 2}}}, {{"mistakes", {"direction_point"}}}));
    EXPECT_TRUE(correct(check_step(p, 1, 0, json{{"point", {"1", "3", "5"}}})));
    json dp = check_step(p, 1, 0, json{{"point", {"0", "1", "2"}}});
    EXPECT_EQ(diag(dp), "direction_point") << dp.dump();
    Worksheet d = load1(step("point", {{"apply", "T(1, 2, 3) Rz(90)"}, {"to", {1, 0, 2, 0}}}, {{"homogeneous", true}}));
    EXPECT_TRUE(correct(check_step(d, 1, 0, json{{"point", {"0", "2", "4", "0"}}})));   // a positive multiple
    EXPECT_FALSE(correct(check_step(d, 1, 0, json{{"point", {"0", "-1", "-2", "0"}}})));
    Worksheet h = load1(step("point", {{"apply", "I"}, {"to", {64, 12, 30, 2}}}, {{"mistakes", {"no_divide"}}}));
    EXPECT_TRUE(correct(check_step(h, 1, 0, json{{"point", {"32", "6", "15"}}})));
    EXPECT_EQ(diag(check_step(h, 1, 0, json{{"point", {"64", "12", "30"}}})), "no_divide");
    Worksheet hh = load1(step("point", {{"apply", "I"}, {"to", {64, 12, 30, 2}}}, {{"homogeneous", true}}));
    EXPECT_TRUE(correct(check_step(hh, 1, 0, json{{"point", {"32", "6", "15", "1"}}})));
}

// ---- quaternions -----------------------------------------------------------------------------------------
TEST(Check3d, QuaternionUpToSignAndItsMistakes) {
    Worksheet ws = load1(step("quaternion", {{"quaternion", "Rz(90)"}},
                              {{"mistakes", {"xyzw_order", "not_normalized", "conjugate", "half_angle"}}}));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, values({"sqrt(2)/2", "0", "0", "sqrt(2)/2"}))));
    json neg = check_step(ws, 1, 0, values({"-sqrt(2)/2", "0", "0", "-sqrt(2)/2"}));
    EXPECT_TRUE(correct(neg)) << neg.dump();
    EXPECT_EQ(neg["value"]["quaternion"].size(), 4u);
    json xyzw = check_step(ws, 1, 0, valuesd({0, 0, s2, s2}));
    EXPECT_EQ(diag(xyzw), "xyzw_order") << xyzw.dump();
    EXPECT_EQ(headline(xyzw), "The scalar part goes first");
    json nn = check_step(ws, 1, 0, valuesd({1, 0, 0, 1}));
    EXPECT_EQ(diag(nn), "not_normalized") << nn.dump();
    EXPECT_EQ(headline(nn), "Normalize it");
    json cj = check_step(ws, 1, 0, valuesd({s2, 0, 0, -s2}));
    EXPECT_EQ(diag(cj), "conjugate") << cj.dump();
    json ha = check_step(ws, 1, 0, valuesd({0, 0, 0, 1}));
    EXPECT_EQ(diag(ha), "half_angle") << ha.dump();
    EXPECT_TRUE(ha["wrong_values"].is_array());
}

TEST(Check3d, QuaternionOfAProductReversedAndSlerpLong) {
    Worksheet ws = load1(step("quaternion", {{"quaternion", "Rx(90) Rz(90)"}}, {{"mistakes", {"reversed_order"}}}));
    auto v = validate_worksheet(ws, sheet(json::array({step("quaternion", {{"quaternion", "Rx(90) Rz(90)"}},
                                                            {{"mistakes", {"reversed_order"}}})})).dump(2), 1);
    for (const auto& p : v) ADD_FAILURE() << p.message;
    // slerp between Rx(120) and Rx(-120) (both with w > 0, dot < 0): the short way is the half turn Rx(180)
    // at t = 0.5, the long way the identity
    json st = step("quaternion", {{"slerp", {"Rx(120)", "Rx(-120)"}}, {"t", 0.5}}, {{"mistakes", {"slerp_long"}}});
    Worksheet sl = load1(st);
    EXPECT_TRUE(correct(check_step(sl, 1, 0, valuesd({0, 1, 0, 0}))));
    json lng = check_step(sl, 1, 0, valuesd({1, 0, 0, 0}));
    EXPECT_EQ(diag(lng), "slerp_long") << lng.dump();
    for (const auto& p : validate_worksheet(sl, sheet(json::array({st})).dump(2), 1)) ADD_FAILURE() << p.message;
}

// ---- Euler angles ------------------------------------------------------------------------------------------
TEST(Check3d, AnyEquivalentEulerTripleIsRight) {
    Worksheet ws = load1(step("euler", {{"euler", "Rx(30) Ry(40) Rz(50)"}, {"order", "XYZ"}},
                              {{"mistakes", {"intrinsic_extrinsic", "wrong_axis_order", "left_handed", "radians"}}}));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({30, 40, 50}))));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({30 - 180, 180 - 40, 50 - 180}))));   // the second solution
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({390, 40, 50}))));
    json lh = check_step(ws, 1, 0, valuesd({-30, -40, -50}));
    EXPECT_EQ(diag(lh), "left_handed") << lh.dump();
    json rad = check_step(ws, 1, 0, valuesd({30 * M_PI / 180, 40 * M_PI / 180, 50 * M_PI / 180}));
    EXPECT_EQ(diag(rad), "radians") << rad.dump();
    EXPECT_EQ(rad["value"]["order"], "XYZ");
    const std::string text = sheet(json::array({step("euler", {{"euler", "Rx(30) Ry(40) Rz(50)"}, {"order", "XYZ"}},
                                                     {{"mistakes", {"intrinsic_extrinsic", "wrong_axis_order", "left_handed", "radians"}}})})).dump(2);
    for (const auto& p : validate_worksheet(ws, text, 1)) ADD_FAILURE() << p.message;
}

TEST(Check3d, EulerAtGimbalLockTakesTheWholeFamily) {
    Worksheet ws = load1(step("euler", {{"euler", "Rx(20) Ry(90) Rz(10)"}, {"order", "XYZ"}}));
    // at b = 90 only a + c is determined (Rx(a) Ry(90) Rz(c) depends on a + c)
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({20, 90, 10}))));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({30, 90, 0}))));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({0, 90, 30}))));
    EXPECT_FALSE(correct(check_step(ws, 1, 0, valuesd({30, 90, 30}))));
}

TEST(Check3d, ExtrinsicOrderAndIntrinsicExtrinsicMistake) {
    // extrinsic xyz (a, b, c) = Rz(c) Ry(b) Rx(a)
    Worksheet ws = load1(step("euler", {{"euler", "Rz(50) Ry(40) Rx(30)"}, {"order", "xyz"}}));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({30, 40, 50}))));
    // the angles of intrinsic XYZ for the same matrix fit "the same letters in the other case"
    Worksheet in = load1(step("euler", {{"euler", "Rx(30) Ry(40) Rz(50)"}, {"order", "xyz"}}));
    json r = check_step(in, 1, 0, valuesd({30, 40, 50}));
    EXPECT_EQ(diag(r), "intrinsic_extrinsic") << r.dump();
}

// ---- axis-angle, rotation vectors, angles -----------------------------------------------------------------
TEST(Check3d, AxisAngleUpToTheDoubleCover) {
    Worksheet ws = load1(step("axis_angle", {{"axis_angle", "R(120, 1, 1, 1)"}}, {{"mistakes", {"left_handed", "radians"}}}));
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({1, 1, 1, 120}))));     // normalized for the student
    EXPECT_TRUE(correct(check_step(ws, 1, 0, valuesd({-2, -2, -2, -120}))));  // (−k, −a)
    EXPECT_EQ(diag(check_step(ws, 1, 0, valuesd({1, 1, 1, -120}))), "left_handed");
    EXPECT_EQ(diag(check_step(ws, 1, 0, valuesd({1, 1, 1, 120 * M_PI / 180}))), "radians");
    json zero = check_step(ws, 1, 0, valuesd({0, 0, 0, 120}));
    EXPECT_EQ(zero["status"], "input_error") << zero.dump();
    Worksheet id = load1(step("axis_angle", {{"axis_angle", "I"}}));
    EXPECT_TRUE(correct(check_step(id, 1, 0, valuesd({0, 0, 0, 0}))));     // at a = 0 any axis
    EXPECT_TRUE(correct(check_step(id, 1, 0, valuesd({3, -1, 2, 0}))));
    Worksheet rv = load1(step("axis_angle", {{"rotation_vector", "Rz(90)"}}, {{"mistakes", {"left_handed"}}}));
    EXPECT_TRUE(correct(check_step(rv, 1, 0, valuesd({0, 0, 90}))));
    EXPECT_EQ(diag(check_step(rv, 1, 0, valuesd({0, 0, -90}))), "left_handed");
}

TEST(Check3d, AngleOfFromTheTrace) {
    Worksheet ws = load1(step("number", {{"angle_of", "R(120, 0, 0, 1)"}}, {{"mistakes", {"radians", "full_trace"}}}));
    json ok = check_step(ws, 1, 0, values({"120"}));
    EXPECT_TRUE(correct(ok)) << ok.dump();
    EXPECT_EQ(ok["form"], "number");
    EXPECT_EQ(diag(check_step(ws, 1, 0, valuesd({120 * M_PI / 180}))), "radians");
    // tr R = 1 + 2 cos 120 = 0: acos(0 / 2) = 90
    json ft = check_step(ws, 1, 0, values({"90"}));
    EXPECT_EQ(diag(ft), "full_trace") << ft.dump();
    EXPECT_EQ(headline(ft), "Subtract 1 from the trace first");
}

// ---- worked solutions ---------------------------------------------------------------------------------------
TEST(Solution3d, A4x4ProductEntryByEntry) {
    Worksheet ws = load1(step("matrix", {{"expr", "T(1, 2, 3) Rz(90)"}}));
    json s = solution(ws, 1, 0);
    ASSERT_TRUE(s["ok"].get<bool>()) << s.dump();
    ASSERT_EQ(s["products"].size(), 1u);
    EXPECT_EQ(s["products"][0]["entries"].size(), 16u);
    EXPECT_EQ(s["products"][0]["entries"][0]["terms"].size(), 4u);
    EXPECT_EQ(s["answer"]["matrix"].size(), 4u);
}

TEST(Solution3d, AQuaternionProductTermByTerm) {
    Worksheet ws = load1(step("quaternion", {{"quaternion", "Rx(90) Rz(90)"}}));
    json s = solution(ws, 1, 0);
    ASSERT_TRUE(s["ok"].get<bool>()) << s.dump();
    ASSERT_EQ(s["quaternion_products"].size(), 1u);
    const json& t = s["quaternion_products"][0]["terms"];
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[0]["component"], "w");
    EXPECT_NEAR(t[0]["value"].get<double>(), 0.5, 1e-12);   // (c, s, 0, 0)(c, 0, 0, s): w = c² = 1/2
}

TEST(Solution3d, EulerAnglesWithTheFormula) {
    Worksheet ws = load1(step("euler", {{"euler", "Rx(30) Ry(40) Rz(50)"}, {"order", "XYZ"}}));
    json s = solution(ws, 1, 0);
    ASSERT_TRUE(s["ok"].get<bool>()) << s.dump();
    EXPECT_NEAR(s["answer"]["euler"][1].get<double>(), 40, 1e-9);
    ASSERT_GE(s["formula"].size(), 4u);
    EXPECT_EQ(s["formula"][0].get<std::string>().rfind("R = Rx(30) Ry(40) Rz(50)", 0), 0u) << s["formula"].dump();
    EXPECT_NE(s["formula"][1].get<std::string>().find("asin(r13)"), std::string::npos) << s["formula"].dump();
}

// ---- the verdict JSON and the player's fields of the new kinds --------------------------------------
TEST(Verdict3d, NewKindsInTheVerdictJson) {
    Worksheet ws = load1(step("quaternion", {{"quaternion", "Rz(90)"}}));
    json r = check_step(ws, 1, 0, valuesd({s2, 0, 0.5, s2}));
    EXPECT_EQ(r["form"], "quaternion");
    EXPECT_EQ(r["status"], "wrong");
    EXPECT_EQ(r["value"]["quaternion"].size(), 4u);
    EXPECT_EQ(r["wrong_values"], json::array({2})) << r.dump();
    Worksheet e = load1(step("euler", {{"euler", "Rz(90)"}, {"order", "ZYX"}}));
    json re = check_step(e, 1, 0, valuesd({90, 0, 0}));
    EXPECT_EQ(re["form"], "euler");
    EXPECT_EQ(re["value"]["order"], "ZYX");
    EXPECT_TRUE(re["correct"].get<bool>());
    Worksheet a = load1(step("axis_angle", {{"axis_angle", "Rz(90)"}}));
    json ra = check_step(a, 1, 0, valuesd({0, 0, 1, 90}));
    EXPECT_EQ(ra["form"], "axis_angle");
    EXPECT_EQ(ra["value"]["angle"], 90);
    Worksheet n = load1(step("number", {{"angle_of", "Rz(90)"}}));
    json rn = check_step(n, 1, 0, values({"45"}));
    EXPECT_EQ(rn["form"], "number");
    EXPECT_EQ(rn["wrong_values"], json::array({0}));
}

TEST(Verdict3d, ThePlayerGetsTheCellsOfEachKind) {
    json steps = json::array({step("quaternion", {{"quaternion", "Rz(90)"}}), step("euler", {{"euler", "Rz(90)"}, {"order", "xyz"}}),
                              step("matrix", {{"expr", "Rz(90)"}}, {{"size", 3}}), step("point", {{"apply", "Rz(90)"}, {"to", {1, 0, 0}}}),
                              step("matrix", {{"expr", "Rz(90)"}}, {{"prompt", "M = {{matrix: T(1, 2, 3)}}"}})});
    Loaded l = load_worksheet(sheet(steps).dump(2));
    ASSERT_TRUE(l.ok()) << l.problems[0].message;
    json j = instantiate(l.ws, 1);
    ASSERT_TRUE(j["ok"].get<bool>()) << j.dump();
    EXPECT_EQ(j["steps"][0]["cells"], json::array({"w", "x", "y", "z"}));
    EXPECT_EQ(j["steps"][1]["order"], "xyz");
    EXPECT_EQ(j["steps"][2]["size"], 3);
    EXPECT_EQ(j["steps"][3]["dims"], 3);
    EXPECT_EQ(j["steps"][4]["size"], 4);
    EXPECT_EQ(j["steps"][4]["prompt"][1]["matrix"].size(), 4u) << j["steps"][4]["prompt"].dump();
}
}  // namespace t_check3d_test
