// ffd.cpp — free-form deformation in the plane and the numbers of #fig=ffd; see ffd.hpp.
// Sections: 1. Bernstein; 2. the lattice; 3. the shape and bend; 4. the corner maps; 5. the figure JSON.
#include "ffd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../display.hpp"
#include "../report2d.hpp"
#include "../solve.hpp"

namespace tl::ffd {

using nlohmann::json;

// ---- 1. Bernstein polynomials ---------------------------------------------------------------------------
double binomial(int n, int k) {
    if (k < 0 || k > n) return 0;
    double c = 1;
    for (int m = 1; m <= k; ++m) c = c * (n - k + m) / m;
    return c;
}
double bernstein(int n, int i, double t) {
    if (i < 0 || i > n) return 0;
    return binomial(n, i) * std::pow(t, i) * std::pow(1 - t, n - i);
}

// ---- 2. The lattice ---------------------------------------------------------------------------------------
Lattice undisturbed(int nu, int nv, Vec2 lo, Vec2 hi) {
    Lattice l;
    l.nu = nu;
    l.nv = nv;
    l.lo = lo;
    l.hi = hi;
    l.points.resize(static_cast<std::size_t>(nu * nv));
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            l.points[static_cast<std::size_t>(j * nu + i)] =
                Vec2(lo.x + (hi.x - lo.x) * i / (nu - 1), lo.y + (hi.y - lo.y) * j / (nv - 1));
    return l;
}
Vec2 lattice_coords(const Lattice& l, Vec2 p) { return (p - l.lo) / (l.hi - l.lo); }
double weight(const Lattice& l, int i, int j, Vec2 p) {
    const Vec2 st = lattice_coords(l, p);
    return bernstein(l.nu - 1, i, st.x) * bernstein(l.nv - 1, j, st.y);
}
Vec2 deform(const Lattice& l, Vec2 p) {
    const Vec2 st = lattice_coords(l, p);
    double bu[kMaxControl], bv[kMaxControl];
    for (int i = 0; i < l.nu; ++i) bu[i] = bernstein(l.nu - 1, i, st.x);
    for (int j = 0; j < l.nv; ++j) bv[j] = bernstein(l.nv - 1, j, st.y);
    Vec2 q(0.0);
    for (int j = 0; j < l.nv; ++j)
        for (int i = 0; i < l.nu; ++i) q += (bu[i] * bv[j]) * l.at(i, j);
    return q;
}

// ---- 3. The shape and straightness -----------------------------------------------------------------------
namespace {
Polyline sampled(Vec2 a, Vec2 b, int n) {
    Polyline p;
    for (int k = 0; k < n; ++k) p.push_back(a + (b - a) * (static_cast<double>(k) / (n - 1)));
    return p;
}
}  // namespace

const Shape& house_shape() {
    static const Shape s = [] {
        Shape sh;
        for (int k = 0; k <= 8; ++k) {
            const double c = 0.5 * k;
            sh.grid.push_back(sampled({c, 0}, {c, 4}, kGridSamples));   // vertical lines x = c
            sh.grid.push_back(sampled({0, c}, {4, c}, kGridSamples));   // horizontal lines y = c
        }
        const Vec2 outline[][2] = {
            {{0.8, 0.5}, {3.2, 0.5}}, {{3.2, 0.5}, {3.2, 2.4}}, {{3.2, 2.4}, {0.8, 2.4}}, {{0.8, 2.4}, {0.8, 0.5}},   // walls
            {{0.6, 2.4}, {2.0, 3.6}}, {{2.0, 3.6}, {3.4, 2.4}},                                                       // roof
            {{1.2, 0.5}, {1.2, 1.7}}, {{1.2, 1.7}, {1.8, 1.7}}, {{1.8, 1.7}, {1.8, 0.5}},                             // door (left)
            {{2.3, 1.3}, {2.9, 1.3}}, {{2.9, 1.3}, {2.9, 1.9}}, {{2.9, 1.9}, {2.3, 1.9}}, {{2.3, 1.9}, {2.3, 1.3}},   // window
        };
        for (const auto& e : outline) sh.outline.push_back(sampled(e[0], e[1], kOutlineSamples));
        return sh;
    }();
    return s;
}

double bend(const Polyline& line) {
    if (line.size() < 3) return 0;
    const Vec2 a = line.front(), d = line.back() - a;
    const double len = glm::length(d);
    double m = 0;
    for (const Vec2& p : line) {
        const Vec2 r = p - a;
        m = std::max(m, len > 0 ? std::fabs(d.x * r.y - d.y * r.x) / len : glm::length(r));
    }
    return m;
}

// ---- 4. The corner maps -------------------------------------------------------------------------------------
Result<Mat3> corner_affine(const Lattice& l) {
    const Vec2 a(l.lo.x, l.lo.y), b(l.hi.x, l.lo.y), c(l.lo.x, l.hi.y);
    const std::array<PointPair, 3> pairs{PointPair{a, l.at(0, 0)}, PointPair{b, l.at(l.nu - 1, 0)}, PointPair{c, l.at(0, l.nv - 1)}};
    const Vec2 u = pairs[1].to - pairs[0].to, v = pairs[2].to - pairs[0].to;
    const double scale = std::max({glm::length(u), glm::length(v), 1e-300});
    if (std::fabs(u.x * v.y - u.y * v.x) <= kTol * scale * scale)
        return Result<Mat3>::fail(Errc::Degenerate, "the three corner control points are on one line: no affine map of the plane");
    return solve_affine(pairs);
}
Result<Mat3> corner_projective(const Lattice& l) {
    const std::array<PointPair, 4> pairs{PointPair{l.lo, l.at(0, 0)}, PointPair{{l.hi.x, l.lo.y}, l.at(l.nu - 1, 0)},
                                         PointPair{l.hi, l.at(l.nu - 1, l.nv - 1)}, PointPair{{l.lo.x, l.hi.y}, l.at(0, l.nv - 1)}};
    auto h = solve_projective(pairs);
    if (!h) return Result<Mat3>::fail(Errc::Degenerate, "three of the four corner control points are on one line: no homography");
    return h;
}

// ---- 5. The figure JSON ----------------------------------------------------------------------------------------
namespace {
json p2(Vec2 v) { return json::array({no_negative_zero(v.x), no_negative_zero(v.y)}); }
json lines_json(const std::vector<Polyline>& ls) {
    json a = json::array();
    for (const auto& l : ls) {
        json pl = json::array();
        for (const Vec2& p : l) pl.push_back(p2(p));
        a.push_back(pl);
    }
    return a;
}
template <class F>
std::vector<Polyline> mapped(const std::vector<Polyline>& ls, F f) {
    std::vector<Polyline> out;
    for (const auto& l : ls) {
        Polyline q;
        for (const Vec2& p : l) q.push_back(f(p));
        out.push_back(q);
    }
    return out;
}
double max_bend(const std::vector<Polyline>& ls, int* index = nullptr) {
    double m = 0;
    for (std::size_t k = 0; k < ls.size(); ++k) {
        const double b = bend(ls[k]);
        if (b > m) { m = b; if (index) *index = static_cast<int>(k); }
    }
    return m;
}
// A bend below the rounding of the coordinates (1e-10 of the shape's size) is 0: a straight line stays straight.
double clean_bend(double b, double size) { return b <= 1e-10 * std::max(1.0, size) ? 0.0 : b; }
json rows(const Mat3& m, int nrows) {
    json r = json::array();
    for (int i = 0; i < nrows; ++i) r.push_back({no_negative_zero(at(m, i, 0)), no_negative_zero(at(m, i, 1)), no_negative_zero(at(m, i, 2))});
    return r;
}
}  // namespace

json ffd_figure(const json& in) {
    if (!in.is_object()) return field_error_json(Errc::Invalid, "input", "the inputs must be a JSON object");
    int n[2] = {3, 3};
    const char* keys[2] = {"nu", "nv"};
    for (int k = 0; k < 2; ++k) {
        if (!in.contains(keys[k])) continue;
        const json& v = in[keys[k]];
        if (!v.is_number_integer() || v.get<long long>() < kMinControl || v.get<long long>() > kMaxControl)
            return field_error_json(Errc::Range, keys[k], std::string("the lattice must have ") + std::to_string(kMinControl) + " to " +
                                                         std::to_string(kMaxControl) + " control points along " + (k ? "y" : "x"));
        n[k] = static_cast<int>(v.get<long long>());
    }
    Lattice l = undisturbed(n[0], n[1]);
    const Lattice rest = l;
    if (in.contains("control")) {
        const json& c = in["control"];
        if (!c.is_array() || c.size() != l.points.size())
            return field_error_json(Errc::Invalid, "control", "the lattice needs " + std::to_string(l.points.size()) + " control points");
        for (std::size_t k = 0; k < c.size(); ++k) {
            const json& p = c[k];
            const bool ok = p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number() &&
                            std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>()) &&
                            std::fabs(p[0].get<double>()) <= kMaxAbs && std::fabs(p[1].get<double>()) <= kMaxAbs;
            if (!ok)
                return field_error_json(Errc::Range, "control",
                                   "control point " + std::to_string(k) + " must be two numbers between −" + display_number(kMaxAbs) +
                                       " and " + display_number(kMaxAbs), static_cast<int>(k));
            l.points[k] = Vec2(p[0].get<double>(), p[1].get<double>());
        }
    }
    const Shape& sh = house_shape();
    json j;
    j["nu"] = l.nu;
    j["nv"] = l.nv;
    j["degree"] = {l.nu - 1, l.nv - 1};
    j["box"] = {{"lo", p2(l.lo)}, {"hi", p2(l.hi)}};
    json ctl = json::array(), rst = json::array();
    for (std::size_t k = 0; k < l.points.size(); ++k) { ctl.push_back(p2(l.points[k])); rst.push_back(p2(rest.points[k])); }
    j["control"] = ctl;
    j["rest"] = rst;
    j["shape"] = {{"grid", lines_json(sh.grid)}, {"outline", lines_json(sh.outline)}};
    double size = 4;
    for (const Vec2& p : l.points) size = std::max({size, std::fabs(p.x), std::fabs(p.y)});

