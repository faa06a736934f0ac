// pipeline_figure_test.cpp — the numbers of #fig=pipeline: each space's geometry is the previous space's times
// that stage's matrix (the divide for NDC), the window coordinates are the viewport of NDC, the traced vertex is
// trace_point's, the view volume lands on the NDC cube, and bad inputs are refused with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viewing/pipeline_figure.hpp"
#include "viewing_test_util.hpp"

namespace t_pipeline_figure_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;
using nlohmann::json;

namespace {
Vec4 h4(const json& p) { return p.size() == 4 ? Vec4(p[0], p[1], p[2], p[3]) : Vec4(p[0], p[1], p[2], 1.0); }
// A random input whose F stays in front of the eye: a random rigid-ish M near the origin, an eye 4..9 away.
PipelineInput random_input(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    PipelineInput in;
    const Mat4 m = translate3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * rotate_y(Angle::deg(360 * u(rng))) *
                   scale3(0.5 + u(rng));
    in.model = to_rows(m);
    for (;;) {
        const Vec3 dir = rand_vec(rng, -1, 1);
        if (glm::length(dir) < 0.3 || std::fabs(glm::normalize(dir).y) > 0.9) continue;
        in.eye = glm::normalize(dir) * (4 + 5 * u(rng));
        break;
    }
    in.target = rand_vec(rng, -0.3, 0.3);
    in.fovy = 30 + 60 * u(rng);
    in.near = 0.5 + u(rng);
    in.far = 15 + 20 * u(rng);
    in.width = std::floor(100 + 900 * u(rng));
    in.height = std::floor(100 + 900 * u(rng));
    in.vertex = static_cast<int>(20 * u(rng)) % 20;
    return in;
}
double diff4(Vec4 a, Vec4 b) { return glm::length(a - b); }
}  // namespace

TEST(PipelineFigure, EachSpaceIsThePreviousTimesItsMatrix) {
    std::mt19937_64 rng(14);
    for (int trial = 0; trial < 40; ++trial) {
        const PipelineInput in = random_input(rng);
        const json j = pipeline_figure(in);
        ASSERT_FALSE(j.contains("error")) << j;
        expect_clean(j);
        ASSERT_TRUE(j["all_in_front"].get<bool>());
        const json& sp = j["spaces"];
        ASSERT_EQ(sp.size(), 6u);
        const Mat4 M = mat_from_rows(sp[1]["matrix"]), V = mat_from_rows(sp[2]["matrix"]), P = mat_from_rows(sp[3]["matrix"]), W = mat_from_rows(sp[5]["matrix"]);
        // the matrices are the viewing core's own
        EXPECT_LT(max_diff(M, from_rows4(in.model)), 1e-15);
        EXPECT_LT(max_diff(V, *look_at(in.eye, in.target, in.up)), 1e-12);
        EXPECT_LT(max_diff(P, *perspective(in.fovy, in.width / in.height, in.near, in.far)), 1e-12);
        EXPECT_LT(max_diff(mat_from_rows(sp[3]["product"]), P * V * M), 1e-9);
        EXPECT_LT(max_diff(mat_from_rows(sp[2]["product"]), V * M), 1e-12);
        const Viewport vp = *make_viewport(0, 0, in.width, in.height);
        for (int i = 0; i < kPipelineVertices; ++i) {
            const Vec4 o = h4(sp[0]["points"][i]), wo = h4(sp[1]["points"][i]), e = h4(sp[2]["points"][i]),
                       c = h4(sp[3]["points"][i]);
            EXPECT_LT(diff4(o, Vec4(pipeline_object()[i], 1.0)), 1e-15);
            EXPECT_LT(diff4(wo, M * o), 1e-12) << "world = M object, vertex " << i;
            EXPECT_LT(diff4(e, V * wo), 1e-12) << "eye = V world";
            EXPECT_LT(diff4(c, P * e), 1e-9) << "clip = P eye";
            const json& n = sp[4]["points"][i];
            const Vec3 ndc(n[0], n[1], n[2]);
            EXPECT_LT(glm::length(ndc - Vec3(c) / c.w), 1e-12) << "ndc = clip.xyz / w";
            const json& win = sp[5]["points"][i];
            const Vec3 wv(win[0], win[1], win[2]);
            EXPECT_LT(glm::length(wv - ndc_to_window(ndc, vp)), 1e-9) << "window = viewport(ndc)";
            EXPECT_LT(glm::length(Vec3(W * Vec4(ndc, 1.0)) - wv), 1e-9) << "window = W (ndc, 1)";
        }
        // the traced vertex is trace_point's
        const auto t = trace_point(Pipeline{M, V, P, vp}, Vec4(pipeline_object()[in.vertex], 1.0));
        ASSERT_TRUE(t.ok());
        const json& tr = j["trace"];
        EXPECT_LT(diff4(h4(tr["stages"][3]["vector"]), t->clip), 1e-12);
        EXPECT_LT(glm::length(Vec3(tr["window"][0], tr["window"][1], tr["window"][2]) - t->window), 1e-12);
        EXPECT_NEAR(tr["canvas_row"].get<double>(), in.height - t->window.y, 1e-9);
    }
}

