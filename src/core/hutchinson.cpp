// hutchinson.cpp — see hutchinson.hpp for the section index.
#include "hutchinson.hpp"

#include "display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tl {

// ---- 1. Start shapes ------------------------------------------------------------------------------------
Polygon unit_square() { return {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}; }
Polygon unit_triangle() { return {Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(3.0) / 2)}; }
Polygon rect_polygon(const Bounds2& b) {
    return {Vec2(b.xmin, b.ymin), Vec2(b.xmax, b.ymin), Vec2(b.xmax, b.ymax), Vec2(b.xmin, b.ymax)};
}

Result<size_t> piece_count(size_t maps, int level, size_t cap) {
    using R = Result<size_t>;
    if (maps == 0) return R::fail("the IFS has no maps: add at least one map");
    if (level < 0) return R::fail("level " + std::to_string(level) + " is negative: choose a level >= 0");
    size_t n = 1;
    int max_level = -1;  // largest level within the cap
    bool over = false;
    for (int k = 0; k <= level; ++k) {
        if (k > 0) {
            if (n > cap / maps) { over = true; break; }
            n *= maps;
        }
        if (n > cap) { over = true; break; }
        max_level = k;
        if (maps == 1) { max_level = level; break; }
    }
    if (!over) return n;
    // the count itself, for the message (saturating)
    const std::string count = display_number(std::pow(double(maps), double(level)));
    return R::fail(Errc::Budget, "level " + std::to_string(level) + " of a " + std::to_string(maps) + "-map IFS has " +
                   std::to_string(maps) + "^" + std::to_string(level) + " = " + count + " pieces, more than the cap of " +
                   std::to_string(cap) + ": choose level <= " + std::to_string(std::max(0, max_level)));
}

// ---- 2. Composed maps -------------------------------------------------------------------------------------
Result<std::vector<LevelPiece>> level_pieces(const Ifs& ifs, int level, size_t cap) {
    auto n = piece_count(ifs.maps.size(), level, cap);
    if (!n) return n.err();
    std::vector<LevelPiece> cur(1);
    cur[0].map = IfsMap{};
    for (int k = 0; k < level; ++k) {
        std::vector<LevelPiece> next;
        next.reserve(cur.size() * ifs.maps.size());
        for (size_t i = 0; i < ifs.maps.size(); ++i)
            for (const auto& q : cur) {
                LevelPiece p;
                p.map = compose(q.map, ifs.maps[i]);  // first q, then f_i: f_i ∘ q
                p.first = int(i);
                next.push_back(p);
            }
        cur.swap(next);
    }
    return cur;
}

// ---- 3. Polygons ---------------------------------------------------------------------------------------------
Result<Level> hutchinson_level(const Ifs& ifs, const Polygon& start, int level, size_t cap) {
    using R = Result<Level>;
    if (start.size() < 2) return R::fail("the start shape needs at least 2 vertices");
    auto pieces = level_pieces(ifs, level, cap);
    if (!pieces) return pieces.err();
    Level out;
    out.level = level;
    out.pieces.reserve(pieces.value().size());
    for (const auto& p : pieces.value()) {
        Polygon poly;
        poly.reserve(start.size());
        for (const Vec2& v : start) poly.push_back(p.map.apply(v));
        out.pieces.push_back(std::move(poly));
        out.first.push_back(p.first);
    }
    return out;
}

Result<std::vector<Level>> hutchinson_levels(const Ifs& ifs, const Polygon& start, int k, size_t cap) {
    using R = Result<std::vector<Level>>;
    auto last = piece_count(ifs.maps.size(), k, cap);
    if (!last) return last.err();
    size_t total = 0;
    for (int j = 0; j <= k; ++j) {
        total += piece_count(ifs.maps.size(), j, cap).value();
        if (total > cap)
            return R::fail(Errc::Budget, "levels 0.." + std::to_string(k) + " together have " + std::to_string(total) +
                           "+ pieces, more than the cap of " + std::to_string(cap) + ": choose a lower level");
    }
    std::vector<Level> levels;
    for (int j = 0; j <= k; ++j) {
        auto l = hutchinson_level(ifs, start, j, cap);
        if (!l) return l.err();
        levels.push_back(std::move(l.value()));
    }
    return levels;
}

