// cube_mesh.cpp — visible-surface mesh of level pieces (see cube_mesh.hpp).
//
// Section index
//   1. Faces of the pieces, keyed by their quantized corners
//   2. Removing the faces two pieces share
//   3. Greedy merging of axis-aligned grid cells
//   4. Emitting quads, grouped by direction and sorted by plane
//   5. The invariant box and the visible ranges
//   6. The pieces of a cube level
#include "cube_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

namespace tl {
namespace {

// ---- 1. Faces -----------------------------------------------------------------------------------
struct Face {
    std::array<glm::dvec3, 4> c;                         // corners, counter-clockwise seen from outside
    glm::dvec3 outward;                                  // unnormalized outward direction
    float colour = 0;
    size_t piece = 0;                                    // which piece it bounds
    int slot = 0;                                        // which of its six faces: 2·axis + side
};

using Key = std::array<int64_t, 12>;                     // the four quantized corners, sorted
uint64_t key_hash(const Key& k) {                        // 64 bits also in wasm (size_t is 32 there)
    uint64_t h = 1469598103934665603ULL;
    for (int64_t v : k) { h ^= uint64_t(v); h *= 1099511628211ULL; }
    return h;
}

Key face_key(const Face& f, double q) {
    std::array<std::array<int64_t, 3>, 4> p;
    for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 3; ++d) p[size_t(i)][size_t(d)] = int64_t(std::llround(f.c[size_t(i)][d] / q));
    std::sort(p.begin(), p.end());
    Key k;
    for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 3; ++d) k[size_t(i * 3 + d)] = p[size_t(i)][size_t(d)];
    return k;
}

double quad_area(const std::array<glm::dvec3, 4>& c) {  // a parallelogram (or rectangle)
    return glm::length(glm::cross(c[1] - c[0], c[3] - c[0]));
}

// The six faces of the parallelepiped o + u0 e0 + u1 e1 + u2 e2, u in [0,1]³, oriented outward.
void piece_faces(const glm::dvec3& o, const glm::dvec3 e[3], float colour, size_t piece, double min_area,
                 std::vector<Face>& out) {
    const glm::dvec3 centre = o + 0.5 * (e[0] + e[1] + e[2]);
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 eb = e[(a + 1) % 3], ec = e[(a + 2) % 3];
        for (int s = 0; s < 2; ++s) {
            Face f;
            const glm::dvec3 base = o + double(s) * e[a];
            f.c = {base, base + eb, base + eb + ec, base + ec};
            if (quad_area(f.c) <= min_area) continue;       // a flat piece: this face has no area
            const glm::dvec3 fc = 0.25 * (f.c[0] + f.c[1] + f.c[2] + f.c[3]);
            glm::dvec3 n = glm::cross(f.c[1] - f.c[0], f.c[3] - f.c[0]);
            glm::dvec3 out_dir = fc - centre;
            if (glm::dot(out_dir, out_dir) <= min_area * min_area) out_dir = s ? n : -n;  // zero thickness: two sides
            if (glm::dot(n, out_dir) < 0) {
                std::swap(f.c[1], f.c[3]);
                n = -n;
            }
            f.outward = n;
            f.colour = colour;
            f.piece = piece;
            f.slot = 2 * a + s;
            out.push_back(f);
        }
    }
}

// ---- 3. Greedy merging ----------------------------------------------------------------------------
// An axis-aligned face: its normal axis, side, plane coordinate and its rectangle in the other two axes.
struct AxisRect {
    int axis = 0, side = 0;
    double plane = 0, u0 = 0, u1 = 0, v0 = 0, v1 = 0;
};

bool axis_rect(const Face& f, double eps, AxisRect& r) {
    const glm::dvec3 n = f.outward;
    int axis = 0;
    for (int d = 1; d < 3; ++d)
        if (std::fabs(n[d]) > std::fabs(n[axis])) axis = d;
    const glm::dvec3 lo = glm::min(glm::min(f.c[0], f.c[1]), glm::min(f.c[2], f.c[3]));
    const glm::dvec3 hi = glm::max(glm::max(f.c[0], f.c[1]), glm::max(f.c[2], f.c[3]));
    if (hi[axis] - lo[axis] > eps) return false;           // not perpendicular to a coordinate axis
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    for (const auto& c : f.c) {                            // every corner on the bounding rectangle's corners
        const bool on_u = std::fabs(c[ua] - lo[ua]) <= eps || std::fabs(c[ua] - hi[ua]) <= eps;
        const bool on_v = std::fabs(c[va] - lo[va]) <= eps || std::fabs(c[va] - hi[va]) <= eps;
        if (!on_u || !on_v) return false;
    }
    r.axis = axis;
    r.side = n[axis] > 0 ? 1 : 0;
    r.plane = 0.5 * (lo[axis] + hi[axis]);
    r.u0 = lo[ua]; r.u1 = hi[ua]; r.v0 = lo[va]; r.v1 = hi[va];
    return true;
}

