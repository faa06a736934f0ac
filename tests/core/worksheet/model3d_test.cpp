// model3d_test.cpp — the 3D schema as the 2D side reads it ("space": "3d", the new kinds and their answers,
// size 4 / 3, the 3D mistake ids) and what a 3D sheet does when the 3D engine is not installed (the 2D
// wasm module's case): every entry point says kNot3dMessage. Needs no 3D code.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/api.hpp"
#include "worksheet/check.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"
#include "worksheet/solution.hpp"
#include "worksheet/space3d.hpp"
#include "worksheet/validate.hpp"

namespace t_model3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;

namespace {

json sheet(const json& steps, const std::string& space = "3d") {
    json doc = {{"id", "t"}, {"title", "t"}, {"section", "t"}, {"steps", steps}};
    if (!space.empty()) doc["space"] = space;
    return doc;
}
json step(const std::string& kind, const json& answer, const json& extra = json::object()) {
    json s = {{"kind", kind}, {"title", "s"}, {"prompt", "p"}, {"answer", answer}};
    for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
    return s;
}
std::string first_problem(const Loaded& l) { return l.problems.empty() ? "" : l.problems[0].message; }

// The engine is uninstalled for the duration of a test (the test binary installs it for the others).
struct Without3d {
    const Engine3d* saved = engine3d();
    Without3d() { set_engine3d(nullptr); }
    ~Without3d() { set_engine3d(saved); }
};

}  // namespace

TEST(Model3d, TheNewKindsLoadInA3dSheet) {
    Without3d off;   // the schema reader needs no 3D code
    json steps = json::array({
        step("quaternion", {{"quaternion", "I"}}, {{"mistakes", {"xyzw_order", "conjugate", "not_normalized"}}}),
        step("quaternion", {{"slerp", {"I", "S(1)"}}, {"t", 0.5}}, {{"mistakes", {"slerp_long"}}}),
        step("euler", {{"euler", "I"}, {"order", "XYZ"}}, {{"mistakes", {"intrinsic_extrinsic", "wrong_axis_order", "left_handed", "radians"}}}),
        step("axis_angle", {{"axis_angle", "I"}}, {{"mistakes", {"left_handed", "radians"}}}),
        step("axis_angle", {{"rotation_vector", "I"}}),
        step("number", {{"angle_of", "I"}}, {{"mistakes", {"radians", "full_trace"}}}),
        step("matrix", {{"expr", "S(2)"}}, {{"size", 3}, {"mistakes", {"left_handed", "wrong_axis_order"}}}),
        step("point", {{"apply", "S(2)"}, {"to", {64, 12, 30, 2}}}, {{"homogeneous", true}}),
    });
    Loaded l = load_worksheet(sheet(steps).dump(2));
    ASSERT_TRUE(l.ok()) << first_problem(l);
    EXPECT_TRUE(l.ws.space3d);
    ASSERT_EQ(l.ws.steps.size(), 8u);
    EXPECT_EQ(l.ws.steps[0].kind, StepKind::Quaternion);
    EXPECT_TRUE(std::holds_alternative<QuaternionAnswer>(l.ws.steps[0].answer));
    EXPECT_TRUE(std::get<QuaternionAnswer>(l.ws.steps[1].answer).slerp_to.has_value());
    EXPECT_EQ(std::get<EulerAnswer>(l.ws.steps[2].answer).order, "XYZ");
    EXPECT_FALSE(std::get<AxisAngleAnswer>(l.ws.steps[3].answer).rotation_vector);
    EXPECT_TRUE(std::get<AxisAngleAnswer>(l.ws.steps[4].answer).rotation_vector);
    EXPECT_TRUE(std::holds_alternative<AngleOfAnswer>(l.ws.steps[5].answer));
    EXPECT_EQ(l.ws.steps[6].size, 3);
    EXPECT_EQ(std::get<ImageAnswer>(l.ws.steps[7].answer).to.size(), 4u);
    EXPECT_EQ(kind_name(StepKind::AxisAngle), "axis_angle");
}

