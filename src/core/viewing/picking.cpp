// picking.cpp — see picking.hpp.
#include "picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../display.hpp"

namespace tl::viewing {
Result<Vec3> unproject_ndc(Vec3 ndc, const Mat4& projection, const Mat4& view) {
    if (!finite3(ndc)) return Result<Vec3>::fail(Errc::Invalid, "unproject: the point must have finite coordinates");
    if (!all_finite(projection) || !all_finite(view))
        return Result<Vec3>::fail(Errc::Invalid, "unproject: the matrices must have finite entries");
    const Mat4 pv = projection * view;
    if (!all_finite(pv)) return Result<Vec3>::fail(Errc::Range, "unproject: P V is beyond double precision");
    auto inv = inverse(pv);
    if (!inv)
        return Result<Vec3>::fail(Errc::Singular, "unproject: P V has no inverse (" + inv.error() +
                                                      "), so a pixel does not determine a point: a projection such as "
                                                      "Po, P(d) or Pa(d) flattens space onto its image plane");
    const Vec4 h = *inv * Vec4(ndc, 1.0);
    const Divided d = perspective_divide(h);
    if (!finite3(Vec3(h)) || !std::isfinite(h.w))
        return Result<Vec3>::fail(Errc::Range, "unproject: the point is beyond double precision");
    if (d.vanishes || d.side == Side::EyePlane)
        return Result<Vec3>::fail(Errc::Degenerate, "unproject: the point comes back at infinity (w = 0)");
    return d.ndc;  // the divide of the world point (the name of the field is the divide's, the value is world space)
}

Result<Vec3> unproject(Vec3 window, const Mat4& projection, const Mat4& view, const Viewport& vp) {
    if (!finite3(window)) return Result<Vec3>::fail(Errc::Invalid, "unproject: the pixel must have finite coordinates");
    return unproject_ndc(window_to_ndc(window, vp), projection, view);
}

Result<Ray> ndc_ray(double x_ndc, double y_ndc, const Mat4& projection, const Mat4& view) {
    auto near_p = unproject_ndc(Vec3(x_ndc, y_ndc, -1.0), projection, view);
    if (!near_p) return Result<Ray>(near_p.err());
    auto far_p = unproject_ndc(Vec3(x_ndc, y_ndc, 1.0), projection, view);
    if (!far_p) return Result<Ray>(far_p.err());
    const Vec3 dir = *far_p - *near_p;
    const double len = glm::length(dir);
    if (!(len > 0) || !std::isfinite(len))
        return Result<Ray>::fail(Errc::Degenerate, "unproject: the near and far points coincide: no ray");
    return Ray{*near_p, dir / len + 0.0};
}

Result<Ray> pixel_ray(double px, double py, const Mat4& projection, const Mat4& view, const Viewport& vp) {
    if (!std::isfinite(px) || !std::isfinite(py))
        return Result<Ray>::fail(Errc::Invalid, "unproject: the pixel must have finite coordinates");
    const Vec3 ndc = window_to_ndc(Vec3(px, py, 0.0), vp);
    return ndc_ray(ndc.x, ndc.y, projection, view);
}

const char* shape_name(Shape s) {
    switch (s) {
        case Shape::Sphere: return "sphere";
        case Shape::Box: return "box";
        case Shape::Triangle: return "triangle";
    }
    return "sphere";
}

std::optional<double> intersect(const Ray& ray, const Sphere& s) {
    if (!(s.radius > 0) || !finite3(s.center) || !std::isfinite(s.radius)) return std::nullopt;
    // |o + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + c = 0, b = d.(o - c), c = |o - c|^2 - r^2.
    const Vec3 oc = ray.origin - s.center;
    const double b = glm::dot(ray.direction, oc);
    // c computed as (|oc| - r)(|oc| + r): no cancellation when the origin is near the surface
    const double l = glm::length(oc);
    const double c = (l - s.radius) * (l + s.radius);
    const double disc = b * b - c;
    if (disc < 0 || !std::isfinite(disc)) return std::nullopt;
    const double q = std::sqrt(disc);
    const double t0 = -b - q, t1 = -b + q;
    if (t0 >= 0) return t0;
    if (t1 >= 0) return t1;  // inside: the far side
    return std::nullopt;
}

std::optional<double> intersect(const Ray& ray, const Box& b) {
    if (!finite3(b.lo) || !finite3(b.hi) || b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z) return std::nullopt;
    double t_enter = -std::numeric_limits<double>::infinity(), t_exit = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const double o = ray.origin[k], d = ray.direction[k];
        if (d == 0) {
            if (o < b.lo[k] || o > b.hi[k]) return std::nullopt;  // parallel to the slab and outside it
            continue;
        }
        double t0 = (b.lo[k] - o) / d, t1 = (b.hi[k] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        t_enter = std::max(t_enter, t0);
        t_exit = std::min(t_exit, t1);
        if (t_enter > t_exit) return std::nullopt;
    }
    if (t_exit < 0) return std::nullopt;   // behind the origin
    return t_enter >= 0 ? t_enter : t_exit;  // a ray starting inside hits the far side (as a sphere's)
}

std::optional<double> intersect(const Ray& ray, const Triangle& tr) {
    if (!finite3(tr.a) || !finite3(tr.b) || !finite3(tr.c)) return std::nullopt;
    const Vec3 e1 = tr.b - tr.a, e2 = tr.c - tr.a;
    const Vec3 n = glm::cross(e1, e2);
    const double scale = glm::length(e1) * glm::length(e2);
    if (!(glm::length(n) > 1e-12 * scale)) return std::nullopt;   // zero area
    const Vec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (std::fabs(det) <= 1e-12 * scale) return std::nullopt;     // the ray is in the triangle's plane or parallel
    const double inv = 1 / det;
    const Vec3 s = ray.origin - tr.a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0 || u > 1) return std::nullopt;
    const Vec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.direction, q) * inv;
    if (v < 0 || u + v > 1) return std::nullopt;
    const double t = glm::dot(e2, q) * inv;
    if (!(t >= 0) || !std::isfinite(t)) return std::nullopt;
    return t;
}

