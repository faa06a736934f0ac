// solve_test.cpp — affine from 3 point pairs and homography from 4, on the lecture's examples, on random
// maps (fixed seed: solve(images) == the map up to scale), and degenerate input (named points).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <random>

#include "linalg.hpp"
#include "transform2d.hpp"
#include "mat_test_util.hpp"

namespace t_solve_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
using tl::test::max_diff;
Mat3 unit_frobenius(const Mat3& m) {
    double n = 0;
    for (double v : to_rows(m)) n += v * v;
    Mat3 r = m * (1.0 / std::sqrt(n));
    for (double v : to_rows(r))  // sign: the first clearly non-zero entry (row by row) is positive
        if (std::fabs(v) > 1e-6) { if (v < 0) r = r * -1.0; break; }
    return r;
}
Vec2 img(const Mat3& m, Vec2 p) { return apply_point(m, p).point; }
}  // namespace

TEST(Solve, AffineLectureTS) {
    const Mat3 TS = from_rows({2, 0, 3, 0, 2, 1, 0, 0, 1});
    auto r = solve_affine({PointPair{{0, 0}, {3, 1}}, PointPair{{1, 0}, {5, 1}}, PointPair{{1, 1}, {5, 3}}});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_LT(max_diff(*r, TS), 1e-15);
    EXPECT_EQ(at(*r, 2, 0), 0.0);
    EXPECT_EQ(at(*r, 2, 2), 1.0);
}

TEST(Solve, ProjectiveSquareToQuad) {
    // the worksheet task: unit square -> a trapezoid
    std::array<PointPair, 4> pp{PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {2, 0}}, PointPair{{1, 1}, {1.5, 1}},
                                PointPair{{0, 1}, {0.5, 1}}};
    auto r = solve_projective(pp);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(at(*r, 2, 2), 1.0);
    for (const auto& p : pp) {
        Vec2 q = img(*r, p.from);
        EXPECT_NEAR(q.x, p.to.x, 1e-12);
        EXPECT_NEAR(q.y, p.to.y, 1e-12);
    }
    EXPECT_EQ(classify(*r).kind, Kind::Projective);
    // four pairs of an affine map give that affine map
    const Mat3 A = translate(1, 2) * rotate(Angle::deg(30)) * scale(2, 1);
    std::array<PointPair, 4> ap{};
    const Vec2 src[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) ap[k] = PointPair{src[k], img(A, src[k])};
    auto ra = solve_projective(ap);
    ASSERT_TRUE(ra.ok());
    EXPECT_LT(max_diff(*ra, A), 1e-12);
}

TEST(Solve, ProjectiveWithOriginAtInfinityUsesUnitNorm) {
    // m22 = 0: the origin is sent to infinity, so m22 = 1 is impossible
    const Mat3 H = from_rows({1, 0, 1, 0, 1, 0, 1, 0, 0});
    std::array<PointPair, 4> pp{};
    const Vec2 src[4] = {{1, 0}, {2, 1}, {1, 2}, {3, 3}};
    for (int k = 0; k < 4; ++k) pp[k] = PointPair{src[k], img(H, src[k])};
    auto r = solve_projective(pp);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_NEAR(at(*r, 2, 2), 0, 1e-12);
    EXPECT_LT(max_diff(unit_frobenius(*r), unit_frobenius(H)), 1e-12);
}

