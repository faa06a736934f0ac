// viewing.cpp — see viewing.hpp. The matrices are written out row by row as in the lecture (from_rows4),
// so the code reads like the slides; the tests compare them with GLM's glm::lookAt/ortho/frustum/perspective.
#include "viewing.hpp"

#include <algorithm>
#include <cmath>

#include "../display.hpp"

namespace tl::viewing {
namespace {

bool finite4(Vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

template <class T>
Result<T> bad(int* arg, int index, Errc code, const std::string& msg) {
    if (arg) *arg = index;
    return Result<T>::fail(code, msg);
}

// The first non-finite value of `v` (count n) named by `names`: its index, or -1.
int first_nonfinite(const double* v, int n) {
    for (int k = 0; k < n; ++k)
        if (!std::isfinite(v[k])) return k;
    return -1;
}

std::string vec_text(Vec3 v) {
    const double s = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return "(" + display_short(v.x, s) + ", " + display_short(v.y, s) + ", " + display_short(v.z, s) + ")";
}

// The six box/frustum arguments l r b t n f checked for finiteness and the empty ranges.
Result<void> check_box(const char* fn, const double (&a)[6], int* arg) {
    static const char* names[6] = {"left", "right", "bottom", "top", "near", "far"};
    if (int k = first_nonfinite(a, 6); k >= 0) {
        if (arg) *arg = k;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": " + names[k] + " must be a finite number");
    }
    if (a[0] == a[1]) {
        if (arg) *arg = 1;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": left and right are equal (" + display_short(a[0]) +
                                                     "): the view volume has no width");
    }
    if (a[2] == a[3]) {
        if (arg) *arg = 3;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": bottom and top are equal (" + display_short(a[2]) +
                                                     "): the view volume has no height");
    }
    if (a[4] == a[5]) {
        if (arg) *arg = 5;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": near and far are equal (" + display_short(a[4]) +
                                                     "): the view volume has no depth");
    }
    return {};
}

// n and f of a perspective projection: both positive (distances in front of the eye along -z).
Result<void> check_perspective_depths(const char* fn, double n, double f, int n_index, int* arg) {
    if (!(n > 0)) {
        if (arg) *arg = n_index;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": near must be positive (a distance in front of the eye, "
                                                 "which looks down -z), got " + display_short(n));
    }
    if (!(f > 0)) {
        if (arg) *arg = n_index + 1;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": far must be positive (a distance in front of the eye, "
                                                 "which looks down -z), got " + display_short(f));
    }
    return {};
}

Result<Mat4> finite_or_range(const Mat4& m, const char* fn) {
    if (all_finite(m)) return m;
    return Result<Mat4>::fail(Errc::Range, std::string(fn) + ": the matrix is beyond double precision (the arguments are "
                                                            "too large or too close together)");
}

}  // namespace

// ---- 1. The view matrix -------------------------------------------------------------------------------
Result<Mat4> look_at(Vec3 eye, Vec3 target, Vec3 up, int* arg) {
    const double a[9] = {eye.x, eye.y, eye.z, target.x, target.y, target.z, up.x, up.y, up.z};
    static const char* names[9] = {"ex", "ey", "ez", "tx", "ty", "tz", "ux", "uy", "uz"};
    if (int k = first_nonfinite(a, 9); k >= 0)
        return bad<Mat4>(arg, k, Errc::Invalid, std::string("lookat: ") + names[k] + " must be a finite number");
    const Vec3 back = eye - target;                        // w: from the target to the eye
    const double len = glm::length(back);
    if (!(len > kCoincidentTol * std::max(1.0, glm::length(eye))) || !std::isfinite(len))
        return bad<Mat4>(arg, 3, Errc::Degenerate, "lookat: the eye " + vec_text(eye) + " and the target " + vec_text(target) +
                                                       " are the same point: there is no view direction");
    const double ulen = glm::length(up);
    if (!(ulen > 0) || !std::isfinite(ulen))
        return bad<Mat4>(arg, 6, Errc::Invalid, "lookat: up " + vec_text(up) + " is the zero vector: it names no up direction");
    const Vec3 w = back / len;
    const Vec3 c = glm::cross(up / ulen, w);
    const double clen = glm::length(c);
    if (!(clen > kParallelTol))
        return bad<Mat4>(arg, 6, Errc::Degenerate, "lookat: up " + vec_text(up) + " is parallel to the view direction " +
                                                       vec_text(-w) + " (from the eye to the target): no side is up; "
                                                       "choose an up that is not along the view");
    const Vec3 u = c / clen;                               // right
    const Vec3 v = glm::cross(w, u);                       // the true up
    return finite_or_range(from_rows4({u.x, u.y, u.z, -glm::dot(u, eye),    //
                                       v.x, v.y, v.z, -glm::dot(v, eye),    //
                                       w.x, w.y, w.z, -glm::dot(w, eye),    //
                                       0, 0, 0, 1}),
                           "lookat");
}

