// figure3d_viewing_test.cpp — the viewing step figures (figure3d.hpp: projection3d, camera3d): the camera the core
// gives the page for camera3d (the eye, its axes, V⁻¹, (P V)⁻¹ and the frustum's corners, far pulled in), worked
// by hand for the picking sheet's variant 1; the projection3d eye and plane; a bad field named by the validator
// with its line; and every step of the projection, camera and picking sheets has a viewing figure that evaluates.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/figure3d.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"
#include "worksheet/validate.hpp"

namespace t_figure3d_viewing_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl;
using namespace tl::ws;

namespace {

std::string text_of(const std::string& id) {
    std::ifstream f(std::string(TL_SOURCE_DIR) + "/worksheets/" + id + ".json");
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

json figure_of(const std::string& id, const std::string& step, std::uint32_t variant = 1) {
    Loaded l = load_worksheet(text_of(id));
    EXPECT_TRUE(l.ok()) << id;
    auto p = variant_params(l.ws, variant);
    EXPECT_TRUE(p.ok());
    for (const auto& st : l.ws.steps)
        if (st.id == step) {
            auto r = figure_data3d(l.ws, st, *p);
            EXPECT_TRUE(r.ok()) << r.error();
            return r.ok() ? *r : json();
        }
    ADD_FAILURE() << "no step " << step;
    return json();
}

void expect_vec(const json& got, std::vector<double> want, const std::string& what) {
    ASSERT_TRUE(got.is_array() && got.size() == want.size()) << what << ": " << got.dump();
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i].get<double>(), want[i], 1e-9) << what << " [" << i << "]";
}

std::vector<double> apply(const json& rows, std::vector<double> p) {
    std::vector<double> out(4, 0.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r] += rows[r][c].get<double>() * p[c];
    return out;
}

std::string sheet(const json& figure) {
    json st = {{"kind", "point"}, {"id", "cam"}, {"title", "s"}, {"prompt", "p"},
               {"answer", {{"apply", "lookat(3, 1, 4, 0, 1, 0, 0, 1, 0)"}, {"to", {0, 1, 0}}}}, {"figure", figure}};
    json ws = {{"id", "t"}, {"title", "t"}, {"section", "t"}, {"space", "3d"},
               {"params", {{{"name", "n"}, {"lecture", 2}, {"choices", {2, 3}}}}}, {"steps", {st}}};
    return ws.dump(2);
}

int line_with(const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    std::string s;
    for (int n = 1; std::getline(in, s); ++n)
        if (s.find(needle) != std::string::npos) return n;
    return 0;
}

}  // namespace

// picking.json variant 1: eye (3, 1, 4) looking at (0, 1, 0); fovy 90, aspect 2, near 2, far 10.
// u = (0.8, 0, -0.6), v = (0, 1, 0), w = (0.6, 0, 0.8); the near rectangle's half sizes are 4 x 2.
TEST(Figure3dViewing, CameraOfThePickingSheet) {
    const json f = figure_of("picking", "near-point");
    ASSERT_EQ(f["figure"], "camera3d");
    const json& c = f["camera"];
    expect_vec(c["eye"], {3, 1, 4}, "eye");
    expect_vec(c["u"], {0.8, 0, -0.6}, "u");
    expect_vec(c["v"], {0, 1, 0}, "v");
    expect_vec(c["w"], {0.6, 0, 0.8}, "w");
    // the near corner (1, 1) in NDC is the camera point (4, 2, -2): eye + 4u + 2v - 2w
    expect_vec(c["near"][2], {5, 3, 0}, "near top right");
    expect_vec(c["near"][0], {3 - 3.2 - 1.2, -1, 4 + 2.4 - 1.6}, "near bottom left");
    // far (camera (20, 10, -10), 24.5 from the eye) is pulled in to 1.6 x |target - eye| = 8, along the same edge
    std::vector<double> fe(3), ne(3);
    double lf = 0, dotp = 0, ln = 0;
    for (int i = 0; i < 3; ++i) {
        fe[i] = c["far"][2][i].get<double>() - c["eye"][i].get<double>();
        ne[i] = c["near"][2][i].get<double>() - c["eye"][i].get<double>();
        lf += fe[i] * fe[i]; ln += ne[i] * ne[i]; dotp += fe[i] * ne[i];
    }
    EXPECT_NEAR(std::sqrt(lf), kFigureFrustumReach * 5, 1e-9);
    EXPECT_NEAR(dotp / std::sqrt(lf * ln), 1, 1e-12) << "the far corner is on the frustum's edge";
    // (P V)⁻¹ takes the pixel's NDC point (0.5, 0.5, -1) to the near point worked in viewing_sheets_test
    const auto h = apply(c["ndc_to_world"], {0.5, 0.5, -1, 1});
    EXPECT_NEAR(h[0] / h[3], 3.4, 1e-9);
    EXPECT_NEAR(h[1] / h[3], 2, 1e-9);
    EXPECT_NEAR(h[2] / h[3], 1.2, 1e-9);
    const auto e = apply(c["to_world"], {0, 0, 0, 1});
    EXPECT_NEAR(e[0], 3, 1e-12);
    EXPECT_EQ(f["space"], "ndc");
    EXPECT_EQ(f["answer"], "world");
    // the screen step gives the viewport the window answer is read with
    const json s = figure_of("camera", "screen");
    expect_vec(s["viewport"], {800, 600}, "viewport");
    EXPECT_EQ(s["answer"], "window");
}