TEST(Solve, PropertyRandomHomographiesAndAffineMaps) {
    std::mt19937_64 rng(1234);
    std::uniform_real_distribution<double> u(-1, 1), coord(-5, 5);
    int n = 0;
    for (int i = 0; i < 1000; ++i) {
        Mat3 H = from_rows({1 + u(rng), u(rng), 3 * u(rng), u(rng), 1 + u(rng), 3 * u(rng), 0.05 * u(rng), 0.05 * u(rng), 1});
        std::array<PointPair, 4> pp{};
        bool ok = true;
        for (int k = 0; k < 4; ++k) {
            Vec2 p(coord(rng), coord(rng));
            Image im = apply_point(H, p);
            if (im.at_infinity || std::fabs(im.homogeneous.z) < 0.2) ok = false;
            pp[k] = PointPair{p, im.point};
        }
        // keep well-conditioned cases: no 3 points nearly collinear
        auto well = [](Vec2 a, Vec2 b, Vec2 c) {
            Vec2 u1 = b - a, v1 = c - a;
            return std::fabs(u1.x * v1.y - u1.y * v1.x) > 0.5;
        };
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
                for (int c = b + 1; c < 4; ++c)
                    ok = ok && well(pp[a].from, pp[b].from, pp[c].from) && well(pp[a].to, pp[b].to, pp[c].to);
        if (!ok || std::fabs(det(H)) < 0.05) continue;
        auto r = solve_projective(pp);
        ASSERT_TRUE(r.ok()) << i << ": " << r.error();
        EXPECT_LT(max_diff(unit_frobenius(*r), unit_frobenius(H)), 1e-8) << i;
        EXPECT_EQ(at(*r, 2, 2), 1.0);

        const Mat3 A = affine(at(H, 0, 0), at(H, 0, 1), at(H, 0, 2), at(H, 1, 0), at(H, 1, 1), at(H, 1, 2));
        auto ra = solve_affine({PointPair{pp[0].from, img(A, pp[0].from)}, PointPair{pp[1].from, img(A, pp[1].from)},
                                PointPair{pp[2].from, img(A, pp[2].from)}});
        ASSERT_TRUE(ra.ok()) << ra.error();
        EXPECT_LT(max_diff(*ra, A), 1e-10) << i;
        ++n;
    }
    EXPECT_GT(n, 100);
}

TEST(Solve, DegenerateInputNamesThePoints) {
    auto rep = solve_affine({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{0, 0}, {2, 2}}});
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.error().find("source points 1 and 3 are the same point (0, 0)"), std::string::npos) << rep.error();
    auto col = solve_affine({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 1}, {1, 0}}, PointPair{{2, 2}, {2, 2}}});
    ASSERT_FALSE(col.ok());
    EXPECT_NE(col.error().find("source points 1, 2 and 3 are collinear"), std::string::npos) << col.error();
    auto pcol = solve_projective({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{5, 5}, {1, 1}},
                                  PointPair{{2, 0}, {0, 1}}});
    ASSERT_FALSE(pcol.ok());
    EXPECT_NE(pcol.error().find("source points 1, 2 and 4 are collinear"), std::string::npos) << pcol.error();
    auto icol = solve_projective({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{1, 1}, {2, 0}},
                                  PointPair{{0, 1}, {0, 1}}});
    ASSERT_FALSE(icol.ok());
    EXPECT_NE(icol.error().find("image points 1, 2 and 3 are collinear"), std::string::npos) << icol.error();
    auto irep = solve_projective({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{1, 1}, {1, 0}},
                                  PointPair{{0, 1}, {0, 1}}});
    ASSERT_FALSE(irep.ok());
    EXPECT_NE(irep.error().find("image points 2 and 3 are the same point"), std::string::npos) << irep.error();
    auto nan = solve_affine({PointPair{{NAN, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{0, 1}, {0, 1}}});
    ASSERT_FALSE(nan.ok());
    EXPECT_NE(nan.error().find("finite"), std::string::npos);
    // images may coincide for an affine map: it is then a (degenerate) projection, still unique
    auto flat = solve_affine({PointPair{{0, 0}, {0, 0}}, PointPair{{1, 0}, {1, 0}}, PointPair{{0, 1}, {0, 0}}});
    ASSERT_TRUE(flat.ok());
    EXPECT_EQ(classify(*flat).kind, Kind::Degenerate);
}

