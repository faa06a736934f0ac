// vanishing.cpp — see vanishing.hpp.
#include "vanishing.hpp"

#include <algorithm>
#include <cmath>

namespace tl::viewing {
namespace {
Vec2 unit2(Vec2 v) {
    const double l = glm::length(v);
    return l > 0 ? v / l + 0.0 : Vec2(0.0);
}
// The line (a, b, c) . (x, y, 1) = 0 with (a, b) of unit length, its point nearest to the origin and its direction.
Line2 make_line(Vec3 l) {
    const double s = std::hypot(l.x, l.y);
    Line2 out;
    out.a = l.x / s + 0.0;
    out.b = l.y / s + 0.0;
    out.c = l.z / s + 0.0;
    out.point = Vec2(-out.a * out.c, -out.b * out.c) + 0.0;
    out.direction = Vec2(-out.b, out.a) + 0.0;
    return out;
}
}  // namespace

Result<VanishingPoint> vanishing_point(Vec3 d, const Mat4& pv, const std::optional<Viewport>& vp) {
    if (!finite3(d)) return Result<VanishingPoint>::fail(Errc::Invalid, "vanish: the direction must have finite coordinates");
    if (!(glm::length(d) > 0))
        return Result<VanishingPoint>::fail(Errc::Invalid, "vanish: the direction is the zero vector: it names no lines");
    if (!all_finite(pv)) return Result<VanishingPoint>::fail(Errc::Invalid, "vanish: the matrix must have finite entries");
    const Vec3 u = glm::normalize(d);   // the length of d does not matter; unit length keeps the numbers in range
    const Vec4 h = pv * Vec4(u, 0.0) + 0.0;
    VanishingPoint v;
    v.homogeneous = h;
    const double scale = std::max({std::fabs(h.x), std::fabs(h.y), std::fabs(h.w)});
    if (std::fabs(h.w) <= kWTol * scale) {
        if (std::hypot(h.x, h.y) <= kWTol * std::max(1e-300, max_abs(pv)))
            return Result<VanishingPoint>::fail(Errc::Degenerate,
                                                "vanish: the direction's image is (0, 0) at infinity: the projection "
                                                "sends this direction nowhere (the lines are seen end-on as single points, "
                                                "as the direction of sight of an orthographic view, or the matrix is singular)");
        v.at_infinity = true;
        v.ndc_direction = unit2(Vec2(h.x, h.y));
        v.pixel_direction = vp ? unit2(Vec2(h.x * vp->width, h.y * vp->height)) : v.ndc_direction;
        return v;
    }
    v.behind = h.w < 0;
    v.ndc = Vec2(h.x / h.w, h.y / h.w) + 0.0;
    v.pixel = vp ? Vec2(ndc_to_window(Vec3(v.ndc, 0.0), *vp)) : v.ndc;
    return v;
}

Result<Horizon> horizon(Vec3 n, const Mat4& pv, const std::optional<Viewport>& vp) {
    if (!finite3(n)) return Result<Horizon>::fail(Errc::Invalid, "horizon: the normal must have finite coordinates");
    if (!(glm::length(n) > 0))
        return Result<Horizon>::fail(Errc::Invalid, "horizon: the normal is the zero vector: it names no plane");
    if (!all_finite(pv)) return Result<Horizon>::fail(Errc::Invalid, "horizon: the matrix must have finite entries");
    const Vec3 u = glm::normalize(n);
    // A: the rows x, y, w of PV on the first three columns (directions have w = 0). The image of a direction
    // d is the homogeneous 2D point A d; l . A d = 0 for every d with u . d = 0 when A^T l is along u, i.e.
    // l = A^-T u, which is cof(A) u up to the factor det A (the cofactor matrix needs no inverse).
    const double s = std::max(1e-300, max_abs(pv));
    const int rows[3] = {0, 1, 3};
    double A[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) A[i][j] = at(pv, rows[i], j) / s;
    auto cof = [&](int i, int j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        return A[i1][j1] * A[i2][j2] - A[i1][j2] * A[i2][j1];
    };
    Vec3 l(0.0);
    for (int i = 0; i < 3; ++i) l[i] = cof(i, 0) * u.x + cof(i, 1) * u.y + cof(i, 2) * u.z;
    Horizon h;
    h.homogeneous = l + 0.0;
    const double len = std::max({std::fabs(l.x), std::fabs(l.y), std::fabs(l.z)});
    if (!(len > 1e-300)) {
        // cof(A) n = 0: A has rank 2 or less. Rows x and y independent with the w row 0 is an affine (orthographic)
        // view: every direction's image is at infinity, so is every horizon. Otherwise there is no picture.
        const Vec3 rx(A[0][0], A[0][1], A[0][2]), ry(A[1][0], A[1][1], A[1][2]), rw(A[2][0], A[2][1], A[2][2]);
        if (glm::length(glm::cross(rx, ry)) > 1e-12 && glm::length(rw) <= 1e-12) {
            h.at_infinity = true;
            return h;
        }
        return Result<Horizon>::fail(Errc::Degenerate, "horizon: the projection sends the plane's directions nowhere "
                                                       "(the matrix is singular on directions)");
    }
    if (std::hypot(l.x, l.y) <= 1e-12 * len) {   // (0, 0, c): the line at infinity
        h.at_infinity = true;
        return h;
    }
    h.ndc = make_line(l);
    if (vp) {
        // pixel = o + S ndc with S = diag(w/2, h/2), o = (x + w/2, y + h/2): l_pixel = (a / sx, b / sy, c - a ox / sx - b oy / sy)
        const double sx = vp->width / 2, sy = vp->height / 2, ox = vp->x + sx, oy = vp->y + sy;
        h.pixel = make_line(Vec3(h.ndc.a / sx, h.ndc.b / sy, h.ndc.c - h.ndc.a * ox / sx - h.ndc.b * oy / sy));
    } else {
        h.pixel = h.ndc;
    }
    return h;
}

}  // namespace tl::viewing