    // the FFD
    const auto fg = mapped(sh.grid, [&](Vec2 p) { return deform(l, p); });
    const auto fo = mapped(sh.outline, [&](Vec2 p) { return deform(l, p); });
    int gi = 0, oi = 0;
    const double bg = clean_bend(max_bend(fg, &gi), size), bo = clean_bend(max_bend(fo, &oi), size);
    j["ffd"] = {{"grid", lines_json(fg)}, {"outline", lines_json(fo)}, {"bend", std::max(bg, bo)},
                {"bend_line", {{"kind", bg >= bo ? "grid" : "outline"}, {"index", bg >= bo ? gi : oi}}}};

    // the affine case
    if (auto a = corner_affine(l)) {
        const auto ag = mapped(sh.grid, [&](Vec2 p) { return apply_point(*a, p).point; });
        const auto ao = mapped(sh.outline, [&](Vec2 p) { return apply_point(*a, p).point; });
        j["affine"] = {{"ok", true}, {"matrix", rows(*a, 2)}, {"grid", lines_json(ag)}, {"outline", lines_json(ao)},
                       {"bend", clean_bend(std::max(max_bend(ag), max_bend(ao)), size)}};
    } else {
        j["affine"] = {{"ok", false}, {"note", a.error()}};
    }
    // the projective case: drawn only when no point of the shape goes to (or past) the line at infinity
    if (auto h = corner_projective(l)) {
        bool finite = true;
        double wsign = 0;
        auto img = [&](Vec2 p) {
            const Image im = apply_point(*h, p);
            const double w = im.homogeneous.z;
            if (im.at_infinity || im.vanishes || (wsign != 0 && w * wsign <= 0) || std::fabs(w) < 1e-9) finite = false;
            if (wsign == 0) wsign = w > 0 ? 1 : -1;
            return finite ? im.point : Vec2(0.0);
        };
        const auto pg = mapped(sh.grid, img);
        const auto po = mapped(sh.outline, img);
        if (finite)
            j["projective"] = {{"ok", true}, {"matrix", rows(*h, 3)}, {"grid", lines_json(pg)}, {"outline", lines_json(po)},
                               {"bend", clean_bend(std::max(max_bend(pg), max_bend(po)), size)}};
        else
            j["projective"] = {{"ok", false}, {"matrix", rows(*h, 3)},
                               {"note", "the homography of these four corners sends part of the shape to the line at infinity "
                                        "(the corner quadrilateral is not convex)"}};
    } else {
        j["projective"] = {{"ok", false}, {"note", h.error()}};
    }
    return j;
}

}  // namespace tl::ffd