// One quad (corners counter-clockwise seen from outside) as 4 vertices and 2 triangles.
void emit_quad(const std::array<glm::dvec3, 4>& c, float colour, CubeMesh& m) {
    const uint32_t base = uint32_t(m.vertex_count());
    for (const auto& p : c) m.vertices.insert(m.vertices.end(), {float(p.x), float(p.y), float(p.z), colour});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    ++m.quads;
}

void emit_rect(int axis, int side, double plane, double u0, double u1, double v0, double v1, float colour,
               CubeMesh& m) {
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    std::array<glm::dvec3, 4> c;
    const double uv[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    for (int i = 0; i < 4; ++i) {
        c[size_t(i)][axis] = plane;
        c[size_t(i)][ua] = uv[i][0];
        c[size_t(i)][va] = uv[i][1];
    }
    // (u, v, axis) is a right-handed cyclic frame: u × v = +axis, so this order faces +axis.
    if (side == 0) std::swap(c[1], c[3]);
    emit_quad(c, colour, m);
}

// Merge one group of coplanar, same-side, same-colour axis rectangles when they are cells of one grid;
// otherwise emit them one by one.
void merge_group(const std::vector<AxisRect>& rects, float colour, double eps, CubeMesh& m) {
    const AxisRect& r0 = rects.front();
    const double du = r0.u1 - r0.u0, dv = r0.v1 - r0.v0;
    double umin = r0.u0, vmin = r0.v0;
    for (const auto& r : rects) { umin = std::min(umin, r.u0); vmin = std::min(vmin, r.v0); }
    std::vector<std::pair<int64_t, int64_t>> cells;      // (row j, column i)
    cells.reserve(rects.size());
    bool grid = du > eps && dv > eps;
    for (const auto& r : rects) {
        if (!grid) break;
        const double fi = (r.u0 - umin) / du, fj = (r.v0 - vmin) / dv;
        const int64_t i = std::llround(fi), j = std::llround(fj);
        if (std::fabs(r.u1 - r.u0 - du) > eps || std::fabs(r.v1 - r.v0 - dv) > eps ||
            std::fabs(umin + double(i) * du - r.u0) > eps || std::fabs(vmin + double(j) * dv - r.v0) > eps) {
            grid = false;
            break;
        }
        cells.emplace_back(j, i);
    }
    if (!grid) {
        for (const auto& r : rects) emit_rect(r.axis, r.side, r.plane, r.u0, r.u1, r.v0, r.v1, colour, m);
        return;
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    // runs along u within each row, then stack runs with the same [i0, i1] on consecutive rows
    struct Open { int64_t j0, j1; };
    std::map<std::pair<int64_t, int64_t>, Open> open;    // (i0, i1) -> rows it spans so far
    auto flush = [&](const std::pair<int64_t, int64_t>& span, const Open& o) {
        emit_rect(r0.axis, r0.side, r0.plane, umin + double(span.first) * du, umin + double(span.second + 1) * du,
                  vmin + double(o.j0) * dv, vmin + double(o.j1 + 1) * dv, colour, m);
    };
    size_t k = 0;
    while (k < cells.size()) {
        const int64_t j = cells[k].first;
        std::vector<std::pair<int64_t, int64_t>> runs;
        while (k < cells.size() && cells[k].first == j) {
            const int64_t i0 = cells[k].second;
            int64_t i1 = i0;
            ++k;
            while (k < cells.size() && cells[k].first == j && cells[k].second == i1 + 1) { ++i1; ++k; }
            runs.emplace_back(i0, i1);
        }
        for (auto it = open.begin(); it != open.end();) {  // close spans that do not continue on row j
            const bool continues = it->second.j1 == j - 1 && std::binary_search(runs.begin(), runs.end(), it->first);
            if (!continues) { flush(it->first, it->second); it = open.erase(it); } else ++it;
        }
        for (const auto& run : runs) {
            auto it = open.find(run);
            if (it != open.end()) it->second.j1 = j;
            else open.emplace(run, Open{j, j});
        }
    }
    for (const auto& [span, o] : open) flush(span, o);
}

}  // namespace

double CubeMesh::area() const {
    double a = 0;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        glm::dvec3 p[3];
        for (int i = 0; i < 3; ++i) {
            const size_t v = size_t(indices[t + size_t(i)]) * 4;
            p[i] = {vertices[v], vertices[v + 1], vertices[v + 2]};
        }
        a += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    }
    return a;
}