TEST(Figure3dViewing, ProjectionFigureEyeAndPlane) {
    const json a = figure_of("projection", "pa-of-d");   // d = 2: the eye at (0, 0, -2), the image plane z = 0
    ASSERT_EQ(a["figure"], "projection3d");
    expect_vec(a["eye"], {0, 0, -2}, "eye");
    EXPECT_DOUBLE_EQ(a["plane"].get<double>(), 0);
    expect_vec(a["mark"], {4, 2, 2}, "mark");
    EXPECT_DOUBLE_EQ(a["matrices"]["m"][3][2].get<double>(), 0.5);
    const json p = figure_of("projection", "project-point");
    EXPECT_DOUBLE_EQ(p["plane"].get<double>(), 2);
    EXPECT_FALSE(figure_of("projection", "po").contains("eye")) << "orthographic: no eye";
}

TEST(Figure3dViewing, ValidatorNamesABadViewingFigureField) {
    const json cam = {{"figure", "camera3d"}, {"view", "lookat(3, 1, 4, 0, 1, 0, 0, 1, 0)"}, {"projection", "perspective(90, 2, n, 10)"}};
    auto with = [&](json f, const std::string& k, const json& v) { f[k] = v; return f; };
    json no_proj = cam;
    no_proj.erase("projection");
    struct Case { json figure; std::string field, needle; int below = 0; };
    const std::vector<Case> cases = {
        {no_proj, "figure.projection: the figure camera3d needs \"projection\"", "\"figure\": {"},
        {with(cam, "space", "screen"), "figure.space: must be one of world, camera, ndc", "\"space\": \"screen\""},
        {with(cam, "answer", "window"), "figure.answer: an answer in window coordinates needs", "\"answer\": \"window\""},
        {with(cam, "viewport", json::array({800, 0})), "figure.viewport.1: 0 is outside", "\"viewport\"", 2},   // its second item's line
        {with(cam, "view", "S(0, 1, 1)"), "figure.view: the view matrix has no inverse", "\"view\""},
        {with(cam, "projection", "Po"), "figure.projection: P V has no inverse", "\"projection\""},
        {{{"figure", "projection3d"}, {"m", "P(n)"}, {"plane", "n"}, {"eye", json::array({0, 0})}}, "figure.eye: must be three coordinates", "\"eye\""},
        {{{"figure", "projection3d"}, {"m", "P(n)"}}, "figure.plane: the figure projection3d needs \"plane\"", "\"figure\": {"},
    };
    for (const auto& c : cases) {
        const std::string text = sheet(c.figure);
        Loaded l = load_worksheet(text);
        ASSERT_TRUE(l.ok()) << c.figure.dump() << ": " << (l.problems.empty() ? "" : l.problems[0].message);
        auto ps = validate_worksheet(l.ws, text, 2);
        bool found = false;
        for (const auto& p : ps)
            if (p.message.find(c.field) == 0) {
                found = true;
                if (c.needle != "\"figure\": {") EXPECT_EQ(p.line, line_with(text, c.needle) + c.below) << p.message;
            }
        EXPECT_TRUE(found) << c.field << " in " << (ps.empty() ? std::string("no problem") : problem_text(ps[0]));
    }
    // good fields: no problem
    const std::string good = sheet(with(with(cam, "space", "world"), "answer", "camera"));
    Loaded l = load_worksheet(good);
    ASSERT_TRUE(l.ok());
    for (const auto& p : validate_worksheet(l.ws, good, 2)) ADD_FAILURE() << problem_text(p);
}

TEST(Figure3dViewing, EveryViewingStepHasAViewingFigure) {
    for (const char* id : {"projection", "camera", "picking"}) {
        Loaded l = load_worksheet(text_of(id));
        ASSERT_TRUE(l.ok()) << id;
        for (std::uint32_t v = 1; v <= 4; ++v) {
            auto p = variant_params(l.ws, v);
            ASSERT_TRUE(p.ok()) << id;
            for (const auto& st : l.ws.steps) {
                auto r = figure_data3d(l.ws, st, *p);
                ASSERT_TRUE(r.ok()) << id << " " << st.id << ": " << r.error();
                const std::string name = (*r)["figure"].is_string() ? (*r)["figure"].get<std::string>() : "";
                EXPECT_TRUE(name == "projection3d" || name == "camera3d") << id << " " << st.id << ": " << name;
                if (name == "camera3d") EXPECT_EQ((*r)["camera"]["near"].size(), 4u) << id << " " << st.id;
            }
        }
    }
}
}  // namespace t_figure3d_viewing_test