TEST(PipelineFigure, TheViewVolumeBecomesTheCubeAndTheWindowBox) {
    const json j = pipeline_figure(PipelineInput{});
    ASSERT_FALSE(j.contains("error")) << j;
    const json& sp = j["spaces"];
    const Mat4 Vinv = glm::inverse(mat_from_rows(sp[2]["matrix"])), P = mat_from_rows(sp[3]["matrix"]);
    for (int i = 0; i < 8; ++i) {
        const Vec4 e = h4(sp[2]["volume"]["points"][i]), c = h4(sp[3]["volume"]["points"][i]);
        EXPECT_LT(diff4(h4(sp[1]["volume"]["points"][i]), Vinv * e), 1e-9);
        EXPECT_LT(diff4(c, P * e), 1e-9);
        const Vec3 ndc = Vec3(c) / c.w, cube(sp[4]["volume"]["points"][i][0], sp[4]["volume"]["points"][i][1],
                                           sp[4]["volume"]["points"][i][2]);
        EXPECT_LT(glm::length(ndc - cube), 1e-9) << "frustum corner " << i << " -> cube corner";
        EXPECT_NEAR(std::fabs(cube.x) + std::fabs(cube.y) + std::fabs(cube.z), 3, 0);
    }
    EXPECT_EQ(sp[5]["volume"]["points"][7], json::array({640, 480, 1}));
    EXPECT_EQ(sp[0]["volume"], json(nullptr));
    EXPECT_TRUE(j["all_inside"].get<bool>()) << "the default view shows the whole F";
    EXPECT_EQ(j["object"]["edges"].size(), 30u);
}

TEST(PipelineFigure, AHandWorkedVertex) {
    // M = I, eye (0, 0, 5) looking at the origin, fovy 90, near 1, far 10, a 400 x 300 viewport (aspect 4/3):
    // (1, 1.5, 0) -> eye (1, 1.5, -5) -> clip (0.75, 1.5, 35/9, 5) -> ndc (0.15, 0.3, 7/9) -> window (230, 195, 8/9),
    // canvas row 300 - 195 = 105.
    PipelineInput in;
    in.model = to_rows(Mat4(1.0));
    in.eye = {0, 0, 5};
    in.target = {0, 0, 0};
    in.fovy = 90;
    in.near = 1;
    in.far = 10;
    in.width = 400;
    in.height = 300;
    in.vertex = 8;
    const json j = pipeline_figure(in);
    ASSERT_FALSE(j.contains("error")) << j;
    const json& t = j["trace"];
    const double clip[4] = {0.75, 1.5, 35.0 / 9, 5}, ndc[3] = {0.15, 0.3, 7.0 / 9}, win[3] = {230, 195, 8.0 / 9};
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(t["stages"][3]["vector"][k].get<double>(), clip[k], 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t["ndc"][k].get<double>(), ndc[k], 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t["window"][k].get<double>(), win[k], 1e-9);
    EXPECT_NEAR(t["canvas_row"].get<double>(), 105, 1e-9);
}

