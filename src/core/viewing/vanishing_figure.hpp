// vanishing_figure.hpp — the numbers of the #fig=vanishing figure: a street scene of parallel lines (a road
// with its edges, centre dashes and cross lines, lamp posts, a building) seen through a perspective camera
// that turns (yaw, pitch), with each family of parallel lines extended to its vanishing point and the
// horizon of the ground plane (vanishing.hpp vanishing_point / horizon, reused).
//
// The camera: the eye at kVanishingEye = (0, 1.6, 0), looking along dir = (sin yaw cos pitch, sin pitch,
// −cos yaw cos pitch) (yaw 0 looks down the road, −z; yaw > 0 turns right, pitch > 0 looks up), up = +y;
// V = look_along(eye, dir, up), P = perspective(kVanishingFovy, kVanishingAspect, near, far).
// The picture: image coordinates (X, Y) = (aspect · x_ndc, y_ndc), so the frame (the image rectangle, NDC
// [−1, 1]²) is [−aspect, aspect] × [−1, 1] with its true shape. Segments are clipped to the near plane in eye
// space before the divide, then to the square |X|, |Y| <= kVanishingPictureClip (so every number is finite).
//
// JSON (doubles, no -0, no NaN or infinity ever written):
//   {"camera": {"yaw", "pitch", "eye": [3], "dir": [3], "up": [3], "fovy", "aspect", "near", "far",
//               "frustum": [[x, y, z] x 4] (the pyramid of sight cut kVanishingFrustumDraw in front: lower-left,
//               lower-right, upper-right, upper-left)},
//    "view": 4 rows of 4, "projection": 4 rows, "frame": {"half_width": aspect, "half_height": 1},
//    "families": [{"key": "z"|"x"|"y", "name", "d": [3],
//                  "vanishing": vanishing_json + {"picture": [X, Y] | null, "picture_direction": [X, Y] | null,
//                                                 "in_frame": bool},
//                  "world": [[x0, y0, z0, x1, y1, z1] ...]  (the scene's segments of this family),
//                  "segments": [[X0, Y0, X1, Y1] ...]       (their visible images, clipped),
//                  "rays": [[X0, Y0, X1, Y1] ...]           (each image extended from its end nearer the
//                                                           vanishing point to it; none at infinity)}],
//    "finite_count": 0..3, "count_text": "...", "family_notes": ["..." per family],
//    "preset": "one"|"two"|"three"|null (the preset whose camera this is), "preset_text": "...",
//    "horizon": {"at_infinity": bool, "ndc": line | null (horizon_json; a x_ndc + b y_ndc + c = 0),
//                "segment": [X0, Y0, X1, Y1] | null (clipped), "in_frame": bool, "text": "..."},
//    "presets": [{"name", "yaw", "pitch", "label", "text"} x 3]}
// or an error {"error", "code", "column": -1, "field": "yaw" | "pitch"}.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "viewing.hpp"

namespace tl::viewing {

// ---- Limits (hostile inputs) ------------------------------------------------------------------------
constexpr double kVanishingMaxYaw = 180;       // yaw in [−180, 180] degrees, else Errc::Range, field "yaw"
constexpr double kVanishingMaxPitch = 60;      // pitch in [−60, 60] degrees, else Errc::Range, field "pitch"
constexpr double kVanishingFovy = 60;          // the camera's vertical field of view (degrees)
constexpr double kVanishingAspect = 1.5;       // the picture's width / height
constexpr double kVanishingNear = 0.1, kVanishingFar = 200;
constexpr double kVanishingPictureClip = 60;
constexpr double kVanishingFrustumDraw = 6;    // the world view's pyramid of sight is cut this far in front of the eye   // image segments and rays clipped to |X|, |Y| <= this
inline const Vec3 kVanishingEye{0.0, 1.6, 0.0};

// A preset camera: one-, two- and three-point perspective.
struct VanishingPreset {
    const char* name;    // "one", "two", "three"
    double yaw, pitch;
    const char* label;   // the button's text
    const char* text;    // what it shows
};
const std::vector<VanishingPreset>& vanishing_presets();

// A family of parallel lines of the scene: its direction and its segments (world).
struct LineFamily {
    std::string key, name, lines;   // "z", "along the road", "the lines along the road" (for sentences)
    Vec3 d{0.0};
    std::vector<std::pair<Vec3, Vec3>> segments;
};
const std::vector<LineFamily>& vanishing_scene();

// The camera's view matrix for yaw, pitch (degrees; valid ranges as above).
Mat4 vanishing_view(double yaw_deg, double pitch_deg);
Mat4 vanishing_projection();

nlohmann::json vanishing_figure(double yaw_deg, double pitch_deg);

}  // namespace tl::viewing
