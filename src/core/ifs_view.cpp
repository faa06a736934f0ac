// ifs_view.cpp — start shapes, the adaptive size search and one histogram of an IFS (see ifs_view.hpp).
//
// Section index
//   1. Start shapes by name
//   2. The adaptive piece-size search
//   3. One histogram of an IFS
#include "ifs_view.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "raster.hpp"

namespace tl {

// ---- 1. Start shapes by name ------------------------------------------------------------------------
Result<StartShape> parse_start_shape(const std::string& name) {
    if (name == "box") return StartShape::Box;
    if (name == "square") return StartShape::Square;
    if (name == "triangle") return StartShape::Triangle;
    return Result<StartShape>::fail("start shape '" + name + "': expected box, square or triangle");
}

Polygon start_polygon(StartShape shape, Bounds2 box) {
    switch (shape) {
        case StartShape::Square: return unit_square();
        case StartShape::Triangle: return unit_triangle();
        case StartShape::Box: break;
    }
    if (!(box.width() > 0)) { box.xmin -= 1e-3; box.xmax += 1e-3; }
    if (!(box.height() > 0)) { box.ymin -= 1e-3; box.ymax += 1e-3; }
    return rect_polygon(box);
}

// ---- 2. The adaptive piece-size search ------------------------------------------------------------------
Result<AdaptiveFit> rasterize_adaptive_fit(const Ifs& ifs, const Polygon& start, Histogram& h, double pixels,
                                           double max_pixels, size_t cap) {
    const double unit = pixel_size(h.view, h.width, h.height);
    AdaptiveFit fit;
    fit.pixels = pixels;
    while (fit.pixels * 2 <= max_pixels) {
        auto n = count_adaptive(ifs, start, fit.pixels * unit, cap);
        if (n.ok() || n.code() != Errc::Budget) break;   // fits, or fails for a reason a larger size does not cure
        fit.pixels *= 2;
    }
    auto st = rasterize_adaptive(ifs, start, fit.pixels * unit, h, cap);
    if (!st) return st.err();
    fit.stats = st.value();
    return fit;
}

// ---- 3. One histogram of an IFS ---------------------------------------------------------------------------
namespace {
// The level-k pieces as polygons: 2D images of the start polygon, 3D convex hulls of the projected
// images of the start box (the unit cube for Square, else the attractor's box).
Result<Level> level_polygons(const Ifs& ifs, const ImageRequest& q) {
    auto pieces = level_pieces(ifs, q.level, q.cap);
    if (!pieces) return pieces.err();
    Level level;
    level.level = q.level;
    if (ifs.dim == 2) {
        Bounds2 box{0, 1, 0, 1};                          // only Box needs the attractor's
        if (q.start == StartShape::Box) {
            auto bb = attractor_bounds(ifs, 200000, q.seed);
            if (!bb) return bb.err();
            box = bb.value();
        }
        const Polygon start = start_polygon(q.start, box);
        for (const auto& p : pieces.value()) {
            Polygon poly;
            for (const auto& v : start) poly.push_back(p.map.apply(v));
            level.pieces.push_back(std::move(poly));
            level.first.push_back(p.first);
        }
    } else {
        glm::dvec3 lo(0.0), hi(1.0);
        if (q.start != StartShape::Square) {
            auto bb = attractor_bounds3(ifs, 200000, q.seed);
            if (!bb) return bb.err();
            lo = bb->lo; hi = bb->hi;
        }
        for (const auto& p : pieces.value()) {
            std::vector<Vec2> pts;
            for (int c = 0; c < 8; ++c) {
                const glm::dvec3 v((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
                const glm::dvec4 r = q.projection * glm::dvec4(p.map.apply(v), 1.0);
                pts.emplace_back(r.x, r.y);
            }
            level.pieces.push_back(convex_hull(pts));
            level.first.push_back(p.first);
        }
    }
    return level;
}
}  // namespace

Result<IfsImage> render_ifs_histogram(const Ifs& ifs, const ImageRequest& q) {
    using R = Result<IfsImage>;
    if (q.width < 1 || q.height < 1 || q.width > 16384 || q.height > 16384)
        return R::fail(Errc::Range, "the image size must be 1..16384 pixels on each side");
    if (q.view && !q.view->valid()) return R::fail("the view window must have finite xmin < xmax and ymin < ymax");
    const Validation checked = validate(ifs);             // every algorithm: the limits and a bounded attractor
    if (!checked.ok()) return checked.error();
    const int W = q.width, H = q.height;
    const int planes = std::clamp(int(ifs.maps.size()), 0, std::max(0, q.max_planes));
    IfsImage out;
    switch (q.algorithm) {
        case ImageAlgorithm::Adaptive: {
            // every f_{i1}∘…∘f_{ik}(start) subdivided until it is at most piece_pixels across; the view
            // frames the attractor as the chaos game does (same view)
            if (ifs.dim != 2) return R::fail("the adaptive algorithm draws 2D IFS only");
            auto bb = attractor_bounds(ifs, q.bounds_points, q.seed);
            if (!bb) return bb.err();
            const Polygon start = start_polygon(q.start, bb.value());
            out.hist = Histogram::make(W, H, q.view ? *q.view : frame_view(bb.value(), W, H, 0.04), planes);
            auto fit = rasterize_adaptive_fit(ifs, start, out.hist, q.piece_pixels, q.max_piece_pixels, q.cap);
            if (!fit) return fit.err();
            out.adaptive = fit.value();
            break;
        }
        case ImageAlgorithm::Level: {
            auto level = level_polygons(ifs, q);
            if (!level) return level.err();
            Bounds2 view;
            if (q.view) {
                view = *q.view;
            } else {
                Bounds2 b{1e300, -1e300, 1e300, -1e300};
                for (const auto& poly : level->pieces)
                    for (const auto& v : poly) {
                        b.xmin = std::min(b.xmin, v.x); b.xmax = std::max(b.xmax, v.x);
                        b.ymin = std::min(b.ymin, v.y); b.ymax = std::max(b.ymax, v.y);
                    }
                view = frame_view(b, W, H, 0.04);
            }
            out.hist = Histogram::make(W, H, view, planes);
            out.pieces = level->pieces.size();
            rasterize_level(level.value(), out.hist);
            break;
        }
        case ImageAlgorithm::Chaos: {
            ChaosOptions o;
            o.seed = q.seed;
            o.burn_in = q.burn_in;
            o.walkers = q.walkers;
            o.projection = q.projection;
            auto e = ChaosEngine::create(ifs, o);
            if (!e) return e.err();
            Bounds2 view;
            if (q.view) {
                view = *q.view;
            } else {
                auto bb = attractor_bounds(ifs, q.bounds_points, q.seed, q.projection);
                if (!bb) return bb.err();
                view = frame_view(bb.value(), W, H, 0.04);
            }
            out.hist = Histogram::make(W, H, view, planes);
            const uint64_t n = q.points ? q.points : std::max<uint64_t>(1000000, uint64_t(W) * uint64_t(H) * 40);
            e.value().run(out.hist, n);
            break;
        }
    }
    return out;
}

}  // namespace tl
