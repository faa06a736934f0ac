// viewing_sheets_test.cpp — the projection, camera and picking worksheets (worksheets/projection.json, camera.json,
// picking.json)
// played step by step in variant 1 with answers worked out by hand here (not by the engine): the right answer
// is accepted, each of the mistakes is named (forgetting the divide, tan(fovy), fovy in radians, the
// near/far sign, row- vs column-major, the inverted view matrix, the inverted aspect), and typing the tool's
// own name (P(2), Po, lookat(...), perspective(...)) where a step asks for the matrix is refused, not wrong.
// picking.json adds unprojecting (the near point instead of the far one, y read as a canvas row, the divide,
// V instead of V⁻¹, the reversed ray, the missing aspect) and the horizon (the view direction's vanishing point).
// Then the three sheets validate over 6 variants.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "worksheet/check.hpp"
#include "ws_test_util.hpp"
#include "worksheet/model.hpp"
#include "worksheet/validate.hpp"

namespace t_viewing_sheets_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using namespace tl::ws;
using namespace tl::ws::test;

namespace {

int step_of(const Worksheet& ws, const std::string& id) {
    for (size_t k = 0; k < ws.steps.size(); ++k)
        if (ws.steps[k].id == id) return static_cast<int>(k);
    ADD_FAILURE() << "no step " << id;
    return 0;
}
using Rows = std::vector<std::vector<std::string>>;
json point(const std::vector<std::string>& p) { return {{"point", p}}; }
json expr(const std::string& e) { return {{"expression", e}}; }

struct Play {
    Worksheet ws;
    int step;
    json check(const json& answer) const { return check_step(ws, 1, step, answer); }
    void right(const json& answer) const {
        const json r = check(answer);
        EXPECT_EQ(r["status"], "correct") << ws.steps[step].id << ": " << answer.dump() << " -> " << r.dump();
    }
    void mistake(const json& answer, const std::string& id) const {
        const json r = check(answer);
        EXPECT_EQ(r["status"], "wrong") << ws.steps[step].id << ": " << r.dump();
        EXPECT_EQ(diag(r), id) << ws.steps[step].id << ": " << answer.dump() << " -> " << r.dump();
    }
    void refused(const std::string& e) const {
        const json r = check(expr(e));
        EXPECT_EQ(r["status"], "refused") << ws.steps[step].id << ": " << e << " -> " << r.dump();
        EXPECT_EQ(r.value("counts_as_attempt", true), false) << r.dump();
    }
};
Play at(const std::string& sheet_id, const std::string& step_id) {
    Play p{sheet(sheet_id), 0};
    p.step = step_of(p.ws, step_id);
    return p;
}

}  // namespace

// ---- projection.json, variant 1: d = 2, p = (3, 2, 4), a = (4, 2, 2), direction (1, 1, 4) -------------------
TEST(ProjectionSheet, PofD) {
    const Play p = at("projection", "p-of-d");
    p.right(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "0"}, {"0", "0", "1/2", "0"}}));
    p.right(cells({{"2", "0", "0", "0"}, {"0", "2", "0", "0"}, {"0", "0", "2", "0"}, {"0", "0", "1", "0"}}));   // 2 P(2)
    p.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "1/2"}, {"0", "0", "0", "0"}}), "transpose");
    p.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "0"}, {"0", "0", "2", "0"}}), "d_not_inverse");
    p.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "0", "0"}, {"0", "0", "1/2", "1"}}), "eye_at_minus_d");
    p.refused("P(2)");
}

TEST(ProjectionSheet, ProjectAPointAndTheDivide) {
    const Play p = at("projection", "project-point");
    p.right(point({"1.5", "1", "2"}));          // (3, 2, 4, 2) / 2
    p.mistake(point({"3", "2", "4"}), "no_divide");
    p.mistake(point({"1", "2/3", "0"}), "eye_at_minus_d");   // Pa(2): (3, 2, 0, 3)
}

