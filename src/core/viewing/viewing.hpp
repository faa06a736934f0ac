// viewing.hpp — the viewing core: the view matrix (gluLookAt), the projections of the lecture (RPI's Po,
// P(d), Pa(d); glOrtho, glFrustum, gluPerspective), the perspective divide, the viewport, depth in NDC
// and the whole pipeline of one point, object -> world -> eye -> clip -> NDC -> window.
//
// Conventions (OpenGL): column vectors, p' = M p; the camera looks down its -z axis, y up, x right;
// clip = P V M p, NDC = clip.xyz / clip.w, every NDC coordinate in [-1, 1] inside the view volume (near
// at z_ndc = -1, far at +1); window coordinates as glViewport + glDepthRange(0, 1): x to the right and
// y UP from the viewport's lower-left corner (canvas_y() flips to a canvas' y down), depth in [0, 1].
// Angles in degrees. Every function here is pure; bad input is an error Result naming the parameter,
// never NaN or Inf. The renderers' orbit camera (camera3d.hpp) has message-free copies of look_at and
// perspective of its own (the 2D module, which holds the 3D IFS view, stays inside its size budget).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "../result.hpp"
#include "../transform3d.hpp"

namespace tl::viewing {

// ---- Limits (hostile inputs): the README's "hostile inputs" lists them -------------------------
constexpr double kParallelTol = 1e-9;     // look_at: |up x w| <= kParallelTol * |up| -> up is parallel to the view
constexpr double kCoincidentTol = 1e-12;  // look_at: |eye - target| <= kCoincidentTol * max(1, |eye|) -> same point
constexpr double kWTol = 1e-12;           // divide: |w| <= kWTol * max|x, y, z, w| -> on the eye plane (at infinity)
constexpr double kMaxViewportSize = 65536;  // viewport width/height in (0, 65536] pixels; |x|, |y| <= the same
constexpr int kDepthBits = 24;            // the depth buffer of depth_step_eye()'s default: 2^24 - 1 steps
constexpr std::size_t kMaxPickObjects = 100000;  // spheres + boxes + triangles in one pick() (Errc::Budget above)

// Errors: Errc::Invalid (non-finite input, zero vectors, empty ranges, near <= 0 for a perspective),
// Errc::Degenerate (up parallel to the view direction, eye on the target) or Errc::Range (a matrix entry beyond
// double precision, e.g. 2 / (r - l) for r - l = 1e-320); the message names the parameter(s) ("near",
// "fovy_deg", "up").
// Where an `arg` out-parameter is given it receives the 0-based index of the offending argument in the
// language's order (lookat: ex ey ez tx ty tz ux uy uz = 0..8; ortho/frustum: l r b t n f = 0..5;
// perspective: fovy aspect n f = 0..3; P/Pa: d = 0), so expr.cpp can point at that argument's column;
// it is left unchanged on success.

// ---- 1. The view matrix -------------------------------------------------------------------------------
// gluLookAt: world -> camera. w = normalize(eye - target) (backwards), u = normalize(up x w) (right),
// v = w x u (true up); V = [u; v; w] T(-eye). The eye goes to the origin, the target onto the -z axis.
Result<Mat4> look_at(Vec3 eye, Vec3 target, Vec3 up, int* arg = nullptr);
// The same from a view direction (target = eye + dir); dir's index in `arg` is 3..5.
Result<Mat4> look_along(Vec3 eye, Vec3 dir, Vec3 up, int* arg = nullptr);

// ---- 2. Projections -----------------------------------------------------------------------------------
// glOrtho: the box [l, r] x [b, t] x [-n, -f] (eye space) -> the NDC cube. Needs l != r, b != t, n != f.
Result<Mat4> ortho(double l, double r, double b, double t, double n, double f, int* arg = nullptr);
// glFrustum: the frustum with the near rectangle [l, r] x [b, t] at z = -n -> the NDC cube. 0 < n, 0 < f, n != f.
Result<Mat4> frustum(double l, double r, double b, double t, double n, double f, int* arg = nullptr);
// gluPerspective = frustum(-right, right, -top, top, n, f) with top = n tan(fovy/2), right = aspect top.
// (One lecture slide writes tan(fovy); gluPerspective, and this, use the half angle.) 0 < fovy_deg < 180,
// aspect > 0, 0 < n, 0 < f, n != f.
Result<Mat4> perspective(double fovy_deg, double aspect, double n, double f, int* arg = nullptr);
// The near-plane rectangle of perspective(): top = n tan(fovy/2), right = aspect top (what a figure draws).
struct NearRect { double left = 0, right = 0, bottom = 0, top = 0; };
NearRect perspective_near_rect(double fovy_deg, double aspect, double n);   // precondition: valid arguments

// RPI's matrices (the slides' own, no NDC scaling):
Mat4 rpi_ortho();                                         // Po: (x, y, z) -> (x, y, 0); third row 0
Result<Mat4> rpi_perspective(double d, int* arg = nullptr);  // P(d): eye at the origin, image plane z = d:
                                                          //   rows 1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/d 0
                                                          //   (x, y, z) -> (d x / z, d y / z, d); d != 0
Result<Mat4> rpi_alternate(double d, int* arg = nullptr); // Pa(d): eye at (0, 0, -d), image plane z = 0:
                                                          //   rows 1 0 0 0; 0 1 0 0; 0 0 0 0; 0 0 1/d 1
                                                          //   (x, y, z) -> (x, y, 0) / (z/d + 1); d != 0
// Pa(d) - Po is 1/d in row 4, column 3 and 0 elsewhere: Pa(d) -> Po as d -> infinity (viewing_test shows it).

// ---- 3. The perspective divide ------------------------------------------------------------------------
enum class Side {
    Front,     // w > kWTol * scale: in front of the eye; ndc = xyz / w
    EyePlane,  // |w| <= kWTol * scale: on the plane of the eye (w = 0): a point at infinity; direction = xyz
    Behind,    // w < -kWTol * scale: behind the eye; ndc = xyz / w is finite but on the wrong side (mirrored)
};
const char* side_name(Side s);                            // "front", "eye_plane", "behind" (JSON)
struct Divided {
    Vec4 clip{0.0};          // the input
    Side side = Side::Front;
    bool vanishes = false;   // clip = (0, 0, 0, 0): no point at all (a singular P sent it nowhere)
    Vec3 ndc{0.0};           // xyz / w for Front and Behind; 0 otherwise
    Vec3 direction{0.0};     // xyz for EyePlane; 0 otherwise
    bool inside = false;     // Front and every ndc coordinate in [-1, 1] (+ rounding): in the view volume
};
Divided perspective_divide(Vec4 clip);                    // never NaN/Inf for finite input

// ---- 4. The viewport ------------------------------------------------------------------------------
// glViewport(x, y, width, height): window x = x + (ndc.x + 1) width / 2, window y = y + (ndc.y + 1) height / 2
// (y UP, as OpenGL), window depth = (ndc.z + 1) / 2 (glDepthRange(0, 1)).
struct Viewport { double x = 0, y = 0, width = 1, height = 1; };
Result<Viewport> make_viewport(double x, double y, double width, double height, int* arg = nullptr);  // checked
Vec3 ndc_to_window(Vec3 ndc, const Viewport& vp);         // (px, py up, depth 0..1)
Vec3 window_to_ndc(Vec3 window, const Viewport& vp);      // the inverse
// The flip for a canvas (y down from the top): canvas_y = canvas_height - window_y (and back: the same formula).
double canvas_y(double window_y, double canvas_height);

// ---- 5. Depth in NDC ---------------------------------------------------------------------------------
// z_ndc as a function of eye-space z (in front: z_eye < 0) for near n, far f (valid as in perspective / ortho):
//   perspective: z_ndc = (f + n)/(f - n) + 2 f n / ((f - n) z_eye)    (-n -> -1, -f -> 1, monotonic, 1/z)
//   orthographic: z_ndc = -(2 z_eye + f + n)/(f - n)                  (linear)
enum class Projection { Perspective, Orthographic };
Result<double> ndc_depth(double z_eye, double n, double f, Projection kind = Projection::Perspective);
// d z_ndc / d z_eye at z_eye: perspective -2 f n / ((f - n) z_eye^2) (decreases like 1/z^2 toward far).
Result<double> ndc_depth_slope(double z_eye, double n, double f, Projection kind = Projection::Perspective);
// The eye-space distance between two neighbouring depth-buffer values at z_eye (a `bits`-bit buffer, window
// depth step 1 / (2^bits - 1)): |dz_eye| = (2 / (2^bits - 1)) / |slope|. Grows like z^2 toward far.
Result<double> depth_step_eye(double z_eye, double n, double f, int bits = kDepthBits,
                              Projection kind = Projection::Perspective);
// Eye-space z from NDC depth (the inverse of ndc_depth).
Result<double> eye_depth(double z_ndc, double n, double f, Projection kind = Projection::Perspective);

// ---- 6. The pipeline of one point -----------------------------------------------------------------------
// clip = P V M p; divide; NDC; window (when a viewport is given and the point is in front).
struct Pipeline {
    Mat4 model{1.0};
    Mat4 view{1.0};
    Mat4 projection{1.0};
    std::optional<Viewport> viewport;   // none: stop at NDC
};
struct Trace {
    Vec4 object{0.0}, world{0.0}, eye{0.0}, clip{0.0};   // p, M p, V M p, P V M p
    Divided divide;                                     // the divide of clip
    bool has_window = false;                            // viewport given and side == Front
    Vec3 window{0.0};                                   // pixels (y up) and depth in [0, 1]
    std::vector<std::string> notes;                     // for people: "behind the eye: ...", "outside the view volume"
};
// Errc::Invalid for a non-finite input, Errc::Range when a stage overflows double precision.
Result<Trace> trace_point(const Pipeline& pl, Vec4 p);

}  // namespace tl::viewing