TEST(PipelineFigure, APointBehindTheEyeHasNoNdcOrWindow) {
    PipelineInput in;
    in.model = to_rows(translate3(0, 0, 10));   // the F moved behind the eye at z = 6
    const json j = pipeline_figure(in);
    ASSERT_FALSE(j.contains("error")) << j;
    expect_clean(j);
    EXPECT_FALSE(j["all_in_front"].get<bool>());
    EXPECT_EQ(j["spaces"][4]["points"][8], json(nullptr));
    EXPECT_EQ(j["spaces"][5]["points"][8], json(nullptr));
    EXPECT_EQ(j["trace"]["window"], json(nullptr));
    EXPECT_EQ(j["trace"]["canvas_row"], json(nullptr));
}

TEST(PipelineFigure, BadInputsAreNamed) {
    const auto field = [](PipelineInput in) { return pipeline_figure(in).value("field", std::string()); };
    PipelineInput in;
    in.stage = 6;
    EXPECT_EQ(field(in), "stage");
    in = {};
    in.vertex = -1;
    EXPECT_EQ(field(in), "vertex");
    in = {};
    in.model[5] = NAN;
    EXPECT_EQ(field(in), "m");
    EXPECT_EQ(pipeline_figure(in)["index"], 5);
    in = {};
    in.model[14] = 1;
    EXPECT_EQ(field(in), "m");
    in = {};
    in.up = {3 - 0.5, 2 - 0.75, 6};   // parallel to eye - target
    EXPECT_EQ(field(in), "up");
    EXPECT_EQ(pipeline_figure(in)["code"], "degenerate");
    in = {};
    in.target = in.eye;
    EXPECT_NE(field(in), "");
    in = {};
    in.eye.x = 1e9;
    EXPECT_EQ(field(in), "eye");
    in = {};
    in.fovy = 180;
    EXPECT_EQ(field(in), "fovy");
    in = {};
    in.fovy = 0;
    EXPECT_EQ(field(in), "fovy");
    in = {};
    in.near = 0;
    EXPECT_EQ(field(in), "near");
    in = {};
    in.far = 1;   // below near = 2
    EXPECT_EQ(field(in), "far");
    in = {};
    in.width = 10.5;
    EXPECT_EQ(field(in), "width");
    in = {};
    in.height = 10000;
    EXPECT_EQ(field(in), "height");
    EXPECT_FALSE(pipeline_figure(in)["error"].get<std::string>().empty());
}

TEST(PipelineFigure, InputsFromJson) {
    PipelineInput in;
    json err;
    ASSERT_TRUE(pipeline_input_from_json(json{{"fovy", 60}, {"eye", {1, 2, 3}}, {"stage", 3}}, in, err));
    EXPECT_EQ(in.fovy, 60);
    EXPECT_EQ(in.eye, Vec3(1, 2, 3));
    EXPECT_EQ(in.stage, 3);
    EXPECT_EQ(in.near, PipelineInput{}.near);   // missing keys keep the default
    EXPECT_FALSE(pipeline_input_from_json(json{{"near", "two"}}, in, err));
    EXPECT_EQ(err["field"], "near");
    EXPECT_FALSE(pipeline_input_from_json(json{{"m", {1, 2, 3}}}, in, err));
    EXPECT_EQ(err["field"], "m");
    EXPECT_FALSE(pipeline_input_from_json(json{{"vertex", 1.5}}, in, err));
    EXPECT_EQ(err["field"], "vertex");
    EXPECT_FALSE(pipeline_input_from_json(json::array(), in, err));
}
}  // namespace t_pipeline_figure_test
