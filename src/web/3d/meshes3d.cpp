// meshes3d.cpp — see meshes3d.hpp.
#include "meshes3d.hpp"

#include <array>
#include <cmath>

namespace tl::web {

namespace {

using V3 = std::array<float, 3>;
constexpr float kPi = 3.14159265358979323846f;

V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V3 unit(V3 a) {
    const float l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return l > 0 ? V3{a[0] / l, a[1] / l, a[2] / l} : V3{0, 0, 1};
}

struct Builder {
    std::vector<float>& out;
    void vert(V3 p, V3 n) { out.insert(out.end(), {p[0], p[1], p[2], n[0], n[1], n[2]}); }
    void tri(V3 a, V3 b, V3 c) {   // flat: the face normal (counter-clockwise = front)
        const V3 n = unit(cross(sub(b, a), sub(c, a)));
        vert(a, n); vert(b, n); vert(c, n);
    }
    void quad(V3 a, V3 b, V3 c, V3 d) { tri(a, b, c); tri(a, c, d); }
    // a convex polygon's prism between z = z0 and z = z1 (points counter-clockwise seen from +z)
    void prism(const std::vector<std::array<float, 2>>& poly, float z0, float z1) {
        const size_t n = poly.size();
        for (size_t i = 1; i + 1 < n; ++i) {
            tri({poly[0][0], poly[0][1], z1}, {poly[i][0], poly[i][1], z1}, {poly[i + 1][0], poly[i + 1][1], z1});
            tri({poly[0][0], poly[0][1], z0}, {poly[i + 1][0], poly[i + 1][1], z0}, {poly[i][0], poly[i][1], z0});
        }
        for (size_t i = 0; i < n; ++i) {
            const auto& p = poly[i];
            const auto& q = poly[(i + 1) % n];
            quad({p[0], p[1], z0}, {q[0], q[1], z0}, {q[0], q[1], z1}, {p[0], p[1], z1});
        }
    }
    void box(V3 lo, V3 hi) {
        prism({{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}}, lo[2], hi[2]);
    }
    // surface of revolution about z: profile (r, z) points, smooth normals from the profile
    void lathe(const std::vector<std::array<float, 2>>& prof, int seg) {
        for (size_t k = 0; k + 1 < prof.size(); ++k) {
            const float r0 = prof[k][0], z0 = prof[k][1], r1 = prof[k + 1][0], z1 = prof[k + 1][1];
            // normal of the profile segment, in (r, z)
            const float dr = r1 - r0, dz = z1 - z0, l = std::sqrt(dr * dr + dz * dz);
            if (l == 0) continue;
            const float nr = dz / l, nz = -dr / l;
            for (int i = 0; i < seg; ++i) {
                const float a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
                const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
                const V3 p00{r0 * c0, r0 * s0, z0}, p01{r0 * c1, r0 * s1, z0}, p10{r1 * c0, r1 * s0, z1}, p11{r1 * c1, r1 * s1, z1};
                const V3 n0{nr * c0, nr * s0, nz}, n1{nr * c1, nr * s1, nz};
                vert(p00, n0); vert(p01, n1); vert(p11, n1);
                vert(p00, n0); vert(p11, n1); vert(p10, n0);
            }
        }
    }
    void disc(float r, float z, bool up, int seg) {
        for (int i = 0; i < seg; ++i) {
            const float a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
            const V3 c{0, 0, z}, p{r * std::cos(a0), r * std::sin(a0), z}, q{r * std::cos(a1), r * std::sin(a1), z};
            if (up) tri(c, p, q); else tri(c, q, p);
        }
    }
};

void sphere(Builder& b, int seg, int rings) {
    for (int j = 0; j < rings; ++j) {
        const float t0 = kPi * j / rings, t1 = kPi * (j + 1) / rings;
        for (int i = 0; i < seg; ++i) {
            const float a0 = 2 * kPi * i / seg, a1 = 2 * kPi * (i + 1) / seg;
            auto p = [](float t, float a) { return V3{std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t)}; };
            const V3 p00 = p(t0, a0), p01 = p(t0, a1), p10 = p(t1, a0), p11 = p(t1, a1);
            b.vert(p00, p00); b.vert(p10, p10); b.vert(p11, p11);
            b.vert(p00, p00); b.vert(p11, p11); b.vert(p01, p01);
        }
    }
}

void torus(Builder& b, float big, float small, int seg, int tube) {
    auto p = [&](float u, float v) {
        return V3{(big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u), small * std::sin(v)};
    };
    auto n = [](float u, float v) { return V3{std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)}; };
    for (int i = 0; i < seg; ++i) {
        const float u0 = 2 * kPi * i / seg, u1 = 2 * kPi * (i + 1) / seg;
        for (int j = 0; j < tube; ++j) {
            const float v0 = 2 * kPi * j / tube, v1 = 2 * kPi * (j + 1) / tube;
            b.vert(p(u0, v0), n(u0, v0)); b.vert(p(u1, v0), n(u1, v0)); b.vert(p(u1, v1), n(u1, v1));
            b.vert(p(u0, v0), n(u0, v0)); b.vert(p(u1, v1), n(u1, v1)); b.vert(p(u0, v1), n(u0, v1));
        }
    }
}

