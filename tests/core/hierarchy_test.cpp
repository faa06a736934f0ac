// hierarchy_test.cpp — the matrix-stack language: parsing (errors with line and column), running (the
// trace of the stack, the draws), the lecture's programs (RPI's sphere, CS184's skeleton), flattening and
// the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "hierarchy.hpp"

namespace t_hierarchy_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::hierarchy;

namespace {
double diff(const Mat4& a, const Mat4& b) {
    double d = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d = std::max(d, std::fabs(at(a, r, c) - at(b, r, c)));
    return d;
}
Trace run_text(const std::string& text, const Params& params = {}) {
    auto p = parse(text);
    EXPECT_TRUE(p) << p.error();
    if (!p) return {};
    auto t = run(*p, params);
    EXPECT_TRUE(t) << t.error();
    return t ? *t : Trace{};
}
// the draws of a part (in program order)
std::vector<Draw> draws_of(const Trace& t, const std::string& part) {
    std::vector<Draw> out;
    for (const Draw& d : t.draws)
        if (d.part == part) out.push_back(d);
    return out;
}
// the skeleton's left-arm draws: [upper_arm, lower_arm, hand] of the arm at +x
std::array<Mat4, 3> left_arm(const Trace& t) {
    // the left arm is the second arm in the program
    return {draws_of(t, "upper_arm")[1].matrix, draws_of(t, "lower_arm")[1].matrix, draws_of(t, "hand")[1].matrix};
}
}  // namespace

TEST(Hierarchy, RpiSphereIsTranslateTimesScale) {
    const Trace t = run_text(rpi_program());
    ASSERT_EQ(t.draws.size(), 1u);
    EXPECT_EQ(t.draws[0].part, "sphere");
    EXPECT_EQ(t.draws[0].line, 4);
    EXPECT_EQ(diff(t.draws[0].matrix, translate3(1, 0.5, 0) * scale3(2)), 0.0);
    // and equals the flattened matrix
    auto f = flatten(t);
    ASSERT_TRUE(f);
    const Trace ft = run_text(print(*f));
    ASSERT_EQ(ft.draws.size(), 1u);
    EXPECT_EQ(diff(ft.draws[0].matrix, t.draws[0].matrix), 0.0);
    EXPECT_EQ(print(*f), "load 2 0 0 1 0 2 0 0.5 0 0 2 0\ndraw sphere\n");
}

TEST(Hierarchy, TraceRecordsTheCurrentMatrixAndTheStack) {
    const Trace t = run_text("translate 1 0 0\npush   # keep it\n  rotz 90\n  draw box\npop\ndraw cube\n");
    ASSERT_EQ(t.steps.size(), 6u);
    EXPECT_EQ(t.steps[0].depth(), 0);
    EXPECT_EQ(t.steps[1].depth(), 1);
    EXPECT_EQ(t.steps[1].line, 2);
    EXPECT_EQ(t.steps[1].text, "push");
    EXPECT_EQ(diff(t.steps[1].stack[0], translate3(1, 0, 0)), 0.0);
    EXPECT_EQ(diff(t.steps[2].current, translate3(1, 0, 0) * rotate_z(Angle::deg(90))), 0.0);
    EXPECT_EQ(t.steps[2].depth(), 1);
    EXPECT_EQ(t.steps[4].depth(), 0);
    EXPECT_EQ(diff(t.steps[4].current, translate3(1, 0, 0)), 0.0);  // pop restores the parent
    ASSERT_EQ(t.draws.size(), 2u);
    EXPECT_EQ(t.draws[0].line, 4);
    EXPECT_EQ(diff(t.draws[1].matrix, translate3(1, 0, 0)), 0.0);
    const nlohmann::json j = hierarchy_json(t);
    ASSERT_EQ(j["steps"].size(), 6u);
    EXPECT_EQ(j["steps"][1]["depth"], 1);
    EXPECT_EQ(j["steps"][1]["statement"], "push");
    ASSERT_EQ(j["steps"][1]["stack"].size(), 1u);
    EXPECT_EQ(j["steps"][1]["stack"][0][0][3], 1.0);
    ASSERT_EQ(j["steps"][2]["matrix"].size(), 4u);
    EXPECT_EQ(j["draws"][0]["part"], "box");
    EXPECT_EQ(j["draws"][0]["line"], 4);
    EXPECT_EQ(j["draws"][0]["matrix"][1][0], 1.0);  // Rz(90): y' = x
}

