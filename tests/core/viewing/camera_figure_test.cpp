// camera_figure_test.cpp — the numbers of #fig=camera: V and P by the gluLookAt / gluPerspective formulas and
// their product, the morph (t = 0: the world, t = 1: inside the cube with the view volume's corners on the
// cube's, straight in between), the pick at the pixel of each object's aim point, bad inputs naming the field,
// and no NaN for wires through the eye plane.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viewing/camera_figure.hpp"
#include "viewing/viewing.hpp"
#include "viewing_test_util.hpp"

namespace t_camera_figure_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;
using nlohmann::json;

namespace {

// A random valid state of the given kind (seeded rng).
CameraFigure random_state(std::mt19937_64& rng, CameraKind kind) {
    std::uniform_real_distribution<double> u(0, 1);
    CameraFigure c;
    c.kind = kind;
    for (;;) {
        c.eye = rand_vec(rng, -8, 8);
        c.target = rand_vec(rng, -2, 2);
        c.up = rand_vec(rng, -1, 1);
        if (glm::length(c.eye - c.target) > 2 && glm::length(glm::cross(glm::normalize(c.eye - c.target), c.up)) > 0.2) break;
    }
    c.fovy = 20 + 120 * u(rng);
    c.aspect = 0.5 + 2 * u(rng);
    c.near = 0.2 + 2 * u(rng);
    c.far = c.near + 1 + 30 * u(rng);
    c.left = -1 - u(rng);
    c.right = 0.5 + u(rng);
    c.bottom = -1 - u(rng);
    c.top = 0.3 + u(rng);
    c.t = u(rng);
    return c;
}

std::string field_of(const CameraFigure& c) {
    const json j = camera_figure(c);
    return j.contains("field") ? j["field"].get<std::string>() : std::string("(none)");
}

}  // namespace

TEST(CameraFigure, MatricesFollowGluLookAtAndGluPerspectiveAndTheProductIsPV) {
    CameraFigure c;   // eye (4, 3, 5), target 0, up y, fovy 60, aspect 1.5, near 1, far 20
    const json j = camera_figure(c);
    ASSERT_FALSE(j.contains("error")) << j;
    expect_clean(j);
    // gluLookAt by hand: w = (eye - target)/|.|, u = up x w / |.|, v = w x u; rows u, v, w with -dot(., eye).
    const Vec3 w = glm::normalize(c.eye - c.target), u = glm::normalize(glm::cross(c.up, w)), v = glm::cross(w, u);
    const Mat4 V = mat_from_rows(j["view"]);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(at(V, 0, k), u[k], 1e-12);
        EXPECT_NEAR(at(V, 1, k), v[k], 1e-12);
        EXPECT_NEAR(at(V, 2, k), w[k], 1e-12);
    }
    EXPECT_NEAR(at(V, 0, 3), -glm::dot(u, c.eye), 1e-12);
    EXPECT_NEAR(at(V, 2, 3), -glm::dot(w, c.eye), 1e-12);
    // gluPerspective: f = cot(fovy / 2).
    const double f = 1 / std::tan(30 * 3.14159265358979323846 / 180), n = 1, F = 20;
    const Mat4 P = mat_from_rows(j["projection"]);
    EXPECT_NEAR(at(P, 0, 0), f / 1.5, 1e-12);
    EXPECT_NEAR(at(P, 1, 1), f, 1e-12);
    EXPECT_NEAR(at(P, 2, 2), (F + n) / (n - F), 1e-12);
    EXPECT_NEAR(at(P, 2, 3), 2 * F * n / (n - F), 1e-12);
    EXPECT_EQ(at(P, 3, 2), -1);
    EXPECT_EQ(at(P, 3, 3), 0);
    EXPECT_LT(max_diff(mat_from_rows(j["product"]), P * V), 1e-12);
    EXPECT_NEAR(j["aspect"].get<double>(), 1.5, 1e-12);
    EXPECT_EQ(j["kind"], "perspective");
    EXPECT_EQ(j["objects"].size(), 4u);
    EXPECT_EQ(j["corners"].size(), 8u);
    EXPECT_EQ(j["edges"].size(), 12u);
}