Result<std::optional<Hit>> pick(const Ray& ray, const Scene& scene) {
    using R = Result<std::optional<Hit>>;
    const std::size_t count = scene.spheres.size() + scene.boxes.size() + scene.triangles.size();
    if (count > kMaxPickObjects)
        return R::fail(Errc::Budget, "pick: " + std::to_string(count) + " objects, more than the " +
                                         std::to_string(kMaxPickObjects) + " allowed");
    if (!finite3(ray.origin) || !finite3(ray.direction))
        return R::fail(Errc::Invalid, "pick: the ray must have finite coordinates");
    if (std::fabs(glm::length(ray.direction) - 1) > 1e-9)
        return R::fail(Errc::Invalid, "pick: the ray's direction must have unit length");
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        if (!finite3(s.center) || !std::isfinite(s.radius) || !(s.radius > 0))
            return R::fail(Errc::Invalid, "pick: sphere " + std::to_string(i) + ": the centre must be finite and the radius "
                                          "positive, got radius " + display_short(s.radius));
    }
    for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        const Box& b = scene.boxes[i];
        if (!finite3(b.lo) || !finite3(b.hi) || b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z)
            return R::fail(Errc::Invalid, "pick: box " + std::to_string(i) + ": its corners must be finite with lo <= hi in "
                                          "each of x, y and z");
    }
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
        const Triangle& t = scene.triangles[i];
        const Vec3 n = glm::cross(t.b - t.a, t.c - t.a);
        if (!finite3(t.a) || !finite3(t.b) || !finite3(t.c) ||
            !(glm::length(n) > 1e-12 * glm::length(t.b - t.a) * glm::length(t.c - t.a)))
            return R::fail(Errc::Invalid, "pick: triangle " + std::to_string(i) + ": its corners must be finite and not on "
                                          "one line (zero area)");
    }
    std::optional<Hit> best;
    auto consider = [&](Shape shape, std::size_t i, std::optional<double> t) {
        if (!t || (best && !(*t < best->t))) return;   // ties keep the earlier one
        best = Hit{shape, static_cast<int>(i), *t, ray.origin + *t * ray.direction + 0.0};
    };
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) consider(Shape::Sphere, i, intersect(ray, scene.spheres[i]));
    for (std::size_t i = 0; i < scene.boxes.size(); ++i) consider(Shape::Box, i, intersect(ray, scene.boxes[i]));
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) consider(Shape::Triangle, i, intersect(ray, scene.triangles[i]));
    return best;
}

}  // namespace tl::viewing
