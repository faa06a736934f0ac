// vanishing.hpp — vanishing points (the image of a direction) and the horizon of a plane under a
// projection-view matrix PV (conventions as viewing.hpp).
//
// The points p + t d of a line go, as t -> infinity, to the image of the direction: PV (d, 0) = (x, y, z, w).
// Every line with direction d (parallel lines) has the same vanishing point (x/w, y/w) in NDC, whatever p.
// When w = 0 the direction is parallel to the image plane: the lines stay parallel in the picture and the
// vanishing point is "at infinity" in the direction (x, y). When w < 0 the direction points away from the
// view (towards the camera's back): the vanishing point of the opposite direction -d is the same point, and
// the lines' visible halves run away from it.
#pragma once
#include "viewing.hpp"

namespace tl::viewing {

struct VanishingPoint {
    bool at_infinity = false;   // w = 0 (|w| <= kWTol * |PV (d, 0)|): parallel to the image plane
    bool behind = false;        // w < 0: d points behind the camera (-d's vanishing point is this one)
    Vec2 ndc{0.0};              // (x/w, y/w) when finite
    Vec2 pixel{0.0};            // the same in window pixels (y up) when a viewport is given; else ndc
    Vec2 ndc_direction{0.0};    // at infinity: the unit image direction (x, y) / |(x, y)| in NDC
    Vec2 pixel_direction{0.0};  // ... and in pixels (scaled by width/2, height/2, normalized)
    Vec4 homogeneous{0.0};      // PV (d, 0)
};
// Errc::Invalid for a zero or non-finite d, Errc::Degenerate when PV sends d to (0, 0, *, 0) (the direction
// of sight of an orthographic view, or a singular PV: no image at all).
Result<VanishingPoint> vanishing_point(Vec3 d, const Mat4& pv, const std::optional<Viewport>& vp = std::nullopt);

// A line a x + b y + c = 0 with (a, b) of unit length, and one point on it (the nearest to the origin of its
// coordinates: NDC (0, 0), or the window's pixel (0, 0)) and its unit direction (-b, a), for drawing.
struct Line2 {
    double a = 0, b = 0, c = 0;
    Vec2 point{0.0};
    Vec2 direction{0.0};
};
struct Horizon {
    bool at_infinity = false;   // the plane is parallel to the image plane (or the view is orthographic):
                                // its vanishing points are all at infinity, there is no horizon in the picture
    Line2 ndc;                  // the horizon in NDC
    Line2 pixel;                // ... in window pixels (y up) when a viewport is given; else = ndc
    Vec3 homogeneous{0.0};      // the line's homogeneous coefficients in NDC before normalizing
};
// The horizon of every plane with normal n: the line through the vanishing points of all directions d
// with n . d = 0, l = cof(A) n where A is PV's rows x, y, w on the first three columns.
// Errc::Invalid for a zero or non-finite n.
Result<Horizon> horizon(Vec3 n, const Mat4& pv, const std::optional<Viewport>& vp = std::nullopt);

}  // namespace tl::viewing
