// picking.hpp — unproject (window -> world, as gluUnProject), the ray through a pixel, and the nearest hit
// of a ray among spheres, axis-aligned boxes and triangles. Conventions as viewing.hpp.
#pragma once
#include <optional>
#include <vector>

#include "viewing.hpp"

namespace tl::viewing {

// A world point from a window point (px, py up, depth in [0, 1]): ndc = window_to_ndc, then
// inverse(P V) (ndc, 1) and the divide. Errc::Singular when P V has no inverse (RPI's Po, P(d) and Pa(d)
// are singular: they flatten space onto the image plane), Errc::Degenerate when the point comes back at
// infinity (w = 0), Errc::Invalid for a non-finite input.
Result<Vec3> unproject(Vec3 window, const Mat4& projection, const Mat4& view, const Viewport& vp);
// The same from NDC (no viewport).
Result<Vec3> unproject_ndc(Vec3 ndc, const Mat4& projection, const Mat4& view);

// A ray: origin + t direction, t >= 0, direction of unit length.
struct Ray {
    Vec3 origin{0.0};
    Vec3 direction{0.0, 0.0, -1.0};
};
// The world ray through a pixel (px, py up): origin on the near plane (unproject at depth 0), direction
// towards the far plane's point (depth 1), normalized. For a perspective P the ray passes through the eye
// (all rays of a picture meet there); for an orthographic one all rays are parallel to the view direction.
// Errors as unproject.
Result<Ray> pixel_ray(double px, double py, const Mat4& projection, const Mat4& view, const Viewport& vp);
// The same from an NDC point (x, y in [-1, 1]).
Result<Ray> ndc_ray(double x_ndc, double y_ndc, const Mat4& projection, const Mat4& view);

// The objects a ray can hit.
struct Sphere { Vec3 center{0.0}; double radius = 1; };          // radius > 0
struct Box { Vec3 lo{-1.0}; Vec3 hi{1.0}; };                      // axis-aligned, lo <= hi in each axis
struct Triangle { Vec3 a{0.0}, b{1.0, 0.0, 0.0}, c{0.0, 1.0, 0.0}; };  // non-degenerate (area > 0)
struct Scene {
    std::vector<Sphere> spheres;
    std::vector<Box> boxes;
    std::vector<Triangle> triangles;
};
enum class Shape { Sphere, Box, Triangle };
const char* shape_name(Shape s);                          // "sphere", "box", "triangle" (JSON)

// The smallest t >= 0 where the ray meets the object (the entry point; a ray starting inside a sphere or
// box hits its far side), or none. Degenerate objects (radius <= 0, lo > hi, zero-area triangle, non-finite)
// are never hit; pick() refuses them instead.
std::optional<double> intersect(const Ray& ray, const Sphere& s);
std::optional<double> intersect(const Ray& ray, const Box& b);      // slabs
std::optional<double> intersect(const Ray& ray, const Triangle& t); // Moller-Trumbore, both faces

struct Hit {
    Shape shape = Shape::Sphere;
    int index = 0;           // into the Scene's vector of that shape
    double t = 0;            // distance along the (unit) ray
    Vec3 point{0.0};         // origin + t direction
};
// The nearest hit (smallest t; ties: spheres, then boxes, then triangles, lower index first), or none
// ("no hit"). Errc::Invalid for a non-unit/non-finite ray or a degenerate object (the message names it:
// "sphere 2: radius must be positive"), Errc::Budget for more than kMaxPickObjects objects.
Result<std::optional<Hit>> pick(const Ray& ray, const Scene& scene);

}  // namespace tl::viewing