// ---- 4. Adaptive pieces ----------------------------------------------------------------------------------------
namespace {
constexpr int kMaxAdaptiveDepth = 100000;  // a piece still too large after this many compositions: error

std::string num(double v) { return display_short(v); }  // a short number in a sentence (display.hpp)

// "; map 2 does not contract (factor 1.2 >= 1), so its pieces need not shrink" for every such map, or "".
std::string non_contracting_hint(const Ifs& ifs) {
    std::string s;
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const double f = contraction_factor(ifs.maps[i], ifs.dim);
        if (!(f < 1.0)) s += "; map " + std::to_string(i + 1) + " does not contract (factor " + num(f) + " >= 1)";
    }
    if (!s.empty()) s += ", so its pieces need not shrink";
    return s;
}
}  // namespace

double polygon_diameter(const Polygon& p) {
    double d2 = 0;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j) {
            const double dx = p[i].x - p[j].x, dy = p[i].y - p[j].y, q = dx * dx + dy * dy;
            if (std::isnan(q)) return q;  // a NaN vertex (overflowed piece): NaN, never "small enough"
            d2 = std::max(d2, q);
        }
    return std::sqrt(d2);
}

double pixel_size(const Bounds2& view, int width, int height) {
    if (width <= 0 || height <= 0) return 0;
    return std::max(view.width() / width, view.height() / height);
}

namespace {
// The adaptive traversal: calls emit(polygon, first, depth) for every piece in lexicographic word order;
// success, or the error (Errc::Budget when the cap is passed: a larger piece size may fit).
template <class Emit>
Result<void> adaptive_walk(const Ifs& ifs, const Polygon& start, double max_piece_size, size_t cap, Emit&& emit) {
    using R = Result<void>;
    if (ifs.maps.empty()) return R::fail("the IFS has no maps: add at least one map");
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const IfsMap& f = ifs.maps[i];
        bool finite = true;
        for (double v : f.m) finite = finite && std::isfinite(v);
        for (double v : f.t) finite = finite && std::isfinite(v);
        if (!finite) return R::fail("map " + std::to_string(i + 1) + " has a coefficient that is not finite");
    }
    if (start.size() < 2) return R::fail("the start shape needs at least 2 vertices");
    if (!(max_piece_size > 0) || !std::isfinite(max_piece_size))
        return R::fail(Errc::Range, "the piece size " + num(max_piece_size) + " must be a finite number > 0");
    for (const Vec2& v : start)
        if (!std::isfinite(v.x) || !std::isfinite(v.y)) return R::fail("the start shape has a vertex that is not finite");

    // Depth-first over the words i1 i2 … ik: one frame per level of the current word (memory = depth).
    struct Frame { IfsMap map; int first; int next; };
    std::vector<Frame> stack;
    const int m = int(ifs.maps.size());
    Polygon poly(start.size());
    size_t emitted = 0;
    Error error;
    // Emits the piece of `map` or pushes a frame to subdivide it; false on an error.
    auto examine = [&](const IfsMap& map, int depth, int first) {
        for (size_t i = 0; i < start.size(); ++i) poly[i] = map.apply(start[i]);
        const double d = polygon_diameter(poly);
        if (d <= max_piece_size) {
            if (emitted >= cap) {
                error = Error{Errc::Budget,
                              "the adaptive deterministic algorithm needs more than " + std::to_string(cap) +
                                  " pieces to make every piece at most " + num(max_piece_size) + " across" +
                                  non_contracting_hint(ifs) + ": choose a larger piece size or raise the cap"};
                return false;
            }
            ++emitted;
            emit(poly, first, depth);
            return true;
        }
        if (depth >= kMaxAdaptiveDepth) {
            error = Error{Errc::Invalid,
                          "the adaptive deterministic algorithm reached level " + std::to_string(depth) +
                              " with a piece still " + num(d) + " across (more than " + num(max_piece_size) + ")" +
                              non_contracting_hint(ifs) + ": choose a larger piece size or maps that contract"};
            return false;
        }
        stack.push_back(Frame{map, first, 0});
        return true;
    };
    if (!examine(IfsMap{}, 0, -1)) return error;
    while (!stack.empty()) {
        Frame& top = stack.back();
        if (top.next == m) { stack.pop_back(); continue; }
        const int j = top.next++;
        const IfsMap child = compose(ifs.maps[size_t(j)], top.map);  // first f_j, then the word so far
        const int first = stack.size() == 1 ? j : top.first;
        if (!examine(child, int(stack.size()), first)) return error;
    }
    return {};
}
}  // namespace