Result<Mat4> look_along(Vec3 eye, Vec3 dir, Vec3 up, int* arg) {
    if (!finite3(eye) || !finite3(dir) || !finite3(up)) return look_at(eye, eye + dir, up, arg);
    if (!(glm::length(dir) > 0))
        return bad<Mat4>(arg, 3, Errc::Invalid, "lookat: the view direction is the zero vector: it points nowhere");
    // A direction of any length: unit length first, so that a tiny direction far from the origin still counts.
    return look_at(eye, eye + glm::normalize(dir) * std::max(1.0, glm::length(eye)), up, arg);
}

// ---- 2. Projections -----------------------------------------------------------------------------------
Result<Mat4> ortho(double l, double r, double b, double t, double n, double f, int* arg) {
    const double a[6] = {l, r, b, t, n, f};
    if (auto c = check_box("ortho", a, arg); !c) return Result<Mat4>(c.err());
    return finite_or_range(from_rows4({2 / (r - l), 0, 0, -(r + l) / (r - l),  //
                                       0, 2 / (t - b), 0, -(t + b) / (t - b),  //
                                       0, 0, -2 / (f - n), -(f + n) / (f - n), //
                                       0, 0, 0, 1}),
                           "ortho");
}

Result<Mat4> frustum(double l, double r, double b, double t, double n, double f, int* arg) {
    const double a[6] = {l, r, b, t, n, f};
    if (auto c = check_box("frustum", a, arg); !c) return Result<Mat4>(c.err());
    if (auto c = check_perspective_depths("frustum", n, f, 4, arg); !c) return Result<Mat4>(c.err());
    return finite_or_range(from_rows4({2 * n / (r - l), 0, (r + l) / (r - l), 0,     //
                                       0, 2 * n / (t - b), (t + b) / (t - b), 0,     //
                                       0, 0, -(f + n) / (f - n), -2 * f * n / (f - n),  //
                                       0, 0, -1, 0}),
                           "frustum");
}

NearRect perspective_near_rect(double fovy_deg, double aspect, double n) {
    // gluPerspective: top = near * tan(fovy / 2) — the HALF angle (one slide writes tan(fovy): a slip).
    // sin/cos in degrees are exact at multiples of 30 and 45 degrees, so fovy = 90 gives top = near exactly.
    const double half = fovy_deg / 2;
    const double top = n * (sin_deg(half) / cos_deg(half));
    const double right = aspect * top;
    return {-right, right, -top, top};
}