void paper_plane(Builder& b) {
    // a thin folded dart: two wings (slightly raised at the tips), a keel below, a fin above at the back
    const V3 nose{0.6f, 0, 0}, tail{-0.4f, 0, 0};
    const V3 lw{-0.45f, 0.06f, -0.5f}, rw{-0.45f, 0.06f, 0.5f};
    const V3 keel{-0.4f, -0.14f, 0};
    const V3 fin_top{-0.45f, 0.32f, 0}, fin_front{-0.1f, 0, 0};
    // one triangle each: the renderer lights both sides (the normal is turned towards the eye)
    b.tri(nose, rw, tail);
    b.tri(nose, tail, lw);
    b.tri(nose, keel, tail);
    b.tri(fin_front, tail, fin_top);
}

void letter_f(Builder& b) {
    const float d = 0.1f;   // half depth
    b.box({-0.3f, -0.5f, -d}, {-0.1f, 0.5f, d});     // stem
    b.box({-0.1f, 0.3f, -d}, {0.35f, 0.5f, d});      // top arm
    b.box({-0.1f, -0.05f, -d}, {0.2f, 0.13f, d});    // middle arm (shorter)
}

}  // namespace

void build_builtin_meshes(std::vector<float>& verts, std::vector<MeshRange>& ranges) {
    verts.clear();
    ranges.clear();
    Builder b{verts};
    auto add = [&](const char* kind, auto&& make) {
        const int first = static_cast<int>(verts.size() / 6);
        make();
        ranges.push_back({kind, first, static_cast<int>(verts.size() / 6) - first});
    };
    add("box", [&] { b.box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}); });
    add("sphere", [&] { sphere(b, 32, 16); });
    add("cylinder", [&] { b.lathe({{1, 0}, {1, 1}}, 32); b.disc(1, 1, true, 32); b.disc(1, 0, false, 32); });
    add("cone", [&] { b.lathe({{1, 0}, {0, 1}}, 32); b.disc(1, 0, false, 32); });
    add("arrow", [&] {
        b.lathe({{0.025f, 0}, {0.025f, 0.82f}}, 16);
        b.disc(0.025f, 0, false, 16);
        b.lathe({{0.07f, 0.82f}, {0, 1}}, 24);
        b.disc(0.07f, 0.82f, false, 24);
    });
    add("torus", [&] { torus(b, 1.0f, 0.04f, 96, 10); });
    add("plane", [&] { paper_plane(b); });
    add("letterF", [&] { letter_f(b); });
}

}  // namespace tl::web