TEST(ProjectionSheet, AlternateForm) {
    const Play m = at("projection", "pa-of-d");
    m.right(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "0", "0"}, {"0", "0", "0.5", "1"}}));
    m.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "0"}, {"0", "0", "0.5", "0"}}), "eye_at_origin");
    m.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "0"}, {"0", "0", "0.5", "1"}}), "kept_z");
    m.refused("Pa(2)");
    const Play p = at("projection", "project-alternate");
    p.right(point({"2", "1", "0"}));            // (4, 2, 0, 2) / 2
    p.mistake(point({"4", "2", "0"}), "no_divide");
    p.mistake(point({"4", "2", "2"}), "eye_at_origin");
}

TEST(ProjectionSheet, TheLimitIsOrthographic) {
    const Play c = at("projection", "limit");
    EXPECT_EQ(c.check(json{{"choice", json::array({"ortho"})}})["status"], "correct") << c.check(json{{"choice", json::array({"ortho"})}}).dump();
    EXPECT_EQ(c.check(json{{"choice", json::array({"identity"})}})["status"], "wrong");
    const Play p = at("projection", "po");
    p.right(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "0", "0"}, {"0", "0", "0", "1"}}));
    p.mistake(cells({{"1", "0", "0", "0"}, {"0", "1", "0", "0"}, {"0", "0", "1", "0"}, {"0", "0", "0", "1"}}), "kept_z");
    p.refused("Po");
    p.refused("Pa(1000000)");
}

TEST(ProjectionSheet, VanishingPoint) {
    const Play p = at("projection", "vanishing");
    p.right(point({"0.5", "0.5", "2"}));        // (1, 1, 4, 2) / 2
    p.mistake(point({"1", "1", "4"}), "no_divide");
}

// ---- camera.json, variant 1: eye (3, 1, 4), target (0, 1, 0), up y; fovy 60, aspect 1.5, near 2, far 10 ------
// w = (0.6, 0, 0.8), u = (0.8, 0, -0.6), v = (0, 1, 0); V = [u; v; w] T(-eye).
TEST(CameraSheet, ViewMatrixAndItsInverse) {
    const Play p = at("camera", "view-matrix");
    p.right(cells({{"0.8", "0", "-0.6", "0"}, {"0", "1", "0", "-1"}, {"0.6", "0", "0.8", "-5"}, {"0", "0", "0", "1"}}));
    // camera -> world: u, v, w as columns and the eye as translation
    p.mistake(cells({{"0.8", "0", "0.6", "3"}, {"0", "1", "0", "1"}, {"-0.6", "0", "0.8", "4"}, {"0", "0", "0", "1"}}), "inverse");
    // row-major read as column-major
    p.mistake(cells({{"0.8", "0", "0.6", "0"}, {"0", "1", "0", "0"}, {"-0.6", "0", "0.8", "0"}, {"0", "-1", "-5", "1"}}), "transpose");
    p.refused("lookat(3, 1, 4, 0, 1, 0, 0, 1, 0)");
    const Play t = at("camera", "target");
    t.right(point({"0", "0", "-5"}));
    t.mistake(point({"3", "2", "4"}), "camera_to_world");
}

TEST(CameraSheet, PerspectiveMatrixAndItsSlips) {
    const Play p = at("camera", "perspective");
    auto persp = [](const std::string& sx, const std::string& sy, const std::string& zz, const std::string& wz) {
        return cells({{sx, "0", "0", "0"}, {"0", sy, "0", "0"}, {"0", "0", zz, "-5"}, {"0", "0", wz, "0"}});
    };
    p.right(persp("1/(1.5*tan(30))", "1/tan(30)", "-1.5", "-1"));
    p.mistake(persp("1/(1.5*tan(60))", "1/tan(60)", "-1.5", "-1"), "tan_fovy");
    p.mistake(persp("1/(1.5*tan(30*180/pi))", "1/tan(30*180/pi)", "-1.5", "-1"), "fovy_radians");
    p.mistake(persp("1.5/tan(30)", "1/tan(30)", "-1.5", "-1"), "aspect_inverted");
    p.mistake(persp("1/(1.5*tan(30))", "1/tan(30)", "1.5", "1"), "near_far_sign");
    p.mistake(cells({{"1/(1.5*tan(30))", "0", "0", "0"}, {"0", "1/tan(30)", "0", "0"}, {"0", "0", "-1.5", "-1"}, {"0", "0", "-5", "0"}}),
              "transpose");
    p.refused("perspective(60, 1.5, 2, 10)");
    p.refused("frustum(-2*tan(30)*1.5, 2*tan(30)*1.5, -2*tan(30), 2*tan(30), 2, 10)");
}