Result<Mat4> perspective(double fovy_deg, double aspect, double n, double f, int* arg) {
    const double a[4] = {fovy_deg, aspect, n, f};
    static const char* names[4] = {"fovy_deg", "aspect", "near", "far"};
    if (int k = first_nonfinite(a, 4); k >= 0)
        return bad<Mat4>(arg, k, Errc::Invalid, std::string("perspective: ") + names[k] + " must be a finite number");
    if (!(fovy_deg > 0 && fovy_deg < 180))
        return bad<Mat4>(arg, 0, Errc::Invalid, "perspective: fovy_deg (the vertical field of view, in degrees) must lie "
                                                "strictly between 0 and 180, got " + display_short(fovy_deg));
    if (!(aspect > 0))
        return bad<Mat4>(arg, 1, Errc::Invalid, "perspective: aspect (width / height) must be positive, got " +
                                                    display_short(aspect));
    if (auto c = check_perspective_depths("perspective", n, f, 2, arg); !c) return Result<Mat4>(c.err());
    if (n == f)
        return bad<Mat4>(arg, 3, Errc::Invalid, "perspective: near and far are equal (" + display_short(n) +
                                                    "): the view volume has no depth");
    const NearRect nr = perspective_near_rect(fovy_deg, aspect, n);
    if (!(nr.top > 0) || !(nr.right > 0) || !std::isfinite(nr.right))
        return bad<Mat4>(arg, nr.top > 0 ? 1 : 0, Errc::Range,
                         "perspective: the near rectangle (top = near tan(fovy/2), right = aspect top) is beyond double "
                         "precision");
    return frustum(nr.left, nr.right, nr.bottom, nr.top, n, f, nullptr);
}

Mat4 rpi_ortho() {
    return from_rows4({1, 0, 0, 0,  //
                       0, 1, 0, 0,  //
                       0, 0, 0, 0,  //
                       0, 0, 0, 1});
}

namespace {
Result<void> check_d(const char* fn, double d, int* arg) {
    if (!std::isfinite(d)) {
        if (arg) *arg = 0;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": d must be a finite number (for d -> infinity write Po)");
    }
    if (d == 0) {
        if (arg) *arg = 0;
        return Result<void>::fail(Errc::Invalid, std::string(fn) + ": d must not be 0 (the image plane would pass through "
                                                                   "the eye: every point would land on it at infinity)");
    }
    if (!std::isfinite(1 / d)) {
        if (arg) *arg = 0;
        return Result<void>::fail(Errc::Range, std::string(fn) + ": 1/d is beyond double precision, got d = " + display_short(d));
    }
    return {};
}
}  // namespace

Result<Mat4> rpi_perspective(double d, int* arg) {
    if (auto c = check_d("P(d)", d, arg); !c) return Result<Mat4>(c.err());
    return from_rows4({1, 0, 0, 0,  //
                       0, 1, 0, 0,  //
                       0, 0, 1, 0,  //
                       0, 0, 1 / d, 0});
}

Result<Mat4> rpi_alternate(double d, int* arg) {
    if (auto c = check_d("Pa(d)", d, arg); !c) return Result<Mat4>(c.err());
    return from_rows4({1, 0, 0, 0,  //
                       0, 1, 0, 0,  //
                       0, 0, 0, 0,  //
                       0, 0, 1 / d, 1});
}

// ---- 3. The perspective divide ------------------------------------------------------------------------
const char* side_name(Side s) {
    switch (s) {
        case Side::Front: return "front";
        case Side::EyePlane: return "eye_plane";
        case Side::Behind: return "behind";
    }
    return "front";
}

Divided perspective_divide(Vec4 clip) {
    Divided d;
    d.clip = clip;
    const double scale = std::max({std::fabs(clip.x), std::fabs(clip.y), std::fabs(clip.z), std::fabs(clip.w)});
    if (!(scale > 0)) {  // (0, 0, 0, 0), or not finite (callers check)
        d.vanishes = true;
        d.side = Side::EyePlane;
        return d;
    }
    if (std::fabs(clip.w) <= kWTol * scale) {
        d.side = Side::EyePlane;
        d.direction = Vec3(clip) + 0.0;
        return d;
    }
    d.side = clip.w > 0 ? Side::Front : Side::Behind;
    // |w| > kWTol * max|x, y, z|: the quotients are at most 1e12, finite.
    d.ndc = Vec3(clip.x / clip.w, clip.y / clip.w, clip.z / clip.w) + 0.0;
    constexpr double slack = 1e-12;  // rounding: a corner of the view volume lands on +-1 within a few ulps
    d.inside = d.side == Side::Front && std::fabs(d.ndc.x) <= 1 + slack && std::fabs(d.ndc.y) <= 1 + slack &&
               std::fabs(d.ndc.z) <= 1 + slack;
    return d;
}