Result<Level> hutchinson_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, size_t cap) {
    Level out;
    auto walked = adaptive_walk(ifs, start, max_piece_size, cap, [&](const Polygon& p, int first, int depth) {
        out.pieces.push_back(p);
        out.first.push_back(first);
        out.depth.push_back(depth);
        out.level = std::max(out.level, depth);
    });
    if (!walked) return walked.err();
    return out;
}

// ---- 5. Rasterizing ------------------------------------------------------------------------------------------
namespace {
// double -> int without undefined behaviour for huge or NaN values (clamped to +-2^30).
int clampi(double v) {
    if (!(v > -1073741824.0)) return -1073741824;
    if (!(v < 1073741824.0)) return 1073741824;
    return int(v);
}

void mark(Histogram& h, int c, int r, int first) {
    if (c < 0 || r < 0 || c >= h.width || r >= h.height) return;
    const size_t idx = size_t(r) * size_t(h.width) + size_t(c);
    if (h.counts[idx] < 0xFFFFFFFFu) ++h.counts[idx];
    if (h.planes > 0) {
        const int plane = std::clamp(first < 0 ? 0 : first, 0, h.planes - 1);
        ++h.map_counts[size_t(plane) * h.counts.size() + idx];
    }
}

// Pixel-centre scanline fill of one polygon in pixel coordinates. Returns the pixels marked.
size_t fill(Histogram& h, const std::vector<Vec2>& p, int first) {
    double ymin = p[0].y, ymax = p[0].y;
    for (const auto& v : p) { ymin = std::min(ymin, v.y); ymax = std::max(ymax, v.y); }
    const int r0 = std::max(0, clampi(std::ceil(ymin - 0.5))), r1 = std::min(h.height - 1, clampi(std::floor(ymax - 0.5)));
    size_t marked = 0;
    std::vector<double> xs;
    for (int r = r0; r <= r1; ++r) {
        const double yc = r + 0.5;
        xs.clear();
        for (size_t i = 0; i < p.size(); ++i) {
            const Vec2 a = p[i], b = p[(i + 1) % p.size()];
            if ((a.y <= yc && yc < b.y) || (b.y <= yc && yc < a.y)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t i = 0; i + 1 < xs.size(); i += 2) {
            const int c0 = std::max(0, clampi(std::ceil(xs[i] - 0.5)));
            const int c1 = std::min(h.width - 1, clampi(std::ceil(xs[i + 1] - 0.5)) - 1);
            for (int c = c0; c <= c1; ++c) { mark(h, c, r, first); ++marked; }
        }
    }
    return marked;
}

// Liang-Barsky: clips segment ab to [-1, w+1] x [-1, h+1]; false when nothing is left.
bool clip(Vec2& a, Vec2& b, int w, int h) {
    double t0 = 0, t1 = 1;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x + 1, w + 1 - a.x, a.y + 1, h + 1 - a.y};
    for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(p[k]) || !std::isfinite(q[k])) return false;
        if (p[k] == 0) {
            if (q[k] < 0) return false;
        } else {
            const double t = q[k] / p[k];
            if (p[k] < 0) t0 = std::max(t0, t); else t1 = std::min(t1, t);
        }
    }
    if (t0 > t1) return false;
    const Vec2 a0 = a;
    a = Vec2(a0.x + t0 * dx, a0.y + t0 * dy);
    b = Vec2(a0.x + t1 * dx, a0.y + t1 * dy);
    return true;
}