// ---- Hartley-normalized solves (issue 9) ----------------------------------------------------------------
namespace {
// Reprojection error of H on the pairs, relative to the images' spread, evaluated in long double (x86-64: a
// 64-bit significand, so the evaluation's own error is below 1e-15 of the spread at offsets up to 1e6): the
// exact solution of the given (double) data maps every source exactly onto its image, so this measures the
// distance of H from the exact rational solve at the points.
long double relative_reprojection(const Mat3& h, const std::vector<PointPair>& pairs) {
    long double cx = 0, cy = 0;
    for (const auto& p : pairs) { cx += p.to.x; cy += p.to.y; }
    cx /= pairs.size(); cy /= pairs.size();
    long double spread = 0;
    for (const auto& p : pairs) spread = std::max(spread, std::hypot((long double)p.to.x - cx, (long double)p.to.y - cy));
    long double worst = 0;
    for (const auto& p : pairs) {
        long double v[3];
        for (int r = 0; r < 3; ++r)
            v[r] = (long double)at(h, r, 0) * p.from.x + (long double)at(h, r, 1) * p.from.y + (long double)at(h, r, 2);
        worst = std::max(worst, std::hypot(v[0] / v[2] - p.to.x, v[1] / v[2] - p.to.y) / spread);
    }
    return worst;
}

// The reference: the same 4-point problem solved in long double (Hartley-normalized 8x8 DLT with h22 = 1,
// elimination with partial pivoting), whose own error is about 2^-64 / 2^-53 = 1/2000 of double's, then
// rounded to double: the best a double matrix can do, up to that factor.
Mat3 reference_homography(const std::vector<PointPair>& pp) {
    using L = long double;
    auto norm = [](const std::vector<Vec2>& p, L& cx, L& cy, L& s) {
        cx = cy = 0;
        for (const auto& q : p) { cx += q.x; cy += q.y; }
        cx /= p.size(); cy /= p.size();
        L mean = 0;
        for (const auto& q : p) mean += std::hypot(q.x - cx, q.y - cy) / p.size();
        s = std::sqrt(2.0L) / mean;
    };
    std::vector<Vec2> src, dst;
    for (const auto& p : pp) { src.push_back(p.from); dst.push_back(p.to); }
    L sx, sy, ss, dx, dy, ds;
    norm(src, sx, sy, ss);
    norm(dst, dx, dy, ds);
    std::array<std::array<L, 8>, 8> a{};
    std::array<L, 8> b{};
    for (int k = 0; k < 4; ++k) {
        const L x = (src[k].x - sx) * ss, y = (src[k].y - sy) * ss, u = (dst[k].x - dx) * ds, v = (dst[k].y - dy) * ds;
        a[2 * k] = {x, y, 1, 0, 0, 0, -u * x, -u * y};
        b[2 * k] = u;
        a[2 * k + 1] = {0, 0, 0, x, y, 1, -v * x, -v * y};
        b[2 * k + 1] = v;
    }
    const linalg::Lu<8, L> lu(a);
    const auto h = lu.solve(b);
    const L hn[3][3] = {{h[0], h[1], h[2]}, {h[3], h[4], h[5]}, {h[6], h[7], 1}};
    const L ts[3][3] = {{ss, 0, -ss * sx}, {0, ss, -ss * sy}, {0, 0, 1}};
    const L td[3][3] = {{1 / ds, 0, dx}, {0, 1 / ds, dy}, {0, 0, 1}};
    L t1[3][3] = {}, t2[3][3] = {};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) t1[r][c] += hn[r][k] * ts[k][c];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) t2[r][c] += td[r][k] * t1[k][c];
    std::array<double, 9> out{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[r * 3 + c] = double(t2[r][c] / t2[2][2]);
    return from_rows(out);
}

}  // namespace

