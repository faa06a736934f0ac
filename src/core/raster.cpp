// raster.cpp — convex hull, convex fill and the shaded 3D picture (see raster.hpp).
//
// Section index
//   1. Convex hull
//   2. RgbCanvas and convex fill
//   3. 3D IFS, shaded
#include "raster.hpp"

#include <algorithm>
#include <cmath>

#include "chaos.hpp"

namespace tl {

// ---- 1. Convex hull ----------------------------------------------------------------------------------
Polygon convex_hull(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    if (p.size() < 3) return p;
    auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<Vec2> h(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

// ---- 2. RgbCanvas and convex fill --------------------------------------------------------------------
RgbCanvas::RgbCanvas(int width, int height, const Bounds2& v)
    : w(width), h(height), view(v), depth(size_t(width) * size_t(height), -INFINITY),
      rgb(size_t(width) * size_t(height) * 3, 0), map(size_t(width) * size_t(height), -1) {}

void fill_convex(RgbCanvas& c, const std::vector<Vec2>& p, const Rgb8& col) {
    if (p.empty()) return;
    double ymin = 1e300, ymax = -1e300;
    for (const auto& v : p) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y)) return;   // an overflowed piece: nothing to draw
        ymin = std::min(ymin, v.y); ymax = std::max(ymax, v.y);
    }
    const int r0 = std::max(0, int(std::ceil(std::max(ymin, -1.0) - 0.5)));
    const int r1 = std::min(c.h - 1, int(std::floor(std::min(ymax, double(c.h) + 1) - 0.5)));
    for (int r = r0; r <= r1; ++r) {
        const double yc = r + 0.5;
        double x0 = 1e300, x1 = -1e300;
        for (size_t i = 0; i < p.size(); ++i) {
            const Vec2 a = p[i], b = p[(i + 1) % p.size()];
            if ((a.y <= yc && yc < b.y) || (b.y <= yc && yc < a.y)) {
                const double x = a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y);
                x0 = std::min(x0, x); x1 = std::max(x1, x);
            }
        }
        if (x0 > x1) continue;
        const int c0 = std::max(0, int(std::ceil(std::max(x0, -1.0) - 0.5)));
        const int c1 = std::min(c.w - 1, int(std::ceil(std::min(x1, double(c.w) + 1) - 0.5)) - 1);
        for (int x = c0; x <= c1; ++x) {
            uint8_t* q = &c.rgb[(size_t(r) * size_t(c.w) + size_t(x)) * 3];
            q[0] = col[0]; q[1] = col[1]; q[2] = col[2];
        }
    }
}

