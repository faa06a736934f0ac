// pipeline_figure.hpp — the numbers of the #fig=pipeline figure: one object (an extruded letter F, asymmetric
// so its orientation shows) followed through the whole pipeline, object -> world (M) -> eye (V, gluLookAt)
// -> clip (P, gluPerspective) -> NDC (the divide) -> window (the viewport), with every vertex and the view
// volume in every space, each stage's matrix and the product so far, and one traced vertex (viewing.hpp
// trace_point, the same function the CLI and worksheets use).
//
// Choices: aspect = viewport width / height (what a program passes to gluPerspective); the viewport is at
// (0, 0); the window rectangle is width x height pixels with y UP (OpenGL), the canvas row = height - y.
//
// JSON (numbers are doubles, no -0, no NaN or infinity ever written):
//   {"stage": s (0..5), "vertex": i, "aspect": w / h,
//    "object": {"points": [[x, y, z] x 20], "edges": [[i, j] x 30]},
//    "spaces": [ 6 x {"name": "object"|"world"|"eye"|"clip"|"ndc"|"window",
//                     "points": [[x, y, z] | [x, y, z, w] (clip) | null (not in front of the eye: ndc, window)],
//                     "matrix": 4 rows of 4 | null    (this stage's: M, V, P, the viewport W; null: object, ndc),
//                     "product": 4 rows of 4 | null   (so far: I, M, V M, P V M; null for ndc and window),
//                     "volume": {"points": [[..] x 8], "edges": [[i, j] x 12]} | null (object: none;
//                               world/eye: the frustum; clip: its image [x, y, z, w]; ndc: the cube; window: the box
//                               [0, w] x [0, h] x [0, 1])} ],
//    "viewport_matrix": W (4 rows: window = W (ndc, 1)),
//    "trace": trace_json(trace_point(...)) + {"canvas_row": h - window y | null},
//    "all_in_front": bool, "all_inside": bool}
// or an error {"error", "code", "column": -1, "field": "m" | "eye" | "target" | "up" | "fovy" | "near" | "far" |
//              "width" | "height" | "stage" | "vertex" | "input", "index": k (for "m": the entry 0..15, row-major)}.
#pragma once
#include <array>

#include <nlohmann/json.hpp>

#include "viewing.hpp"

namespace tl::viewing {

// ---- Limits (hostile inputs) ------------------------------------------------------------------------
constexpr double kPipelineMaxAbs = 1000;      // |M entries|, |eye|, |target|, |up| coordinates, far: at most this
constexpr double kPipelineMinViewport = 16;   // viewport width and height: whole pixels in [16, 4096]
constexpr double kPipelineMaxViewport = 4096;
constexpr int kPipelineStages = 6;            // object, world, eye, clip, ndc, window: stage 0..5
constexpr int kPipelineVertices = 20;         // the F's vertices: vertex 0..19

// The figure's inputs (the defaults are the figure's opening state).
struct PipelineInput {
    std::array<double, 16> model{0.8660254037844387, 0, 0.5, 0.5,   // M = T(0.5, 0, -1) Ry(30°), rows
                                 0, 1, 0, 0,
                                 -0.5, 0, 0.8660254037844387, -1,
                                 0, 0, 0, 1};
    Vec3 eye{3, 2, 6}, target{0.5, 0.75, 0}, up{0, 1, 0};
    double fovy = 45, near = 2, far = 12;   // degrees; near and far distances in front of the eye
    double width = 640, height = 480;       // the viewport in pixels
    int stage = 0, vertex = 8;              // vertex 8 = (1, 1.5, 0): the tip of the F's top bar
};

// The F: 10 outline vertices at z = 0 (0..9) and the same at z = -0.25 (10..19); 30 edges.
const std::array<Vec3, kPipelineVertices>& pipeline_object();

// Reads the inputs from a JSON object (keys as PipelineInput: "m" 16 numbers row-major, "eye"/"target"/"up"
// 3 numbers, "fovy", "near", "far", "width", "height", "stage", "vertex"); a missing key keeps the default.
// A key of the wrong type: an error JSON (as above) in `error`, false returned.
bool pipeline_input_from_json(const nlohmann::json& j, PipelineInput& out, nlohmann::json& error);

nlohmann::json pipeline_figure(const PipelineInput& in);

}  // namespace tl::viewing