CubeMesh build_cube_mesh(const std::vector<LevelPiece>& pieces, const Bounds3& box, const CubeMeshOptions& options) {
    CubeMesh m;
    m.pieces = pieces.size();
    const glm::dvec3 size = box.hi - box.lo;
    const double diag = std::max(glm::length(size), 1e-300);
    const double q = diag * 1e-7;                         // corner quantum for matching shared faces
    const double eps = diag * 1e-9;                       // "the same coordinate" for axis tests
    const double min_area = diag * diag * 1e-18;
    // The faces of one piece (its affine image of the box), recomputed where needed: the mesh never
    // holds all 6·pieces faces at once (Menger level 4: 960,000 of them, 130 MB as corner lists).
    auto faces_of = [&](size_t k, std::vector<Face>& out) {
        out.clear();
        const LevelPiece& pc = pieces[k];
        const auto& M = pc.map.m;
        glm::dvec3 e[3], o;
        for (int r = 0; r < 3; ++r) {
            e[0][r] = M[size_t(3 * r + 0)] * size.x;
            e[1][r] = M[size_t(3 * r + 1)] * size.y;
            e[2][r] = M[size_t(3 * r + 2)] * size.z;
            o[r] = M[size_t(3 * r)] * box.lo.x + M[size_t(3 * r + 1)] * box.lo.y + M[size_t(3 * r + 2)] * box.lo.z +
                   pc.map.t[size_t(r)];
        }
        // vertices are floats: a piece beyond kMaxMeshCoordinate (or not finite) is dropped, never inf
        for (int d = 0; d < 3; ++d) {
            const double reach = std::fabs(o[d]) + std::fabs(e[0][d]) + std::fabs(e[1][d]) + std::fabs(e[2][d]);
            if (!(reach <= kMaxMeshCoordinate)) return false;
        }
        piece_faces(o, e, float(std::max(0, pc.first)), k, min_area, out);
        return true;
    };
    std::vector<Face> local;
    // ---- 2. shared faces: the same four corners, opposite outward directions. One pass hashes every
    // face (16 bytes each), a sort brings equal corner sets together, equal keys are then checked.
    std::vector<char> hidden(pieces.size() * 6, 0);
    if (options.remove_shared) {
        struct Hashed { uint64_t hash; uint32_t id; };   // id = 6·piece + slot
        std::vector<Hashed> hk;
        hk.reserve(pieces.size() * 6);
        for (size_t k = 0; k < pieces.size(); ++k) {
            if (!faces_of(k, local)) continue;
            for (const Face& f : local) hk.push_back({key_hash(face_key(f, q)), uint32_t(k * 6 + size_t(f.slot))});
        }
        std::sort(hk.begin(), hk.end(), [](const Hashed& x, const Hashed& y) {
            return x.hash != y.hash ? x.hash < y.hash : x.id < y.id;
        });
        auto face_by_id = [&](uint32_t id, std::vector<Face>& buf) -> Face {
            faces_of(id / 6, buf);
            for (const Face& f : buf)
                if (f.slot == int(id % 6)) return f;
            return Face{};
        };
        struct Member { Key key; uint32_t id; Face face; };
        std::vector<Member> run;
        for (size_t i = 0; i < hk.size();) {
            size_t j = i + 1;
            while (j < hk.size() && hk[j].hash == hk[i].hash) ++j;
            if (j - i >= 2) {
                // the run's faces by their full key (a hash collision splits it), each key in index
                // order, as a first-come table would: a face pairs with the earliest unpaired one of the
                // same corners whose outward direction is opposite and that bounds another piece
                run.clear();
                for (size_t t = i; t < j; ++t) {
                    Face f = face_by_id(hk[t].id, local);
                    run.push_back({face_key(f, q), hk[t].id, f});
                }
                std::stable_sort(run.begin(), run.end(), [](const Member& x, const Member& y) { return x.key < y.key; });
                for (size_t a = 0; a < run.size();) {
                    size_t b = a + 1;
                    while (b < run.size() && run[b].key == run[a].key) ++b;
                    int64_t first = int64_t(a);
                    for (size_t t = a + 1; t < b; ++t) {
                        if (first < 0) { first = int64_t(t); continue; }
                        const Member& x = run[size_t(first)];
                        const Member& y = run[t];
                        if (x.face.piece != y.face.piece && glm::dot(x.face.outward, y.face.outward) < 0) {
                            hidden[x.id] = hidden[y.id] = 1;
                            m.faces_hidden += 2;
                            first = -1;                   // a third copy (overlapping pieces) stays visible
                        }
                    }
                    a = b;
                }
            }
            i = j;
        }
    }
    // ---- 3./4. merge grid cells per (axis, side, plane, colour): one sort of a flat list puts each
    // direction's quads in plane order. Faces that are not axis-aligned come last, in one group.
    struct Keyed {
        int axis, side;
        int64_t plane;                                    // quantized; negated for side 1 (descending)
        float colour;
        AxisRect r;
    };
    std::vector<Keyed> keyed;
    keyed.reserve(pieces.size() * 6 - m.faces_hidden);
    std::vector<Face> other;
    for (size_t k = 0; k < pieces.size(); ++k) {
        if (!faces_of(k, local)) continue;
        m.faces_total += 6;                               // every finite piece, flat faces included
        for (const Face& f : local) {
            if (hidden[k * 6 + size_t(f.slot)]) continue;
            ++m.faces_visible;
            AxisRect r;
            if (axis_rect(f, eps, r)) {   // +axis faces by descending plane: nearest the eye first in each range
                const int64_t plane = int64_t(std::llround(r.plane / q));
                keyed.push_back({r.axis, r.side, r.side == 1 ? -plane : plane, f.colour, r});
            } else {
                other.push_back(f);
            }
        }
    }
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& x, const Keyed& y) {
        return std::tie(x.axis, x.side, x.plane, x.colour) < std::tie(y.axis, y.side, y.plane, y.colour);
    });
    m.vertices.reserve((keyed.size() + other.size()) * 16);
    m.indices.reserve((keyed.size() + other.size()) * 6);
    auto group_for = [&](int axis, int side) -> CubeMeshGroup& {
        if (m.groups.empty() || m.groups.back().axis != axis || m.groups.back().side != side) {
            CubeMeshGroup g;
            g.axis = axis;
            g.side = side;
            g.first_quad = m.quads;
            m.groups.push_back(g);
        }
        return m.groups.back();
    };
    std::vector<AxisRect> rects;
    for (size_t i = 0; i < keyed.size();) {
        size_t j = i;
        rects.clear();
        for (; j < keyed.size() && keyed[j].axis == keyed[i].axis && keyed[j].side == keyed[i].side &&
               keyed[j].plane == keyed[i].plane && keyed[j].colour == keyed[i].colour;
             ++j)
            rects.push_back(keyed[j].r);
        const float colour = keyed[i].colour;
        CubeMeshGroup& g = group_for(keyed[i].axis, keyed[i].side);
        const size_t before = m.quads;
        if (options.merge) merge_group(rects, colour, eps, m);
        else
            for (const auto& r : rects) emit_rect(r.axis, r.side, r.plane, r.u0, r.u1, r.v0, r.v1, colour, m);
        g.planes.insert(g.planes.end(), m.quads - before, rects.front().plane);
        g.quads += m.quads - before;
        i = j;
    }
    if (!other.empty()) {
        CubeMeshGroup& g = group_for(-1, 0);
        for (const Face& f : other) emit_quad(f.c, f.colour, m);
        g.quads = m.quads - g.first_quad;
    }
    return m;
}