TEST(Solve, PropertyOffsetPointSetsReprojectWithinOneBillionth) {
    static_assert(sizeof(long double) > sizeof(double), "the reference needs extended precision");
    // well-shaped sets (the unit square's corners, each moved by up to 0.25: no 3 nearly collinear), offset
    // by up to 1e6. Two kinds of images: an affine image of the sources moved by up to 1e-7 (a mildly
    // projective map: the 1e-9 claim), and an unrelated well-shaped set (a strongly projective map, whose
    // double matrix cannot reproject better than about eps * offset^2 / spread^2 whatever solves it: there the
    // claim is "as good as the long double solve rounded to double, within 4x").
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.25, 0.25), tiny(-1e-7, 1e-7), off(-1e6, 1e6), ang(-180, 180), sc(0.5, 2);
    const Vec2 corner[4] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    long double worst_mild = 0, worst_a = 0, worst_strong = 0, worst_ratio = 0, worst_ref = 0;
    for (int i = 0; i < 1000; ++i) {
        const Vec2 os(off(rng), off(rng)), od(off(rng), off(rng));
        const Mat3 aff = translate(od.x, od.y) * rotate(Angle::deg(ang(rng))) * scale(sc(rng), sc(rng)) * shear_x(u(rng)) *
                         translate(-os.x, -os.y);
        std::vector<PointPair> mild, strong;
        for (int k = 0; k < 4; ++k) {
            const Vec2 p = os + corner[k] + Vec2(u(rng), u(rng));
            mild.push_back({p, apply_point(aff, p).point + Vec2(tiny(rng), tiny(rng))});
            strong.push_back({p, od + corner[(k + i) % 4] + Vec2(u(rng), u(rng))});
        }
        auto hm = solve_projective({mild[0], mild[1], mild[2], mild[3]});
        ASSERT_TRUE(hm.ok()) << hm.error();
        worst_mild = std::max(worst_mild, relative_reprojection(*hm, mild));
        auto hs = solve_projective({strong[0], strong[1], strong[2], strong[3]});
        ASSERT_TRUE(hs.ok()) << hs.error();
        const long double e = relative_reprojection(*hs, strong), ref = relative_reprojection(reference_homography(strong), strong);
        worst_strong = std::max(worst_strong, e);
        worst_ref = std::max(worst_ref, ref);
        worst_ratio = std::max(worst_ratio, e / std::max(ref, 1e-12L));
        mild.pop_back();
        auto a = solve_affine({mild[0], mild[1], mild[2]});
        ASSERT_TRUE(a.ok()) << a.error();
        worst_a = std::max(worst_a, relative_reprojection(*a, mild));
    }
    EXPECT_LE(worst_mild, 1e-9L);
    EXPECT_LE(worst_a, 1e-9L);
    EXPECT_LE(worst_strong, 4 * worst_ref);  // as good as the best double matrix, up to a small factor
    std::printf("# solve, offsets up to 1e6, unit spread, 1000 sets, largest reprojection error / spread:\n"
                "#   affine %.2Le; mildly projective %.2Le; strongly projective %.2Le (long double reference rounded to double %.2Le,"
                " largest ratio on one set %.3Lg)\n",
                worst_a, worst_mild, worst_strong, worst_ref, worst_ratio);
}