// ---- 4. The viewport ------------------------------------------------------------------------------
Result<Viewport> make_viewport(double x, double y, double width, double height, int* arg) {
    const double a[4] = {x, y, width, height};
    static const char* names[4] = {"x", "y", "width", "height"};
    for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(a[k]))
            return bad<Viewport>(arg, k, Errc::Invalid, std::string("viewport: ") + names[k] + " must be a finite number");
        if (std::fabs(a[k]) > kMaxViewportSize)
            return bad<Viewport>(arg, k, Errc::Range, std::string("viewport: ") + names[k] + " is " + display_short(a[k]) +
                                                          ", beyond the " + display_short(kMaxViewportSize) + " pixels allowed");
    }
    if (!(width > 0)) return bad<Viewport>(arg, 2, Errc::Invalid, "viewport: width must be positive, got " + display_short(width));
    if (!(height > 0))
        return bad<Viewport>(arg, 3, Errc::Invalid, "viewport: height must be positive, got " + display_short(height));
    return Viewport{x, y, width, height};
}

Vec3 ndc_to_window(Vec3 ndc, const Viewport& vp) {
    return Vec3(vp.x + (ndc.x + 1) * vp.width / 2, vp.y + (ndc.y + 1) * vp.height / 2, (ndc.z + 1) / 2) + 0.0;
}

Vec3 window_to_ndc(Vec3 w, const Viewport& vp) {
    return Vec3(2 * (w.x - vp.x) / vp.width - 1, 2 * (w.y - vp.y) / vp.height - 1, 2 * w.z - 1) + 0.0;
}

double canvas_y(double window_y, double canvas_height) { return canvas_height - window_y + 0.0; }

// ---- 5. Depth in NDC ---------------------------------------------------------------------------------
namespace {
Result<void> check_depth_args(double z_eye, double n, double f, Projection kind) {
    const double a[3] = {z_eye, n, f};
    static const char* names[3] = {"z_eye", "near", "far"};
    if (int k = first_nonfinite(a, 3); k >= 0)
        return Result<void>::fail(Errc::Invalid, std::string("depth: ") + names[k] + " must be a finite number");
    if (n == f)
        return Result<void>::fail(Errc::Invalid, "depth: near and far are equal (" + display_short(n) + "): no depth range");
    if (kind == Projection::Perspective) {
        if (auto c = check_perspective_depths("depth", n, f, 0, nullptr); !c) return c;
        if (z_eye == 0)
            return Result<void>::fail(Errc::Invalid, "depth: z_eye = 0 is the plane of the eye, where a perspective "
                                                     "depth is infinite (w = 0)");
    }
    return {};
}
}  // namespace

Result<double> ndc_depth(double z_eye, double n, double f, Projection kind) {
    if (auto c = check_depth_args(z_eye, n, f, kind); !c) return Result<double>(c.err());
    const double z = kind == Projection::Perspective ? (f + n) / (f - n) + 2 * f * n / ((f - n) * z_eye)
                                                     : -(2 * z_eye + f + n) / (f - n);
    if (!std::isfinite(z)) return Result<double>::fail(Errc::Range, "depth: z_ndc is beyond double precision");
    return z + 0.0;
}

Result<double> ndc_depth_slope(double z_eye, double n, double f, Projection kind) {
    if (auto c = check_depth_args(z_eye, n, f, kind); !c) return Result<double>(c.err());
    const double s = kind == Projection::Perspective ? -2 * f * n / ((f - n) * z_eye * z_eye) : -2 / (f - n);
    if (!std::isfinite(s)) return Result<double>::fail(Errc::Range, "depth: the slope is beyond double precision");
    return s + 0.0;
}