// ---- 5. The invariant box and the visible ranges ---------------------------------------------------------
Bounds3 invariant_box(const Ifs& ifs, const Bounds3& start, int max_iterations) {
    if (ifs.maps.empty() || !start.valid()) return start;
    Bounds3 b = start;
    for (int it = 0; it < max_iterations; ++it) {
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        for (const auto& f : ifs.maps)
            for (int c = 0; c < 8; ++c) {
                const glm::dvec3 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
                const glm::dvec3 q = f.apply(p);
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
            }
        const Bounds3 next{lo, hi};
        if (!next.valid() || glm::length(hi - lo) > 1e12 * std::max(1.0, glm::length(start.hi - start.lo)))
            return start;                                 // runs away: not contractive
        const double change = glm::length(next.lo - b.lo) + glm::length(next.hi - b.hi);
        b = next;
        if (change <= 1e-15 * std::max(glm::length(b.hi - b.lo), 1e-300)) return b;
    }
    return start;
}

Bounds3 cube_start_box(const Ifs& ifs, const Bounds3& estimate, double tolerance) {
    const Bounds3 inv = invariant_box(ifs, estimate);
    const double tol = tolerance * glm::length(estimate.hi - estimate.lo);
    for (int d = 0; d < 3; ++d)
        if (!(std::fabs(inv.lo[d] - estimate.lo[d]) <= tol && std::fabs(inv.hi[d] - estimate.hi[d]) <= tol)) return estimate;
    return inv;
}