TEST(CameraSheet, CornerNdcScreen) {
    const Play c = at("camera", "corner");
    c.right(point({"1", "1", "-1"}));
    c.mistake(point({"2", "2", "-2"}), "no_divide");               // w = n = 2
    const Play n = at("camera", "ndc");
    // (1, 1, -4): clip (k/1.5, k, -1.5 * -4 - 5, 4) = (1.1547, 1.7321, 1, 4)
    n.right(point({"1/(4*1.5*tan(30))", "1/(4*tan(30))", "0.25"}));
    n.mistake(point({"1/(1.5*tan(30))", "1/tan(30)", "1"}), "no_divide");
    const Play s = at("camera", "screen");
    // 800 x 600: x = (x_ndc + 1) 400, y = (y_ndc + 1) 300, depth (0.25 + 1)/2
    s.right(point({"(1/(4*1.5*tan(30)) + 1)*400", "(1/(4*tan(30)) + 1)*300", "0.625"}));
    s.mistake(point({"1/(4*1.5*tan(30))", "1/(4*tan(30))", "0.25"}), "ndc_only");
    s.mistake(point({"(1/(4*1.5*tan(30)) + 1)*400", "(1 - 1/(4*tan(30)))*300", "0.625"}), "y_down");
}

TEST(CameraSheet, DepthOrderAndVanishingPoint) {
    const Play c = at("camera", "nearer");
    EXPECT_EQ(c.check(json{{"choice", json::array({"a"})}})["status"], "correct");
    EXPECT_EQ(c.check(json{{"choice", json::array({"b"})}})["status"], "wrong");
    const Play v = at("camera", "vanishing");
    // (1, 0, -2, 0) -> (k/1.5, 0, 3, 2): ndc (k/3, 0, 1.5)
    v.right(point({"1/(3*tan(30))", "0", "1.5"}));
    v.mistake(point({"1/(1.5*tan(30))", "0", "3"}), "no_divide");
}

// ---- picking.json, variant 1: eye (3, 1, 4), target (0, 1, 0), up y; fovy 90 (tan 45° = 1), aspect 2,
// near 2, far 10; pixel (600, 450) of 800 x 600 -> NDC (0.5, 0.5). u = (0.8, 0, -0.6), v = (0, 1, 0),
// w = (0.6, 0, 0.8). The near point in camera coordinates: (0.5·2·2, 0.5·2, -2) = (2, 1, -2).
TEST(PickingSheet, CameraToWorldIsTheInverseViewMatrix) {
    const Play p = at("picking", "camera-to-world");
    p.right(cells({{"0.8", "0", "0.6", "3"}, {"0", "1", "0", "1"}, {"-0.6", "0", "0.8", "4"}, {"0", "0", "0", "1"}}));
    // V itself (world -> camera), and the transpose of the answer
    p.mistake(cells({{"0.8", "0", "-0.6", "0"}, {"0", "1", "0", "-1"}, {"0.6", "0", "0.8", "-5"}, {"0", "0", "0", "1"}}), "inverse");
    p.mistake(cells({{"0.8", "0", "-0.6", "0"}, {"0", "1", "0", "0"}, {"0.6", "0", "0.8", "0"}, {"3", "1", "4", "1"}}), "transpose");
    p.refused("inv(lookat(3, 1, 4, 0, 1, 0, 0, 1, 0))");
    p.refused("lookat(3, 1, 4, 0, 1, 0, 0, 1, 0)^-1");
}

