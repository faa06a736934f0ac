// figure3d_test.cpp — the figures of 3D worksheet steps (figure3d.hpp): every key evaluated (matrices, the
// mark, a skeleton pose, slerp's t) in the variant, and a bad figure field reported by the validator with its
// step, its field and its line; the six 3D sheets' figures validate.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/figure3d.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"
#include "worksheet/validate.hpp"

namespace t_figure3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;

namespace {

std::string sheet(const json& figure) {
    json st = {{"kind", "matrix"}, {"id", "arm"}, {"title", "s"}, {"prompt", "p"}, {"size", 4},
               {"answer", {{"expr", "T(0,10,0) Rz(sh)"}}}, {"figure", figure}};
    json ws = {{"id", "t"}, {"title", "t"}, {"section", "t"}, {"space", "3d"},
               {"params", {{{"name", "sh"}, {"lecture", 30}, {"choices", {30, 60}}}}}, {"steps", {st}}};
    return ws.dump(2);
}

std::vector<Problem> problems(const std::string& text) {
    Loaded l = load_worksheet(text);
    EXPECT_TRUE(l.ok()) << (l.problems.empty() ? "" : l.problems[0].message);
    if (!l.ok()) return l.problems;
    return validate_worksheet(l.ws, text, 2);
}

int line_with(const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    std::string s;
    for (int n = 1; std::getline(in, s); ++n)
        if (s.find(needle) != std::string::npos) return n;
    return 0;
}

}  // namespace

TEST(Figure3d, EvaluatesMatricesPoseAndMark) {
    const std::string text = sheet({{"figure", "skeleton3d"}, {"m", "T(0,10,0) Rz(sh)"}, {"pose", {{"shoulder_r", "sh + 5"}}}});
    Loaded l = load_worksheet(text);
    ASSERT_TRUE(l.ok());
    auto p = variant_params(l.ws, 1);
    ASSERT_TRUE(p.ok());
    auto r = figure_data3d(l.ws, l.ws.steps[0], *p);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ((*r)["figure"], "skeleton3d");
    EXPECT_DOUBLE_EQ((*r)["pose"]["shoulder_r"].get<double>(), 35);
    EXPECT_NEAR((*r)["matrices"]["m"][0][0].get<double>(), std::cos(30 * M_PI / 180), 1e-12);
    EXPECT_DOUBLE_EQ((*r)["matrices"]["m"][1][3].get<double>(), 10);
    // the player's API: the same numbers as JSON text
    json j = json::parse(ws_figure3d(text, 1, 0));
    EXPECT_TRUE(j["ok"].get<bool>()) << j.dump();
    EXPECT_DOUBLE_EQ(j["pose"]["shoulder_r"].get<double>(), 35);
    EXPECT_FALSE(json::parse(ws_figure3d(text, 1, 3))["ok"].get<bool>());
    // slerp's t defaults to 1/2; a mark is three numbers over the parameters
    const std::string s2 = sheet({{"figure", "rodrigues3d"}, {"m", "R(sh, 0, 0, 1)"}, {"mark", {"sh / 30", 0, 1}}});
    json k = json::parse(ws_figure3d(s2, 1, 0));
    ASSERT_TRUE(k["ok"].get<bool>()) << k.dump();
    EXPECT_EQ(k["mark"], json({1.0, 0.0, 1.0}));
}

TEST(Figure3d, ValidatorNamesTheStepAndFieldOfABadFigureField) {
    struct Case { json figure; std::string field, needle; };
    const std::vector<Case> cases = {
        {{{"figure", "skeleton3d"}, {"m", "Rz(sh)"}, {"pose", {{"elbow", "sh"}}}}, "figure.pose.elbow: not a joint", "\"elbow\""},
        {{{"figure", "skeleton3d"}, {"m", "Rz(sh)"}, {"pose", {{"elbow_r", "sh * 10"}}}}, "figure.pose.elbow_r: 300° is outside ±180°", "\"elbow_r\""},
        {{{"figure", "skeleton3d"}, {"m", "Rz(sh)"}, {"pose", {{"elbow_r", "sh +"}}}}, "figure.pose.elbow_r: ", "\"elbow_r\""},
        {{{"figure", "slerp3d"}, {"first", "Rz(sh)"}, {"then", "Rx(sh)"}, {"t", 2}}, "figure.t: 2 is outside 0…1", "\"t\": 2"},
        {{{"figure", "rotation3d"}, {"m", "Rz(sh)"}, {"colour", "red"}}, "figure.colour: not a key of the figure rotation3d", "\"colour\""},
        {{{"figure", "rotation3d"}}, "figure.m: the figure rotation3d needs \"m\"", "\"figure\": {"},
    };
    for (const auto& c : cases) {
        const std::string text = sheet(c.figure);
        auto ps = problems(text);
        ASSERT_FALSE(ps.empty()) << c.figure.dump();
        bool found = false;
        for (const auto& p : ps)
            if (p.message.find(c.field) == 0) {
                found = true;
                EXPECT_EQ(p.where, "step 1 (\"arm\"), ") << p.message;
                EXPECT_EQ(p.line, line_with(text, c.needle)) << p.message;
            }
        EXPECT_TRUE(found) << c.field << " in " << problem_text(ps[0]);
    }
    // the same figure with good fields has no problem
    EXPECT_TRUE(problems(sheet({{"figure", "skeleton3d"}, {"m", "T(0,10,0) Rz(sh)"}, {"pose", {{"shoulder_r", "sh"}}}})).empty());
}

TEST(Figure3d, TheSixSheetsGiveEveryStepAFigure) {
    for (const char* id : {"3d-basics", "euler-angles", "rodrigues", "exponential-map", "quaternions", "hierarchy"}) {
        std::ifstream f(std::string(TL_SOURCE_DIR) + "/worksheets/" + id + ".json");
        std::stringstream ss;
        ss << f.rdbuf();
        Loaded l = load_worksheet(ss.str());
        ASSERT_TRUE(l.ok()) << id;
        for (std::uint32_t v = 1; v <= 3; ++v) {
            auto p = variant_params(l.ws, v);
            ASSERT_TRUE(p.ok()) << id;
            for (const auto& st : l.ws.steps) {
                auto r = figure_data3d(l.ws, st, *p);
                ASSERT_TRUE(r.ok()) << id << " " << st.id << ": " << r.error();
                EXPECT_TRUE(is_figure3d((*r)["figure"].is_string() ? (*r)["figure"].get<std::string>() : "")) << id << " " << st.id;
            }
        }
    }
}
}  // namespace t_figure3d_test