// The pixels the outline passes through (DDA along every edge, steps <= 1 pixel): together with
// fill() this is close to conservative rasterization, like the chaos game's "any point in the pixel".
void outline(Histogram& h, const std::vector<Vec2>& p, int first) {
    int lastc = -1, lastr = -1;
    for (size_t i = 0; i < p.size(); ++i) {
        Vec2 a = p[i], b = p[(i + 1) % p.size()];
        if (!clip(a, b, h.width, h.height)) continue;
        const double len = std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y));
        const int steps = std::min(100000, clampi(std::ceil(len)) + 1);
        for (int s = 0; s <= steps; ++s) {
            const double t = double(s) / steps;
            const int c = clampi(std::floor(a.x + t * (b.x - a.x))), r = clampi(std::floor(a.y + t * (b.y - a.y)));
            if (c == lastc && r == lastr) continue;
            lastc = c; lastr = r;
            mark(h, c, r, first);
        }
    }
}
}  // namespace

namespace {
// One piece into h (world coordinates; px is scratch space).
void rasterize_piece(Histogram& h, const Polygon& poly, int first, std::vector<Vec2>& px) {
    if (poly.empty()) return;
    const double sx = h.width / h.view.width(), sy = h.height / h.view.height();
    px.clear();
    bool finite = true;
    double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
    for (const Vec2& v : poly) {
        const Vec2 q((v.x - h.view.xmin) * sx, (h.view.ymax - v.y) * sy);
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) finite = false;
        minx = std::min(minx, q.x); maxx = std::max(maxx, q.x);
        miny = std::min(miny, q.y); maxy = std::max(maxy, q.y);
        px.push_back(q);
    }
    if (!finite || maxx < 0 || maxy < 0 || minx > h.width || miny > h.height) return;
    h.plotted += 1;
    fill(h, px, first);      // pixel centres inside
    outline(h, px, first);   // and the pixels the boundary passes through (no gaps for thin pieces)
}
}  // namespace

void rasterize_level(const Level& level, Histogram& h) {
    if (h.width <= 0 || h.height <= 0 || !h.view.valid()) return;
    std::vector<Vec2> px;
    for (size_t k = 0; k < level.pieces.size(); ++k)
        rasterize_piece(h, level.pieces[k], k < level.first.size() ? level.first[k] : -1, px);
}

Result<Mask> deterministic_mask(const Ifs& ifs, const Polygon& start, int level, int width, int height,
                                const Bounds2& view, size_t cap) {
    using R = Result<Mask>;
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return R::fail("mask size " + std::to_string(width) + "x" + std::to_string(height) + " must be 1..16384");
    if (!view.valid()) return R::fail("the view window must have finite xmin < xmax and ymin < ymax");
    auto l = hutchinson_level(ifs, start, level, cap);
    if (!l) return l.err();
    Histogram h = Histogram::make(width, height, view);
    rasterize_level(l.value(), h);
    return mask_from_histogram(h);
}

Result<AdaptiveStats> rasterize_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, Histogram& h,
                                         size_t cap) {
    using R = Result<AdaptiveStats>;
    if (h.width <= 0 || h.height <= 0 || !h.view.valid()) return R::fail("the histogram has no pixels or no valid view");
    AdaptiveStats st;
    std::vector<Vec2> px;  // pieces are drawn as they come (no piece list in memory)
    auto walked = adaptive_walk(ifs, start, max_piece_size, cap, [&](const Polygon& p, int first, int depth) {
        rasterize_piece(h, p, first, px);
        ++st.pieces;
        st.min_level = std::min(st.min_level, depth);
        st.max_level = std::max(st.max_level, depth);
    });
    if (!walked) return walked.err();
    return st;
}

Result<AdaptiveStats> count_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, size_t cap) {
    AdaptiveStats st;
    auto walked = adaptive_walk(ifs, start, max_piece_size, cap, [&](const Polygon&, int, int depth) {
        ++st.pieces;
        st.min_level = std::min(st.min_level, depth);
        st.max_level = std::max(st.max_level, depth);
    });
    if (!walked) return walked.err();
    return st;
}

Result<Mask> deterministic_mask_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, int width,
                                         int height, const Bounds2& view, size_t cap) {
    using R = Result<Mask>;
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return R::fail("mask size " + std::to_string(width) + "x" + std::to_string(height) + " must be 1..16384");
    if (!view.valid()) return R::fail("the view window must have finite xmin < xmax and ymin < ymax");
    Histogram h = Histogram::make(width, height, view);
    auto st = rasterize_adaptive(ifs, start, max_piece_size, h, cap);
    if (!st) return st.err();
    return mask_from_histogram(h);
}

}  // namespace tl