TEST(PickingSheet, UnprojectThePixelToTheNearPlane) {
    const Play p = at("picking", "near-point");
    // eye + 2u + v - 2w = (3 + 1.6 - 1.2, 1 + 1, 4 - 1.2 - 1.6)
    p.right(point({"3.4", "2", "1.2"}));
    // inv(P V) (0.5, 0.5, -1, 1) = (1.7, 1, 0.6, 0.5) before the divide (w = (A - 1)/B = 0.5)
    p.mistake(point({"1.7", "1", "0.6"}), "no_divide");
    // the far point: camera (10, 5, -10) -> eye + 10u + 5v - 10w
    p.mistake(point({"5", "6", "-10"}), "far_point");
    // 450 read as a canvas row: y_ndc = -0.5, camera (2, -1, -2)
    p.mistake(point({"3.4", "0", "1.2"}), "y_down");
    // inv(P) only: the camera point
    p.mistake(point({"2", "1", "-2"}), "camera_coords");
    // V instead of V^-1: V (2, 1, -2, 1), p - eye = (-1, 0, -6)
    p.mistake(point({"2.8", "0", "-5.4"}), "camera_to_world");
    const json r = p.check(point({"3", "2", "1"}));
    EXPECT_EQ(r["status"], "wrong") << r.dump();
    EXPECT_EQ(diag(r), "") << r.dump();
}

TEST(PickingSheet, TheRayDirectionUpToAPositiveFactor) {
    const Play p = at("picking", "ray-direction");
    // d_cam = (0.5·2·1, 0.5·1, -1) = (1, 0.5, -1); d = u + 0.5 v - w
    p.right(point({"0.2", "0.5", "-1.4", "0"}));
    p.right(point({"2", "5", "-14", "0"}));            // a positive multiple (the far point minus the near point is 1.6 d)
    p.mistake(point({"-0.2", "-0.5", "1.4", "0"}), "reversed");
    p.mistake(point({"-2", "-5", "14", "0"}), "reversed");
    p.mistake(point({"0.2", "-0.5", "-1.4", "0"}), "y_down");
    // V's rows applied: (u·d, v·d, w·d) = (0.8 + 0.6, 0.5, 0.6 - 0.8)
    p.mistake(point({"1.4", "0.5", "-0.2", "0"}), "camera_to_world");
    // no aspect: d_cam = (0.5, 0.5, -1) -> 0.5u + 0.5v - w
    p.mistake(point({"-0.2", "0.5", "-1.1", "0"}), "aspect_forgotten");
}

// The horizon: eye (0, 3, 4) looking at the origin, pitched down by atan(3/4); v = (0, 0.8, -0.6), w = (0, 0.6, 0.8).
TEST(PickingSheet, TheHorizonOfTheGround) {
    const Play p = at("picking", "horizon");
    // (0, 0, -1) in the camera: (0, 0.6, -0.8); P: (0, 0.6, 1.2, 0.8) -> (0, 0.75, 1.5), tan θ / tan 45° = 3/4
    p.right(point({"0", "3/4", "12/8"}));
    p.mistake(point({"0", "0.6", "1.2"}), "no_divide");
    p.mistake(point({"0", "0", "1.5"}), "view_direction");
    p.mistake(point({"0", "-0.75", "1.5"}), "y_down");
}

TEST(ViewingSheets, ValidateOverSixVariants) {
    for (const char* id : {"projection", "camera", "picking"}) {
        const auto problems = validate_text(text_of(id), 6);
        for (const auto& pr : problems) ADD_FAILURE() << id << ":" << pr.line << ": " << pr.message;
    }
}
}  // namespace t_viewing_sheets_test
