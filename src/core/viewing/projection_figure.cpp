// projection_figure.cpp — the numbers of #fig=projection; see projection_figure.hpp.
#include "projection_figure.hpp"

#include <array>
#include <cmath>
#include <string>

#include "../display.hpp"
#include "../report2d.hpp"
#include "viewing.hpp"
#include "viewing_report.hpp"

namespace tl::viewing {

using nlohmann::json;

namespace {
// The scene: a box x in [-0.5, 1.5], y in [-0.5, 1], z in [2, 4] (in front of both eyes for every d > 0).
// Corners: bit 0 x, bit 1 y, bit 2 z (0 = low, 1 = high).
constexpr double kBoxLo[3] = {-0.5, -0.5, 2.0};
constexpr double kBoxHi[3] = {1.5, 1.0, 4.0};
Vec3 corner(int i) {
    return {(i & 1) ? kBoxHi[0] : kBoxLo[0], (i & 2) ? kBoxHi[1] : kBoxLo[1], (i & 4) ? kBoxHi[2] : kBoxLo[2]};
}
// The images of the 8 corners under m: (image | null when w = 0, w).
std::pair<json, json> images(const Mat4& m) {
    json img = json::array(), w = json::array();
    bool any_missing = false;
    for (int i = 0; i < kProjectionFigurePoints; ++i) {
        const Divided dv = perspective_divide(m * Vec4(corner(i), 1.0));
        w.push_back(no_negative_zero(dv.clip.w));
        if (dv.vanishes || dv.side == Side::EyePlane) any_missing = true;
        else img.push_back(vec_json(dv.ndc));
    }
    return {any_missing ? json(nullptr) : img, w};
}
json point_image(const Mat4& m, Vec3 p) {
    const Divided dv = perspective_divide(m * Vec4(p, 1.0));
    const bool has = !dv.vanishes && dv.side != Side::EyePlane;
    return {{"clip", vec_json(dv.clip)}, {"image", has ? vec_json(dv.ndc) : json(nullptr)}};
}
}  // namespace

json projection_figure(double d, bool infinite, int point_index) {
    if (!infinite) {
        if (!std::isfinite(d) || d <= 0 || d > kProjectionFigureMaxD)
            return field_error_json(Errc::Range, "d",
                               "d must be a number in (0, " + display_number(kProjectionFigureMaxD) +
                                   "] or ∞ (the image plane in front of the eye)" +
                                   (std::isfinite(d) ? ", not " + display_number(d) : std::string()));
    }
    if (point_index < 0 || point_index >= kProjectionFigurePoints)
        return field_error_json(Errc::Range, "point", "the point must be one of the box's 8 corners (0 to 7)");
    Mat4 simple, alternate;
    if (infinite) {
        simple = from_rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0});   // P(d) as d -> infinity
        alternate = rpi_ortho();
    } else {
        simple = *rpi_perspective(d);
        alternate = *rpi_alternate(d);
    }
    json j;
    j["d"] = infinite ? json(nullptr) : json(d);
    j["infinite"] = infinite;
    json pts = json::array(), edges = json::array();
    for (int i = 0; i < kProjectionFigurePoints; ++i) pts.push_back(vec_json(corner(i)));
    for (int i = 0; i < kProjectionFigurePoints; ++i)
        for (int b = 1; b < kProjectionFigurePoints; b <<= 1)
            if (!(i & b)) edges.push_back({i, i | b});
    j["scene"] = {{"points", pts}, {"edges", edges}};
    const auto [simg, sw] = images(simple);
    const auto [aimg, aw] = images(alternate);
    const std::string ds = infinite ? std::string("∞") : display_number(d);
    j["simple"] = {{"name", "P(d)"}, {"matrix", matrix_rows_json(simple)}, {"eye", vec_json({0, 0, 0})},
                   {"plane_z", infinite ? json(nullptr) : json(d)}, {"image", simg}, {"w", sw},
                   {"note", infinite ? std::string("as d → ∞ the image plane z = d goes to infinity: the last row of P(d) "
                                                   "becomes 0 0 0 0, every w = 0 and there is no picture")
                                     : "the eye at the origin, the image plane z = " + ds +
                                           ": (x, y, z) → (d·x/z, d·y/z, d); the picture grows with d"}};
    j["alternate"] = {{"name", infinite ? "Po" : "Pa(d)"}, {"matrix", matrix_rows_json(alternate)},
                      {"eye", infinite ? json(nullptr) : vec_json({0, 0, -d})}, {"plane_z", 0}, {"image", aimg}, {"w", aw},
                      {"note", infinite ? std::string("d = ∞: the eye is infinitely far, the projectors are parallel to z "
                                                      "and Pa(d) is the orthographic Po: (x, y, z) → (x, y, 0)")
                                        : "the eye at (0, 0, −" + ds +
                                              "), the image plane z = 0: (x, y, z) → (x, y, 0) / (z/d + 1); "
                                              "Pa(d) − Po has 1/d in row 4, column 3"}};
    j["pa_minus_po"] = infinite ? 0.0 : 1.0 / d;
    const Vec3 p = corner(point_index);
    j["point"] = {{"index", point_index}, {"object", vec_json(p)}, {"simple", point_image(simple, p)},
                  {"alternate", point_image(alternate, p)}};
    return j;
}

json depth_figure(double n, double f, double a, double b) {
    if (!std::isfinite(n) || n <= 0 || n >= kDepthFigureMaxFar)
        return field_error_json(Errc::Range, "near", "near must be a number above 0 and below " + display_number(kDepthFigureMaxFar));
    if (!std::isfinite(f) || f <= n || f > kDepthFigureMaxFar)
        return field_error_json(Errc::Range, "far", "far must be a number above near (" + display_number(n) + ") and at most " +
                                                   display_number(kDepthFigureMaxFar));
    const std::pair<const char*, double> pts[2] = {{"a", a}, {"b", b}};
    for (const auto& [name, v] : pts)
        if (!std::isfinite(v) || v < n || v > f)
            return field_error_json(Errc::Range, name, std::string("the distance of ") + (name[0] == 'a' ? "A" : "B") +
                                                      " must be between near (" + display_number(n) + ") and far (" +
                                                      display_number(f) + ")");
    json curve = json::array();
    for (int i = 0; i < kDepthFigureSamples; ++i) {
        const double dist = n + (f - n) * i / (kDepthFigureSamples - 1);
        curve.push_back({no_negative_zero(dist), no_negative_zero(*ndc_depth(-dist, n, f)),
                         no_negative_zero(*ndc_depth(-dist, n, f, Projection::Orthographic))});
    }
    json ja = *depth_json(-a, n, f), jb = *depth_json(-b, n, f);
    json j;
    j["near"] = n;
    j["far"] = f;
    j["curve"] = curve;
    j["a"] = ja;
    j["b"] = jb;
    const double za = ja["z_ndc"], zb = jb["z_ndc"];
    j["order_kept"] = (a < b && za < zb) || (a > b && za > zb) || (a == b && za == zb);
    return j;
}

}  // namespace tl::viewing