Result<double> depth_step_eye(double z_eye, double n, double f, int bits, Projection kind) {
    if (bits < 1 || bits > 52)
        return Result<double>::fail(Errc::Invalid, "depth: bits must be between 1 and 52, got " + std::to_string(bits));
    auto s = ndc_depth_slope(z_eye, n, f, kind);
    if (!s) return s;
    if (*s == 0) return Result<double>::fail(Errc::Range, "depth: the slope is 0 there: one depth step covers every z");
    const double ndc_step = 2 / (std::ldexp(1.0, bits) - 1);
    const double step = ndc_step / std::fabs(*s);
    if (!std::isfinite(step)) return Result<double>::fail(Errc::Range, "depth: the step is beyond double precision");
    return step;
}

Result<double> eye_depth(double z_ndc, double n, double f, Projection kind) {
    if (auto c = check_depth_args(-1, n, f, kind); !c) return Result<double>(c.err());
    if (!std::isfinite(z_ndc)) return Result<double>::fail(Errc::Invalid, "depth: z_ndc must be a finite number");
    if (kind == Projection::Orthographic) return (-(f - n) * z_ndc - f - n) / 2 + 0.0;
    // z_ndc = A + B / z_eye with A = (f + n)/(f - n), B = 2 f n / (f - n): z_eye = B / (z_ndc - A).
    const double A = (f + n) / (f - n), B = 2 * f * n / (f - n);
    if (z_ndc == A)
        return Result<double>::fail(Errc::Range, "depth: z_ndc = (f + n)/(f - n) is the image of z_eye at infinity");
    const double z = B / (z_ndc - A);
    if (!std::isfinite(z)) return Result<double>::fail(Errc::Range, "depth: z_eye is beyond double precision");
    return z + 0.0;
}

// ---- 6. The pipeline of one point -----------------------------------------------------------------------
Result<Trace> trace_point(const Pipeline& pl, Vec4 p) {
    if (!finite4(p)) return Result<Trace>::fail(Errc::Invalid, "the point must have finite coordinates");
    if (!all_finite(pl.model) || !all_finite(pl.view) || !all_finite(pl.projection))
        return Result<Trace>::fail(Errc::Invalid, "the matrices must have finite entries");
    Trace t;
    t.object = p;
    t.world = pl.model * p;
    t.eye = pl.view * t.world;
    t.clip = pl.projection * t.eye;
    const char* stage = !finite4(t.world) ? "world" : !finite4(t.eye) ? "eye" : !finite4(t.clip) ? "clip" : nullptr;
    if (stage)
        return Result<Trace>::fail(Errc::Range, std::string("the point's ") + stage +
                                                    " coordinates are beyond double precision (above about 1.8e308)");
    t.world += 0.0; t.eye += 0.0; t.clip += 0.0;
    t.divide = perspective_divide(t.clip);
    const Divided& d = t.divide;
    if (d.vanishes) {
        t.notes.push_back("the clip coordinates are (0, 0, 0, 0): the projection sends this point nowhere (it is singular)");
    } else if (d.side == Side::EyePlane) {
        t.notes.push_back("w = 0: the point is on the plane of the eye, its image is at infinity in the direction " +
                          vec_text(d.direction) + "; there are no NDC coordinates");
    } else if (d.side == Side::Behind) {
        t.notes.push_back("w < 0: the point is behind the eye; dividing by w would mirror it through the centre of the "
                          "picture, so it is clipped (no pixel)");
    } else if (!d.inside) {
        t.notes.push_back("the NDC point is outside the cube [-1, 1]^3: the point is outside the view volume (clipped)");
    }
    if (pl.viewport && d.side == Side::Front) {
        t.has_window = true;
        t.window = ndc_to_window(d.ndc, *pl.viewport);
    }
    return t;
}

}  // namespace tl::viewing