TEST(Hierarchy, StatementsBuildTheLecturesMatrices) {
    const Trace t = run_text("rotate 90 0 0 5\ndraw box\nrotx 30\nroty -45\nscale 2 3 4\ndraw box\nscale 0.5\ndraw box\n");
    ASSERT_EQ(t.draws.size(), 3u);
    EXPECT_EQ(diff(t.draws[0].matrix, rotate_z(Angle::deg(90))), 0.0);
    const Mat4 m1 = rotate_z(Angle::deg(90)) * rotate_x(Angle::deg(30)) * rotate_y(Angle::deg(-45)) * scale3(2, 3, 4);
    EXPECT_EQ(diff(t.draws[1].matrix, m1), 0.0);
    EXPECT_EQ(diff(t.draws[2].matrix, m1 * scale3(0.5)), 0.0);
}

TEST(Hierarchy, HandIsTheProductAlongTheChain) {
    Params p = skeleton_params();
    p["shoulder_l"] = 30;
    p["elbow_l"] = 45;
    p["wrist_l"] = -20;
    const Trace t = run_text(skeleton_program(), p);
    ASSERT_EQ(draws_of(t, "torso").size(), 1u);
    ASSERT_EQ(draws_of(t, "head").size(), 1u);
    ASSERT_EQ(draws_of(t, "upper_arm").size(), 2u);
    ASSERT_EQ(draws_of(t, "hand").size(), 2u);
    ASSERT_EQ(draws_of(t, "upper_leg").size(), 2u);
    ASSERT_EQ(draws_of(t, "foot").size(), 2u);
    const Mat4 torso = translate3(0, 10, 0);
    const Mat4 shoulder = translate3(2, 3, 0) * rotate_z(Angle::deg(30));
    const Mat4 elbow = translate3(0, -3, 0) * rotate_z(Angle::deg(45));
    const Mat4 wrist = translate3(0, -3, 0) * rotate_z(Angle::deg(-20));
    const auto arm = left_arm(t);
    EXPECT_LE(diff(draws_of(t, "torso")[0].matrix, torso), 0.0);
    EXPECT_LE(diff(arm[0], torso * shoulder), 1e-15);
    EXPECT_LE(diff(arm[1], torso * shoulder * elbow), 1e-14);
    EXPECT_LE(diff(arm[2], torso * shoulder * elbow * wrist), 1e-14);
    // the stack is empty again at the end, and was three deep at the hand
    EXPECT_EQ(t.steps.back().depth(), 0);
    int deepest = 0;
    for (const Step& s : t.steps) deepest = std::max(deepest, s.depth());
    EXPECT_EQ(deepest, 3);
}

TEST(Hierarchy, TurningTheElbowMovesTheHandAndNotTheUpperArm) {
    Params p = skeleton_params();
    const auto before = left_arm(run_text(skeleton_program(), p));
    p["elbow_l"] = 60;
    const Trace turned = run_text(skeleton_program(), p);
    const auto after = left_arm(turned);
    EXPECT_EQ(diff(after[0], before[0]), 0.0);  // the upper arm stays
    EXPECT_GT(diff(after[1], before[1]), 0.5);  // the lower arm turns
    EXPECT_GT(diff(after[2], before[2]), 0.5);  // and carries the hand with it
    // the other arm does not move
    const Trace rest = run_text(skeleton_program(), skeleton_params());
    EXPECT_EQ(diff(draws_of(turned, "hand")[0].matrix, draws_of(rest, "hand")[0].matrix), 0.0);
}