TEST(CameraFigure, CornersGoToTheCubeCornersForEveryKind) {
    std::mt19937_64 rng(1414);
    for (CameraKind kind : {CameraKind::Perspective, CameraKind::Frustum, CameraKind::Orthographic})
        for (int trial = 0; trial < 40; ++trial) {
            const CameraFigure c = random_state(rng, kind);
            const json j = camera_figure(c);
            ASSERT_FALSE(j.contains("error")) << j;
            const Mat4 pv = mat_from_rows(j["product"]);
            for (int i = 0; i < 8; ++i) {
                const json& p = j["corners"][i];
                const Vec4 clip = pv * Vec4(p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), 1.0);
                ASSERT_GT(clip.w, 0);
                const Vec3 ndc = Vec3(clip) / clip.w;
                EXPECT_NEAR(ndc.x, (i & 1) ? 1 : -1, 1e-9) << camera_kind_name(kind) << " corner " << i;
                EXPECT_NEAR(ndc.y, (i & 2) ? 1 : -1, 1e-9);
                EXPECT_NEAR(ndc.z, (i & 4) ? 1 : -1, 1e-9);
            }
        }
}

TEST(CameraFigure, MorphIsTheWorldAtZeroTheCubeAtOneAndStraightBetween) {
    std::mt19937_64 rng(2718);
    for (CameraKind kind : {CameraKind::Perspective, CameraKind::Frustum, CameraKind::Orthographic})
        for (int trial = 0; trial < 12; ++trial) {
            CameraFigure c = random_state(rng, kind);
            c.t = 0;
            const json j0 = camera_figure(c);
            c.t = 1;
            const json j1 = camera_figure(c);
            c.t = 0.3;
            const json jt = camera_figure(c);
            ASSERT_FALSE(j0.contains("error")) << j0;
            expect_clean(jt);
            const Mat4 pv = mat_from_rows(j0["product"]);
            ASSERT_EQ(j0["morph"].size(), 6u);
            for (size_t g = 0; g < j0["morph"].size(); ++g) {
                const json &s0 = j0["morph"][g]["segments"], &s1 = j1["morph"][g]["segments"], &st = jt["morph"][g]["segments"];
                ASSERT_EQ(s0.size(), s1.size());
                ASSERT_EQ(s0.size(), st.size());
                ASSERT_EQ(s0.size() % 6, 0u);
                for (size_t k = 0; k < s0.size(); k += 3) {
                    // t = 0: a world point, inside the view volume; t = 1: that point's NDC image.
                    const Vec3 p(s0[k].get<double>(), s0[k + 1].get<double>(), s0[k + 2].get<double>());
                    const Vec4 clip = pv * Vec4(p, 1.0);
                    const Vec3 ndc = Vec3(clip) / clip.w;
                    for (int a = 0; a < 3; ++a) {
                        EXPECT_LE(std::fabs(ndc[a]), 1 + 1e-7) << j0["morph"][g]["name"];
                        EXPECT_NEAR(s1[k + a].get<double>(), ndc[a], 1e-7);
                        EXPECT_NEAR(st[k + a].get<double>(), 0.7 * p[a] + 0.3 * ndc[a], 1e-7);
                    }
                }
            }
            // The view volume's group (never clipped): its first piece starts at corner 0, at t = 1 at (-1, -1, -1).
            const json& vol0 = j0["morph"][5];
            EXPECT_EQ(vol0["name"], "view volume");
            EXPECT_EQ(vol0["segments"].size(), 12u * kCameraPieces * 6);
            for (int a = 0; a < 3; ++a) {
                EXPECT_NEAR(vol0["segments"][a].get<double>(), j0["corners"][0][a].get<double>(), 1e-9);
                EXPECT_NEAR(j1["morph"][5]["segments"][a].get<double>(), -1, 1e-9);
            }
        }
}

TEST(CameraFigure, PickAtTheAimPixelOfEachObjectNamesIt) {
    CameraFigure c;
    const double W = 600, H = 400;
    const json j = camera_figure(c);
    const Mat4 pv = mat_from_rows(j["product"]);
    for (const json& o : j["objects"]) {
        const Vec4 clip = pv * Vec4(o["centre"][0].get<double>(), o["centre"][1].get<double>(), o["centre"][2].get<double>(), 1.0);
        const double px = (clip.x / clip.w + 1) / 2 * W, py = H - (clip.y / clip.w + 1) / 2 * H;
        const json p = camera_pick(c, px, py, W, H);
        ASSERT_FALSE(p.contains("error")) << p;
        expect_clean(p);
        ASSERT_FALSE(p["hit"].is_null()) << o["name"];
        EXPECT_EQ(p["hit"]["name"], o["name"]);
        // The hit point lies on the ray from the near point towards the far point.
        const Vec3 a(p["near_point"][0].get<double>(), p["near_point"][1].get<double>(), p["near_point"][2].get<double>());
        const Vec3 b(p["far_point"][0].get<double>(), p["far_point"][1].get<double>(), p["far_point"][2].get<double>());
        const Vec3 h(p["hit"]["point"][0].get<double>(), p["hit"]["point"][1].get<double>(), p["hit"]["point"][2].get<double>());
        EXPECT_LT(glm::length(glm::cross(glm::normalize(b - a), h - a)), 1e-7);
    }
    // The top-right corner of the picture is sky: nothing.
    const json sky = camera_pick(c, W - 1, 1, W, H);
    ASSERT_FALSE(sky.contains("error")) << sky;
    EXPECT_TRUE(sky["hit"].is_null()) << sky;
    // Orthographic: the rays are parallel to the view direction.
    c.kind = CameraKind::Orthographic;
    c.left = -4, c.right = 4, c.bottom = -3, c.top = 3;
    const json o1 = camera_pick(c, 10, 10, W, H), o2 = camera_pick(c, 500, 300, W, H);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(o1["ray"]["direction"][a].get<double>(), o2["ray"]["direction"][a].get<double>(), 1e-12);
}