TEST(Model3d, MatrixStepsOf3dSheetsAre4x4ByDefault) {
    Without3d off;
    Loaded l = load_worksheet(sheet(json::array({step("matrix", {{"expr", "S(2)"}})})).dump());
    ASSERT_TRUE(l.ok()) << first_problem(l);
    EXPECT_EQ(l.ws.steps[0].size, 4);
}

TEST(Model3d, SchemaProblemsNameTheirLine) {
    Without3d off;
    // a 3D kind in a 2D sheet
    std::string text = sheet(json::array({step("quaternion", {{"quaternion", "I"}})}), "").dump(2);
    Loaded l = load_worksheet(text);
    ASSERT_FALSE(l.ok());
    EXPECT_NE(first_problem(l).find("3D worksheet"), std::string::npos) << first_problem(l);
    EXPECT_EQ(l.problems[0].line, line_of(text, "/steps/0/kind"));
    // an unknown space
    Loaded s = load_worksheet(sheet(json::array({step("matrix", {{"expr", "I"}})}), "4d").dump(2));
    ASSERT_FALSE(s.ok());
    EXPECT_NE(first_problem(s).find("\"space\""), std::string::npos) << first_problem(s);
    // a bad Euler order, the missing t of a slerp, a kind with the wrong answer form
    for (const json& bad : {step("euler", {{"euler", "I"}, {"order", "XXZ"}}), step("euler", {{"euler", "I"}, {"order", "XyZ"}}),
                            step("quaternion", {{"slerp", {"I", "I"}}}), step("number", {{"quaternion", "I"}}),
                            step("quaternion", {{"quaternion", "I"}}, {{"mistakes", {"no_such_mistake"}}})}) {
        std::string t = sheet(json::array({bad})).dump(2);
        Loaded b = load_worksheet(t);
        EXPECT_FALSE(b.ok()) << bad.dump();
        if (!b.ok()) EXPECT_GT(b.problems[0].line, 1) << first_problem(b);
    }
    // a 3D mistake id in a 2D sheet is unknown there (the 2D list is unchanged)
    Loaded m = load_worksheet(sheet(json::array({step("matrix", {{"expr", "R(30)"}}, {{"mistakes", {"left_handed"}}})}), "").dump(2));
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(first_problem(m).find("xyzw_order"), std::string::npos) << first_problem(m);
}

TEST(Model3d, TwoDSheetsStillRefuseSize4) {
    Loaded l = load_worksheet(sheet(json::array({step("matrix", {{"expr", "S(2)"}}, {{"size", 4}})}), "").dump(2));
    ASSERT_FALSE(l.ok());
    EXPECT_NE(first_problem(l).find("3D worksheet"), std::string::npos) << first_problem(l);
}

TEST(Model3d, WithoutThe3dEngineEveryEntryPointSaysSo) {
    Without3d off;
    const std::string text = sheet(json::array({step("matrix", {{"expr", "S(2)"}})})).dump(2);
    Loaded l = load_worksheet(text);
    ASSERT_TRUE(l.ok()) << first_problem(l);
    json v = check_step(l.ws, 1, 0, json{{"cells", json::array()}});
    EXPECT_FALSE(v["ok"].get<bool>());
    EXPECT_EQ(v["error"], kNot3dMessage);
    json s = solution(l.ws, 1, 0);
    EXPECT_FALSE(s["ok"].get<bool>());
    EXPECT_EQ(s["error"], kNot3dMessage);
    json i = instantiate(l.ws, 1);
    EXPECT_FALSE(i["ok"].get<bool>());
    EXPECT_EQ(i["errors"][0]["message"], kNot3dMessage);
    auto ps = validate_worksheet(l.ws, text, 2);
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_EQ(ps[0].message, kNot3dMessage);
    json h = hints(l.ws, 1, 0);
    EXPECT_FALSE(h["ok"].get<bool>());
}
}  // namespace t_model3d_test