std::vector<IndexRange> visible_ranges(const CubeMesh& mesh, const glm::dvec3& eye) {
    std::vector<IndexRange> out;
    auto add = [&](size_t first_quad, size_t quads) {
        if (quads == 0) return;
        const size_t first = first_quad * 6, count = quads * 6;
        if (!out.empty() && out.back().first + out.back().count == first) out.back().count += count;
        else out.push_back({first, count});
    };
    for (const auto& g : mesh.groups) {
        if (g.axis < 0) { add(g.first_quad, g.quads); continue; }
        const double e = eye[g.axis];
        // Both are suffixes that start at the plane nearest the eye (front to back: early depth
        // rejection skips the shading of what lies behind).
        if (g.side == 1) {   // outward +axis: seen from eye[axis] > plane; planes descending
            const size_t k = size_t(std::lower_bound(g.planes.begin(), g.planes.end(), e, std::greater<double>()) -
                                    g.planes.begin());   // planes > e come first
            add(g.first_quad + k, g.quads - k);
        } else {             // outward -axis: seen from eye[axis] < plane; planes ascending
            const size_t k = size_t(std::upper_bound(g.planes.begin(), g.planes.end(), e) - g.planes.begin());
            add(g.first_quad + k, g.quads - k);
        }
    }
    return out;
}

// ---- 6. The pieces of a cube level ---------------------------------------------------------------------------
double piece_diameter(const IfsMap& f, const Bounds3& box) {
    const glm::dvec3 s = box.hi - box.lo;
    double best = 0;
    for (int c = 0; c < 4; ++c) {                        // the four diagonals (±x, ±y, +z) of the box's image
        const glm::dvec3 d(c == 1 ? -s.x : s.x, c == 2 ? -s.y : s.y, c == 3 ? -s.z : s.z);
        glm::dvec3 img;
        for (int r = 0; r < 3; ++r)
            img[r] = f.m[size_t(3 * r)] * d.x + f.m[size_t(3 * r + 1)] * d.y + f.m[size_t(3 * r + 2)] * d.z;
        const double len = glm::length(img);
        if (!std::isfinite(len)) return 0;
        best = std::max(best, len);
    }
    return best;
}

Result<std::vector<LevelPiece>> cube_level_pieces(const Ifs& ifs, const Bounds3& box, int level, size_t cap) {
    auto n = piece_count(ifs.maps.size(), level, cap);
    if (!n) return n.err();
    const size_t m = ifs.maps.size();
    if (m <= 1 || level == 0) return level_pieces(ifs, level, cap);
    const size_t budget = n.value();
    struct Node {
        double size;
        size_t piece;
        bool operator<(const Node& o) const { return size < o.size || (size == o.size && piece > o.piece); }
    };
    std::vector<LevelPiece> pieces(1);                   // the identity: the box itself
    std::vector<int> depth(1, 0);
    pieces.reserve(budget);
    depth.reserve(budget);
    std::priority_queue<Node> largest;
    largest.push({piece_diameter(pieces[0].map, box), 0});
    while (!largest.empty() && pieces.size() + (m - 1) <= budget) {
        const Node top = largest.top();
        if (!(top.size > 0)) break;                      // the largest left has no extent: nothing to split
        largest.pop();
        const LevelPiece parent = pieces[top.piece];
        const int d = depth[top.piece] + 1;
        for (size_t j = 0; j < m; ++j) {
            LevelPiece child;
            child.map = compose(ifs.maps[j], parent.map);    // first f_j, then the parent's word
            child.first = parent.first < 0 ? int(j) : parent.first;
            const size_t at = j == 0 ? top.piece : pieces.size();
            if (j == 0) { pieces[at] = child; depth[at] = d; }
            else { pieces.push_back(child); depth.push_back(d); }
            largest.push({piece_diameter(child.map, box), at});
        }
    }
    // every piece at one depth (maps that shrink alike): the fixed level itself, in its order
    if (std::all_of(depth.begin(), depth.end(), [&](int k) { return k == depth[0]; }))
        return level_pieces(ifs, depth[0], cap);
    return pieces;
}

}  // namespace tl