TEST(Hierarchy, EditingOneJointOfTheFlattenedVersionMovesNoChildren) {
    const Trace rest = run_text(skeleton_program(), skeleton_params());
    auto flat = flatten(rest);
    ASSERT_TRUE(flat);
    ASSERT_EQ(flat->statements.size(), 2 * rest.draws.size());
    // the flattened program draws the same matrices
    const Trace same = run_text(print(*flat));
    ASSERT_EQ(same.draws.size(), rest.draws.size());
    for (size_t i = 0; i < rest.draws.size(); ++i) EXPECT_EQ(diff(same.draws[i].matrix, rest.draws[i].matrix), 0.0) << i;
    // turn the left upper arm in the flattened version by editing its load: the lower arm and hand stay put
    size_t upper_l = 0;
    int seen = 0;
    for (size_t i = 0; i < rest.draws.size(); ++i)
        if (rest.draws[i].part == "upper_arm" && seen++ == 1) upper_l = i;
    Program edited = *flat;
    const Mat4 turned = rest.draws[upper_l].matrix * rotate_z(Angle::deg(40));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) edited.statements[2 * upper_l].args[r * 4 + c].value = at(turned, r, c);
    auto et = run(edited, {});
    ASSERT_TRUE(et);
    EXPECT_LE(diff(et->draws[upper_l].matrix, turned), 0.0);
    const auto before = left_arm(rest), after = left_arm(*et);
    EXPECT_GT(diff(after[0], before[0]), 0.5);   // the upper arm moved
    EXPECT_EQ(diff(after[1], before[1]), 0.0);   // its children did not: the flattened scene has none
    EXPECT_EQ(diff(after[2], before[2]), 0.0);
    // in the hierarchy the same turn at the shoulder moves them
    Params p = skeleton_params();
    p["shoulder_l"] = 40;
    const auto hier = left_arm(run_text(skeleton_program(), p));
    EXPECT_LE(diff(hier[0], turned), 1e-14);
    EXPECT_GT(diff(hier[2], before[2]), 0.5);
}

TEST(Hierarchy, ParametersNegationAndComments) {
    const Trace t = run_text("  rotz -a   # turn back\n\n# nothing\r\nrotz a\ndraw box\n", {{"a", 30}});
    ASSERT_EQ(t.steps.size(), 3u);  // blank lines and comments are no statements
    EXPECT_EQ(t.steps[0].line, 1);
    EXPECT_EQ(t.steps[1].line, 4);
    EXPECT_EQ(t.steps[2].line, 5);
    EXPECT_LE(diff(t.draws[0].matrix, Mat4(1.0)), 1e-15);
    EXPECT_EQ(t.steps[0].text, "rotz -a");
}

TEST(Hierarchy, ParseErrorsNameTheLineAndColumn) {
    auto u = parse("push\n  spin 3\n");
    ASSERT_FALSE(u);
    EXPECT_EQ(u.code(), Errc::Syntax);
    EXPECT_EQ(u.column(), 3);
    EXPECT_EQ(u.error().rfind("line 2, column 3: unknown statement \"spin\"", 0), 0u) << u.error();
    auto c = parse("translate 1 2\n");
    ASSERT_FALSE(c);
    EXPECT_EQ(c.code(), Errc::Syntax);
    EXPECT_EQ(c.error(), "line 1, column 1: translate takes 3 numbers (translate x y z), got 2 items");
    auto extra = parse("rotx 1 2\n");
    ASSERT_FALSE(extra);
    EXPECT_EQ(extra.column(), 8);
    auto s2 = parse("scale 1 2\n");
    ASSERT_FALSE(s2);
    EXPECT_NE(s2.error().find("1 or 3 numbers"), std::string::npos);
    auto n = parse("translate 1 2,5 3\n");
    ASSERT_FALSE(n);
    EXPECT_EQ(n.column(), 13);
    EXPECT_EQ(n.error(), "line 1, column 13: expected a number or a joint parameter's name, found \"2,5\"");
    auto big = parse("scale 1e999\n");
    ASSERT_FALSE(big);
    EXPECT_EQ(big.code(), Errc::Range);
    auto part = parse("draw dragon\n");
    ASSERT_FALSE(part);
    EXPECT_EQ(part.code(), Errc::NotFound);
    EXPECT_EQ(part.column(), 6);
    auto nopart = parse("draw\n");
    ASSERT_FALSE(nopart);
    EXPECT_NE(nopart.error().find("draw takes a part's name"), std::string::npos);
    auto popx = parse("pop 3\n");
    ASSERT_FALSE(popx);
    EXPECT_EQ(popx.column(), 5);
}

TEST(Hierarchy, PopTooEarlyIsARunTimeErrorNamingTheLine) {
    auto p = parse("push\npop\n   pop\n");
    ASSERT_TRUE(p);  // it parses: the stack is a run-time thing
    auto t = run(*p);
    ASSERT_FALSE(t);
    EXPECT_EQ(t.code(), Errc::Invalid);
    EXPECT_EQ(t.column(), 4);
    EXPECT_EQ(t.error(), "line 3, column 4: pop with an empty stack: every pop needs a push before it");
}

