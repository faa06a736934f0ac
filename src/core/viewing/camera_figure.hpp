// camera_figure.hpp — the numbers of #fig=camera ("the camera, its frustum and NDC"): a small fixed scene (a
// ground grid, a red box, a blue sphere, a letter F, a paper plane), a camera (eye, target, up -> gluLookAt V)
// with one of three projections (gluPerspective fovy/aspect/near/far, glFrustum or glOrtho l r b t n f -> P),
// the view volume's corners in world space, the scene morphed from world space (t = 0) to NDC (t = 1), the
// depth panel, and the pick of one pixel of the camera's picture.
//
// The morph: every wire of the scene (the objects' edges, the sphere's three great circles, the grid) is cut
// into short pieces, each piece clipped to the view volume in clip space (-w <= x, y, z <= w, so what is left
// lies in the cube after the divide), and each end moved along the straight path p(t) = (1 - t) world + t ndc.
// The view volume's 12 edges are cut too (never clipped): at t = 1 its 8 corners are the cube's.
//
// JSON of camera_figure (numbers are doubles, no -0, no NaN or infinity ever written; rows as the core prints):
//   {"kind": "perspective" | "frustum" | "orthographic",
//    "view": 4 rows of 4 (V), "projection": 4 rows (P), "product": 4 rows (P V),
//    "camera": {"eye", "target", "up" (as given), "right" u, "true_up" v, "back" w, "forward" -w},
//    "near_rect": {"left", "right", "bottom", "top"} (the near rectangle, what glFrustum would take),
//    "target_rect": {...} (the rectangle at the target's distance: what glOrtho would take to show the same),
//    "aspect": width / height of the picture,
//    "corners": [[x, y, z] x 8] world (bit 0: right, bit 1: top, bit 2: far), "edges": [[i, j] x 12],
//    "objects": [{"name", "mesh" (a Plot3D kind), "model": 16 numbers (rows), "colour", "centre": [x, y, z]}],
//    "grid": flat segments [x0, y0, z0, x1, ...] (world),
//    "t": t, "morph": [{"name", "colour", "segments": flat pairs of points at t}] (the objects, "grid",
//    "view volume"), "morph_bounds": {"centre": [x, y, z], "radius": r},
//    "depth": depth_figure(near, far, box distance, sphere distance) | null (orthographic with near <= 0)}
// or an error {"error", "code", "column": -1, "field": "eye" | "target" | "up" | "fovy" | "aspect" | "near" |
//    "far" | "left" | "right" | "bottom" | "top" | "t" | "kind"}.
//
// JSON of camera_pick: {"pixel": [px, py] (canvas px, y down), "size": [w, h], "ndc": [x, y],
//    "near_point": [x, y, z], "far_point": [x, y, z], "ray": ray_json,
//    "hit": null | {"name", "object": i (into "objects"), "shape": "sphere" | "box" | "triangle", "t", "point"}}
// or an error with "field" as above or "px" | "py" | "width" | "height".
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "../result.hpp"
#include "../transform3d.hpp"

namespace tl::viewing {

// ---- Limits (hostile inputs) ------------------------------------------------------------------------
constexpr double kCameraMaxCoord = 1000;   // |eye|, |target|, |up|, |l r b t| coordinates: Errc::Range above
constexpr double kCameraMaxDepth = 1000;   // |near|, |far| at most this: Errc::Range above
constexpr int kCameraPieces = 8;           // each straight wire is cut into this many pieces for the morph (a drag: every frame)
constexpr int kCameraRingPieces = 48;      // each of the sphere's great circles

// The projection of the figure.
enum class CameraKind { Perspective, Frustum, Orthographic };
const char* camera_kind_name(CameraKind k);   // "perspective", "frustum", "orthographic"

// One state of the figure (the deep link's defaults).
struct CameraFigure {
    CameraKind kind = CameraKind::Perspective;
    Vec3 eye{4.0, 3.0, 5.0}, target{0.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
    double fovy = 60, aspect = 1.5;                          // perspective (degrees, width / height)
    double left = -1, right = 1, bottom = -1, top = 1;       // frustum and orthographic
    double near = 1, far = 20;                               // all three
    double t = 0;                                            // the morph, [0, 1]
};

// The request JSON of the binding -> the struct: {"kind", "eye": [x, y, z], "target", "up", "fovy", "aspect",
// "left", "right", "bottom", "top", "near", "far", "t"}; a missing key keeps its default; a wrong type is an
// error naming the key (Error.message starts with the key; see camera_field()).
Result<CameraFigure> parse_camera_figure(const nlohmann::json& in, std::string* field);

// The view and projection matrices of a state, or the error naming the field in *field.
struct CameraMatrices { Mat4 view{1.0}, projection{1.0}; };
Result<CameraMatrices> camera_matrices(const CameraFigure& c, std::string* field);

nlohmann::json camera_figure(const CameraFigure& c);
nlohmann::json camera_figure(const nlohmann::json& request);   // parse + camera_figure
// The pick of the canvas pixel (px, py) (CSS px from the top-left, y down) of a w x h picture.
nlohmann::json camera_pick(const CameraFigure& c, double px, double py, double width, double height);
nlohmann::json camera_pick(const nlohmann::json& request, double px, double py, double width, double height);

}  // namespace tl::viewing