TEST(Solve, ExtremeCoordinatesGiveARightMatrixOrAMessage) {
    for (double s : {1e-170, 1e-100, 1e100, 1e160, 1e170}) {
        const std::array<PointPair, 4> sq = {{{Vec2(0, 0) * s, Vec2(0, 0) * s}, {Vec2(1, 0) * s, Vec2(2, 0) * s},
                                              {Vec2(1, 1) * s, Vec2(2, 2) * s}, {Vec2(0, 1) * s, Vec2(0, 2) * s}}};
        auto h = solve_projective(sq);
        ASSERT_TRUE(h.ok()) << s << ": " << h.error();
        EXPECT_NEAR(at(*h, 0, 0), 2, 1e-9) << s;
        EXPECT_NEAR(at(*h, 2, 2), 1, 1e-12) << s;
        EXPECT_NEAR(at(*h, 2, 0) * s, 0, 1e-9) << s;
    }
    // beyond double precision: a message, never a wrong matrix
    const std::array<PointPair, 4> far = {{{Vec2(1e300, 1e300), Vec2(0, 0)}, {Vec2(-1e300, 1e300), Vec2(1, 0)},
                                           {Vec2(-1e300, -1e300), Vec2(1, 1)}, {Vec2(1e300, -1e300), Vec2(0, 1)}}};
    auto f = solve_projective(far);
    if (f.ok()) {
        EXPECT_LE(relative_reprojection(*f, {far.begin(), far.end()}), 1e-6L);
    } else {
        EXPECT_EQ(f.code(), Errc::Range) << f.error();
    }
    // coincident relative to the spread, far from the origin
    const std::array<PointPair, 3> rep = {{{Vec2(1e6, 1e6), Vec2(0, 0)}, {Vec2(1e6 + 1, 1e6), Vec2(1, 0)},
                                           {Vec2(1e6, 1e6), Vec2(0, 1)}}};
    auto r = solve_affine(rep);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.code(), Errc::Degenerate);
    EXPECT_NE(r.error().find("source points 1 and 3 are the same point (1e6, 1e6)"), std::string::npos) << r.error();
}

TEST(Solve, M22IsOneWheneverItIsNotNoise) {
    // a homography whose m22 is small next to its other entries (but not 0)
    const Mat3 h0 = from_rows({1000, 0, 0, 0, 1000, 0, 1, 2, 1e-3});
    std::vector<PointPair> pp;
    for (const Vec2& p : {Vec2(1, 0), Vec2(0, 1), Vec2(1, 1), Vec2(2, 3)}) {
        const Image im = apply_point(h0, p);
        pp.push_back({p, im.point});
    }
    auto h = solve_projective({pp[0], pp[1], pp[2], pp[3]});
    ASSERT_TRUE(h.ok()) << h.error() << " " << pp[3].to.x;
    EXPECT_EQ(at(*h, 2, 2), 1);
    EXPECT_NEAR(at(*h, 0, 0), 1e6, 1e-3);
}

TEST(PointPairText, ReadsExpressionsAndNamesWhatIsWrong) {
    auto p = tl::parse_point_pair("1/2,sqrt(4)->cos(0),-3", 1);
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_DOUBLE_EQ(p->from.x, 0.5);
    EXPECT_DOUBLE_EQ(p->from.y, 2);
    EXPECT_DOUBLE_EQ(p->to.x, 1);
    EXPECT_DOUBLE_EQ(p->to.y, -3);
    auto commas = tl::parse_point_pair("max(1,2),0->0,0", 2);     // a comma inside brackets is not a separator
    EXPECT_FALSE(commas.ok());                                     // (max is not a name: the x does not read)
    EXPECT_EQ(commas.error().rfind("pair 2 \"max(1,2),0->0,0\": source x \"max(1,2)\": ", 0), 0u) << commas.error();
    auto arrow = tl::parse_point_pair("0,0 3,1", 3);
    ASSERT_FALSE(arrow.ok());
    EXPECT_EQ(arrow.error(), "pair 3 \"0,0 3,1\": expected x,y->u,v (e.g. 0,0->3,1)");
    auto three = tl::parse_point_pair("0,0,0->1,1", 4);
    ASSERT_FALSE(three.ok());
    EXPECT_EQ(three.error(), "pair 4 \"0,0,0->1,1\": the source point has more than 2 coordinates; expected x,y->u,v");
    auto one = tl::parse_point_pair("0,0->1", 5);
    ASSERT_FALSE(one.ok());
    EXPECT_EQ(one.error(), "pair 5 \"0,0->1\": the image point needs 2 coordinates separated by ','; expected x,y->u,v");
    // a huge pair is quoted by its start and length
    auto huge = tl::parse_point_pair(std::string(50000, '1') + ",0->0,0", 6);
    ASSERT_FALSE(huge.ok());
    EXPECT_LT(huge.error().size(), 600u);
}
}  // namespace t_solve_test