TEST(Hierarchy, RunTimeErrors) {
    auto missing = run(*parse("draw box\nrotz elbow\n"), {{"knee", 1}});
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.code(), Errc::NotFound);
    EXPECT_EQ(missing.error(), "line 2, column 6: no value for the joint parameter \"elbow\"; known: knee");
    auto nan = run(*parse("rotz a\n"), {{"a", NAN}});
    ASSERT_FALSE(nan);
    EXPECT_EQ(nan.code(), Errc::Invalid);
    auto axis = run(*parse("rotate 30 0 0 0\n"));
    ASSERT_FALSE(axis);
    EXPECT_EQ(axis.error(), "line 1, column 11: the axis (0, 0, 0) has no direction");
    std::string over;
    for (int i = 0; i < 3; ++i) over += "scale 1e200\n";
    auto o = run(*parse(over));
    ASSERT_FALSE(o);
    EXPECT_EQ(o.code(), Errc::Range);
    EXPECT_EQ(o.error().rfind("line 2, column 1:", 0), 0u) << o.error();
}

TEST(Hierarchy, Limits) {
    std::string deep;
    for (int i = 0; i < kMaxStackDepth; ++i) deep += "push\n";
    ASSERT_TRUE(run(*parse(deep)));  // exactly at the limit: fine
    deep += "push\n";
    auto d = run(*parse(deep));
    ASSERT_FALSE(d);
    EXPECT_EQ(d.code(), Errc::Range);
    EXPECT_EQ(d.error().rfind("line " + std::to_string(kMaxStackDepth + 1) + ", column 1: push beyond", 0), 0u) << d.error();
    std::string many;
    for (int i = 0; i < kMaxStatements; ++i) many += "draw box\n";
    auto ok = parse(many);
    ASSERT_TRUE(ok);
    many += "# a comment does not count\n\ndraw box\n";
    auto m = parse(many);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.code(), Errc::Range);
    EXPECT_EQ(m.error().rfind("line " + std::to_string(kMaxStatements + 3) + ",", 0), 0u) << m.error();
    auto f = flatten(*run(*ok));
    ASSERT_FALSE(f);  // 2 statements per draw would pass the limit
    EXPECT_EQ(f.code(), Errc::Budget);
    auto huge = parse(std::string(kMaxProgramBytes + 1, ' '));
    ASSERT_FALSE(huge);
    EXPECT_EQ(huge.code(), Errc::Range);
}

TEST(Hierarchy, AProgramBuiltByHandIsCheckedToo) {
    Program p;
    Statement t;
    t.op = Op::Translate;
    t.line = 7;
    t.args.resize(2);  // translate needs 3
    p.statements.push_back(t);
    auto r = run(p);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.code(), Errc::Invalid);
    EXPECT_EQ(r.error(), "line 7, column 1: a malformed translate statement (translate x y z)");
    Program q;
    Statement d;
    d.op = Op::Draw;
    d.part = "dragon";
    q.statements.push_back(d);
    EXPECT_FALSE(run(q));
}

TEST(Hierarchy, RunJsonForThePage) {
    const auto j = nlohmann::json::parse(run_json(rpi_program()));
    ASSERT_EQ(j["draws"].size(), 1u);
    EXPECT_EQ(j["draws"][0]["matrix"][1][3], 0.5);
    EXPECT_EQ(j["flat"], "load 2 0 0 1 0 2 0 0.5 0 0 2 0\ndraw sphere\n");
    const auto e = nlohmann::json::parse(run_json("push\npop\npop\n"));
    EXPECT_EQ(e["code"], "invalid");
    EXPECT_EQ(e["column"], 1);
    EXPECT_EQ(e["error"], "line 3, column 1: pop with an empty stack: every pop needs a push before it");
    const auto p = nlohmann::json::parse(run_json("rotz elbow_l\ndraw hand\n", "{\"elbow_l\": 90}"));
    EXPECT_EQ(p["draws"][0]["matrix"][1][0], 1.0);
    EXPECT_TRUE(nlohmann::json::parse(run_json("draw box\n", "[1]")).contains("error"));
    EXPECT_TRUE(nlohmann::json::parse(run_json("draw box\n", "{\"a\": \"x\"}")).contains("error"));
}
}  // namespace t_hierarchy_test