TEST(CameraFigure, BadInputsAreErrorsNamingTheField) {
    CameraFigure c;
    c.near = 0;
    EXPECT_EQ(field_of(c), "near");
    c.near = -1;
    EXPECT_EQ(field_of(c), "near");
    c = CameraFigure();
    c.fovy = 180;
    EXPECT_EQ(field_of(c), "fovy");
    c.fovy = 0;
    EXPECT_EQ(field_of(c), "fovy");
    c = CameraFigure();
    c.far = 0.5;
    EXPECT_EQ(field_of(c), "far");
    c = CameraFigure();
    c.up = Vec3(-4, -3, -5);   // parallel to the view
    EXPECT_EQ(field_of(c), "up");
    EXPECT_NE(camera_figure(c)["error"].get<std::string>().find("parallel"), std::string::npos);
    c.up = Vec3(0.0);
    EXPECT_EQ(field_of(c), "up");
    c = CameraFigure();
    c.target = c.eye;
    EXPECT_EQ(field_of(c), "target");
    c = CameraFigure();
    c.eye = Vec3(1e9, 0, 0);
    EXPECT_EQ(field_of(c), "eye");
    c = CameraFigure();
    c.kind = CameraKind::Frustum;
    c.right = c.left;
    EXPECT_EQ(field_of(c), "right");
    c.kind = CameraKind::Orthographic;
    EXPECT_EQ(field_of(c), "right");
    c = CameraFigure();
    c.kind = CameraKind::Frustum;
    c.near = 0;
    EXPECT_EQ(field_of(c), "near");
    c.kind = CameraKind::Orthographic;   // glOrtho takes near <= 0
    EXPECT_EQ(field_of(c), "(none)");
    c = CameraFigure();
    c.t = 1.5;
    EXPECT_EQ(field_of(c), "t");
    EXPECT_EQ(camera_figure(json{{"kind", "fisheye"}})["field"], "kind");
    EXPECT_EQ(camera_figure(json{{"eye", {1, 2}}})["field"], "eye");
    EXPECT_EQ(camera_figure(json{{"near", "one"}})["field"], "near");
    EXPECT_EQ(camera_figure(json{{"kind", "orthographic"}, {"eye", {0, 2, 9}}})["kind"], "orthographic");
    EXPECT_EQ(camera_pick(CameraFigure(), -1, 5, 600, 400)["field"], "px");
    EXPECT_EQ(camera_pick(CameraFigure(), 5, 401, 600, 400)["field"], "py");
    EXPECT_EQ(camera_pick(CameraFigure(), 5, 5, 0, 400)["field"], "width");
}

TEST(CameraFigure, NoNaNForWiresThroughTheEyePlaneOrTheEye) {
    // The eye on the ground grid, and inside the letter F: wires run through the eye and its plane.
    for (Vec3 eye : {Vec3(0, 0, 3), Vec3(-0.6, 0.9, 1.6), Vec3(2, 0, 0)})
        for (CameraKind kind : {CameraKind::Perspective, CameraKind::Frustum, CameraKind::Orthographic})
            for (double t : {0.0, 0.5, 1.0}) {
                CameraFigure c;
                c.kind = kind;
                c.eye = eye;
                c.target = Vec3(0, 0, 0);
                if (eye == Vec3(0, 0, 0)) c.target = Vec3(0, 0, -1);
                c.near = kind == CameraKind::Orthographic ? -1 : 0.1;
                c.t = t;
                const json j = camera_figure(c);
                ASSERT_FALSE(j.contains("error")) << j;
                expect_clean(j);
                const json p = camera_pick(c, 300, 200, 600, 400);
                ASSERT_FALSE(p.contains("error")) << p;
                expect_clean(p);
            }
}
}  // namespace t_camera_figure_test