// ---- 3. 3D IFS, shaded -----------------------------------------------------------------------------------
Result<ShadedImage> render3d_shaded(const Ifs& ifs, const ShadedOptions& a) {
    using R = Result<ShadedImage>;
    if (a.size < 1 || a.size > 16384) return R::fail(Errc::Range, "the image size must be 1..16384 pixels");
    const Validation checked = validate(ifs);             // the limits and a bounded attractor, for both pictures
    if (!checked.ok()) return checked.error();
    const int W = a.size, H = a.size;
    const glm::dmat4& proj = a.projection;
    const glm::dvec3 light = glm::normalize(glm::dvec3(-0.45, 0.6, 0.66));
    auto shade = [&](const Rgb8& base, double lambert, double fog) {
        const double k = (0.28 + 0.72 * std::max(0.0, lambert)) * fog;
        return Rgb8{uint8_t(std::min(255.0, base[0] * k)), uint8_t(std::min(255.0, base[1] * k)), uint8_t(std::min(255.0, base[2] * k))};
    };
    ShadedImage out;
    out.width = W;
    out.height = H;
    out.rgba.assign(size_t(W) * size_t(H) * 4, 255);
    Bounds2 view = a.view.value_or(Bounds2{});
    if (a.level >= 0) {
        auto pieces = level_pieces(ifs, a.level);
        if (!pieces) return pieces.err();
        auto bb = attractor_bounds3(ifs, 200000, a.seed);
        if (!bb) return bb.err();
        const glm::dvec3 lo = bb->lo, hi = bb->hi;
        struct Face { double depth; std::vector<Vec2> poly; Rgb8 col; };
        std::vector<Face> faces;
        static const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
        Bounds2 b{1e300, -1e300, 1e300, -1e300};
        for (const auto& piece : pieces.value()) {
            glm::dvec3 v[8];
            for (int k = 0; k < 8; ++k) {
                glm::dvec3 q((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
                v[k] = glm::dvec3(proj * glm::dvec4(piece.map.apply(q), 1.0));
                b.xmin = std::min(b.xmin, v[k].x); b.xmax = std::max(b.xmax, v[k].x);
                b.ymin = std::min(b.ymin, v[k].y); b.ymax = std::max(b.ymax, v[k].y);
            }
            const glm::dvec3 centre = 0.125 * (v[0] + v[1] + v[2] + v[3] + v[4] + v[5] + v[6] + v[7]);
            for (const auto& qd : quads) {
                glm::dvec3 n = glm::cross(v[qd[1]] - v[qd[0]], v[qd[3]] - v[qd[0]]);
                const glm::dvec3 fc = 0.25 * (v[qd[0]] + v[qd[1]] + v[qd[2]] + v[qd[3]]);
                if (glm::dot(n, fc - centre) < 0) n = -n;  // outward
                const double len = glm::length(n);
                if (!(len > 0) || n.z <= 0) continue;      // facing away (viewer looks down -z)
                n /= len;
                Face f;
                f.depth = fc.z;
                for (int k : qd) f.poly.emplace_back(v[k].x, v[k].y);
                f.col = shade(map_colour(std::max(0, piece.first)), glm::dot(n, light), 1.0);
                faces.push_back(std::move(f));
            }
        }
        if (!a.view) view = frame_view(b, W, H, 0.04);
        std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.depth < y.depth; });
        RgbCanvas c(W, H, view);
        for (auto& f : faces) {
            for (auto& q : f.poly) q = Vec2(c.px(q.x), c.py(q.y));
            fill_convex(c, f.poly, f.col);
        }
        for (size_t i = 0; i < size_t(W) * size_t(H); ++i) {
            for (int k = 0; k < 3; ++k) out.rgba[i * 4 + size_t(k)] = c.rgb[i * 3 + size_t(k)];
            out.covered += (c.rgb[i * 3] | c.rgb[i * 3 + 1] | c.rgb[i * 3 + 2]) != 0;
        }
    } else {
        ChaosOptions o;
        o.seed = a.seed;
        o.burn_in = a.burn_in;
        o.walkers = a.walkers;
        auto e = ChaosEngine::create(ifs, o);
        if (!e) return e.err();
        if (!a.view) {
            auto bb = attractor_bounds(ifs, 400000, a.seed, proj);
            if (!bb) return bb.err();
            view = frame_view(bb.value(), W, H, 0.04);
        }
        RgbCanvas c(W, H, view);
        const uint64_t n = a.points ? a.points : std::max<uint64_t>(1000000, uint64_t(W) * uint64_t(H) * 40);
        std::vector<float> pts;
        std::vector<uint8_t> maps;
        const size_t chunk = 1 << 18;
        double zmin = 1e300, zmax = -1e300;
        for (uint64_t done = 0; done < n; done += chunk) {
            const size_t m = size_t(std::min<uint64_t>(chunk, n - done));
            pts.resize(m * 3);
            maps.resize(m);
            e.value().points(pts.data(), m, maps.data());
            for (size_t i = 0; i < m; ++i) {
                const glm::dvec4 q = proj * glm::dvec4(pts[i * 3], pts[i * 3 + 1], pts[i * 3 + 2], 1.0);
                const double fx = c.px(q.x), fy = c.py(q.y);
                if (!(fx >= 0 && fx < W && fy >= 0 && fy < H)) continue;
                const size_t idx = size_t(int(fy)) * size_t(W) + size_t(int(fx));
                if (q.z > c.depth[idx]) { c.depth[idx] = float(q.z); c.map[idx] = maps[i]; }
                zmin = std::min(zmin, q.z); zmax = std::max(zmax, q.z);
            }
        }
        const double zr = zmax > zmin ? zmax - zmin : 1.0;
        const double pix = view.width() / W;  // depth units per pixel
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const size_t idx = size_t(y) * size_t(W) + size_t(x);
                uint8_t* q = &out.rgba[idx * 4];
                q[0] = q[1] = q[2] = 0;
                if (c.map[idx] < 0) continue;
                ++out.covered;
                auto dz = [&](int xx, int yy) {
                    if (xx < 0 || yy < 0 || xx >= W || yy >= H) return 0.0;
                    const float d = c.depth[size_t(yy) * size_t(W) + size_t(xx)];
                    return std::isfinite(d) && std::fabs(d - c.depth[idx]) < 4 * pix ? double(d - c.depth[idx]) : 0.0;
                };
                const double gx = 0.5 * (dz(x + 1, y) - dz(x - 1, y)) / pix;  // slope of depth along x (pixels)
                const double gy = -0.5 * (dz(x, y + 1) - dz(x, y - 1)) / pix; // along y (up)
                const glm::dvec3 nrm = glm::normalize(glm::dvec3(-gx, -gy, 1.0));
                const double fog = 0.55 + 0.45 * (c.depth[idx] - zmin) / zr;
                const Rgb8 col = shade(map_colour(c.map[idx]), glm::dot(nrm, light), fog);
                q[0] = col[0]; q[1] = col[1]; q[2] = col[2];
            }
    }
    out.view = view;
    return out;
}

}  // namespace tl
