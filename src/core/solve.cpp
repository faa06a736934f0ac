// solve.cpp — the affine map (3 pairs) or homography (4 pairs) taking points to images (solve.hpp), in
// Hartley-normalized coordinates, refined, and checked by mapping the points before it is returned.
#include "solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "display.hpp"
#include "expr.hpp"
#include "linalg.hpp"

namespace tl {

namespace {

using R = Result<Mat3>;

// Hartley normalization of a point set: x' = s (x - c), mean distance of x' from 0 is sqrt(2).
struct Frame {
    Vec2 c{0.0};
    double s = 1;          // 0 when all points coincide
    double spread = 0;     // largest distance from the centroid (original units)
    std::vector<Vec2> n;   // normalized points
};

Frame normalize(const std::vector<Vec2>& p) {
    Frame f;
    // centroid without overflow: mean of p / scale
    double big = 0;
    for (const auto& q : p) big = std::max({big, std::fabs(q.x), std::fabs(q.y)});
    const double k = big > 0 ? big : 1.0;
    Vec2 c(0.0);
    for (const auto& q : p) c += q / k;
    f.c = c / double(p.size()) * k;
    double mean = 0;
    for (const auto& q : p) {
        const double dist = std::hypot((q.x - f.c.x) / k, (q.y - f.c.y) / k) * k;
        mean += dist / double(p.size());
        f.spread = std::max(f.spread, dist);
    }
    f.s = mean > 0 ? std::sqrt(2.0) / mean : 0;
    for (const auto& q : p) f.n.push_back((q - f.c) * f.s);
    return f;
}

// No point repeats (relative to the spread) and, when `triples`, no 3 are collinear (|sin| <= tol).
Result<void> check_points(const std::vector<Vec2>& p, const Frame& f, const char* what, bool triples, double tol) {
    const auto& n = f.n;
    double sc = 0;
    for (const auto& q : n) sc = std::max(sc, std::hypot(q.x, q.y));
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            if (f.s == 0 || std::hypot(n[i].x - n[j].x, n[i].y - n[j].y) <= tol * sc)
                return Result<void>::fail(Errc::Degenerate, std::string(what) + " points " + std::to_string(i + 1) + " and " +
                                                                std::to_string(j + 1) + " are the same point " +
                                                                display_point(p[i].x, p[i].y) + ": every point must be different");
    if (!triples) return {};
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            for (size_t k = j + 1; k < p.size(); ++k) {
                const Vec2 u = n[j] - n[i], v = n[k] - n[i];
                const double cr = u.x * v.y - u.y * v.x;
                if (std::fabs(cr) <= tol * std::hypot(u.x, u.y) * std::hypot(v.x, v.y))
                    return Result<void>::fail(Errc::Degenerate, std::string(what) + " points " + std::to_string(i + 1) + ", " +
                                                                    std::to_string(j + 1) + " and " + std::to_string(k + 1) +
                                                                    " are collinear (on one line): no 3 of them may lie on a line");
            }
    return {};
}

Result<void> check_finite(const std::vector<Vec2>& p, const char* what) {
    for (size_t i = 0; i < p.size(); ++i)
        if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y))
            return Result<void>::fail(Errc::Invalid, std::string(what) + " point " + std::to_string(i + 1) +
                                                         " has a coordinate that is not a finite number");
    return {};
}

// H_n (normalized coordinates) -> H = T_dst^-1 H_n T_src, with T = S(s) T(-c).
Mat3 denormalize(const Mat3& hn, const Frame& src, const Frame& dst) {
    const Mat3 ts = from_rows({src.s, 0, -src.s * src.c.x, 0, src.s, -src.s * src.c.y, 0, 0, 1});
    const Mat3 td_inv = from_rows({1 / dst.s, 0, dst.c.x, 0, 1 / dst.s, dst.c.y, 0, 0, 1});
    return td_inv * hn * ts;
}

// The homography in normalized coordinates maps every normalized source within 1e-6 of its normalized image
// (whose spread is about sqrt(2)), and the denormalized one is finite and not zero: the answer is what was asked.
Result<void> check_solution(const Mat3& hn, const Mat3& h, const Frame& fs, const Frame& fd,
                            const std::vector<Vec2>& src) {
    bool ok = all_finite(hn) && all_finite(h) && max_abs(h) > 0;
    for (size_t i = 0; ok && i < fs.n.size(); ++i) {
        const Image im = apply_point(hn, fs.n[i]);
        ok = !im.at_infinity && !im.vanishes && std::hypot(im.point.x - fd.n[i].x, im.point.y - fd.n[i].y) <= 1e-6;
    }
    if (ok) return {};
    double big = 0;
    for (const auto& q : src) big = std::max({big, std::fabs(q.x), std::fabs(q.y)});
    return Result<void>::fail(Errc::Range, "the homography cannot be computed in double precision at this scale (largest |coordinate| " +
                                               display_short(big) + ", spread of the images " + display_short(fd.spread) +
                                               "): move the points towards the origin or scale them");
}

// The 3x3 whose columns are the homogeneous points p1, p2, p3 scaled so that p4 = their sum
// (maps e1, e2, e3, (1,1,1) to p1..p4). Precondition: no 3 collinear (normalized points).
Mat3 frame4(const std::vector<Vec2>& p) {
    std::array<std::array<double, 3>, 3> b{};
    for (int k = 0; k < 3; ++k) { b[0][k] = p[k].x; b[1][k] = p[k].y; b[2][k] = 1; }
    std::array<double, 3> lam{};
    linalg::solve_refined<3>(b, {p[3].x, p[3].y, 1.0}, lam);
    Mat3 m(1.0);
    for (int k = 0; k < 3; ++k) m[k] = Vec3(p[k], 1.0) * lam[k];  // column k
    return m;
}

// The pairs split into source and image points, both finite, normalized, the sources in general position.
struct Prepared {
    std::vector<Vec2> src, dst;
    Frame fs, fd;
};
template <std::size_t N>
Result<Prepared> prepare(const std::array<PointPair, N>& pairs, double tol, const std::string& undetermined) {
    Prepared p;
    for (const auto& pp : pairs) { p.src.push_back(pp.from); p.dst.push_back(pp.to); }
    if (auto f = check_finite(p.src, "source"); !f) return Result<Prepared>(f.err());
    if (auto f = check_finite(p.dst, "image"); !f) return Result<Prepared>(f.err());
    p.fs = normalize(p.src);
    p.fd = normalize(p.dst);
    if (auto ok = check_points(p.src, p.fs, "source", true, tol); !ok)
        return Result<Prepared>::fail(Errc::Degenerate, ok.error() + ", so " + undetermined);
    return p;
}

}  // namespace

Result<Mat3> solve_affine(const std::array<PointPair, 3>& pairs, double tol) {
    auto pr = prepare(pairs, tol, "the affine map is not determined");
    if (!pr) return R(pr.err());
    const std::vector<Vec2>& src = pr->src;
    const std::vector<Vec2>& dst = pr->dst;
    // Relative to point 1, with the differences scaled by powers of 2 (exact, so the lecture's integer
    // examples come out exact): A (p2 - p1) = q2 - q1, A (p3 - p1) = q3 - q1, t = q1 - A p1.
    auto pow2 = [](double a, double b) { const double m = std::max(std::fabs(a), std::fabs(b)); return m > 0 ? std::ldexp(1.0, std::ilogb(m)) : 1.0; };
    Vec2 u = src[1] - src[0], v = src[2] - src[0], du = dst[1] - dst[0], dv = dst[2] - dst[0];
    const double ks = pow2(std::max(std::fabs(u.x), std::fabs(u.y)), std::max(std::fabs(v.x), std::fabs(v.y)));
    const double kd = pow2(std::max(std::fabs(du.x), std::fabs(du.y)), std::max(std::fabs(dv.x), std::fabs(dv.y)));
    if (!std::isfinite(u.x + u.y + v.x + v.y + du.x + du.y + dv.x + dv.y))  // differences beyond double precision
        return R::fail(Errc::Range, "the points are too far apart for double precision (differences above about 1.8e308): scale them");
    u /= ks; v /= ks; du /= kd; dv /= kd;
    const double D = u.x * v.y - u.y * v.x;
    const double i00 = v.y / D, i01 = -v.x / D, i10 = -u.y / D, i11 = u.x / D;
    const double r = kd / ks;
    const double A00 = (du.x * i00 + dv.x * i10) * r, A01 = (du.x * i01 + dv.x * i11) * r;
    const double A10 = (du.y * i00 + dv.y * i10) * r, A11 = (du.y * i01 + dv.y * i11) * r;
    const double tx = dst[0].x - (A00 * src[0].x + A01 * src[0].y);
    const double ty = dst[0].y - (A10 * src[0].x + A11 * src[0].y);
    Mat3 m = affine(A00, A01, tx, A10, A11, ty);
    if (!all_finite(m))
        return R::fail(Errc::Range, "the affine map is beyond double precision (entries above about 1.8e308): scale the points");
    set(m, 2, 0, 0.0); set(m, 2, 1, 0.0); set(m, 2, 2, 1.0);  // exactly affine
    return without_negative_zero(m);
}

Result<Mat3> solve_projective(const std::array<PointPair, 4>& pairs, double tol) {
    auto pr = prepare(pairs, tol, "the homography is not determined");
    if (!pr) return R(pr.err());
    const std::vector<Vec2>& src = pr->src;
    const std::vector<Vec2>& dst = pr->dst;
    const Frame& fs = pr->fs;
    const Frame& fd = pr->fd;
    if (auto ok = check_points(dst, fd, "image", true, tol); !ok)
        return R::fail(Errc::Degenerate, ok.error() + ", so no invertible homography maps onto them");
    // H_n = F_dst F_src^-1 in normalized coordinates (F maps the standard frame to the 4 points).
    Mat3 hn = frame4(fd.n) * glm::inverse(frame4(fs.n));
    // One step of iterative refinement on the 8x9 system A h = 0, with the largest entry of h held fixed.
    {
        std::array<double, 9> h{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) h[i * 3 + j] = at(hn, i, j);
        int fix = 0;
        for (int k = 1; k < 9; ++k)
            if (std::fabs(h[k]) > std::fabs(h[fix])) fix = k;
        std::array<std::array<double, 9>, 8> a{};
        for (int k = 0; k < 4; ++k) {
            const double x = fs.n[k].x, y = fs.n[k].y, u = fd.n[k].x, v = fd.n[k].y;
            a[2 * k] = {x, y, 1, 0, 0, 0, -u * x, -u * y, -u};
            a[2 * k + 1] = {0, 0, 0, x, y, 1, -v * x, -v * y, -v};
        }
        std::array<std::array<double, 8>, 8> a8{};
        std::array<double, 8> r{};
        for (int i = 0; i < 8; ++i) {
            double s = 0;
            for (int j = 0; j < 9; ++j) s += a[i][j] * h[j];
            r[i] = -s;
            for (int j = 0, c = 0; j < 9; ++j)
                if (j != fix) a8[i][c++] = a[i][j];
        }
        const linalg::Lu<8> lu(a8);
        if (!lu.singular) {
            const auto d = lu.solve(r);
            for (int j = 0, c = 0; j < 9; ++j)
                if (j != fix) h[j] += d[c++];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) set(hn, i, j, h[i * 3 + j]);
        }
    }
    Mat3 H = denormalize(hn, fs, fd);
    const double s = max_abs(H);
    const double w = at(H, 2, 2);
    // m22 is noise when it is below the rounding error of the sum that made it (H = T_dst^-1 H_n T_src:
    // m22 = g (-s cx) + h (-s cy) + i of H_n's bottom row)
    const double w_noise = 4 * std::numeric_limits<double>::epsilon() *
                           (std::fabs(at(hn, 2, 0) * fs.s * fs.c.x) + std::fabs(at(hn, 2, 1) * fs.s * fs.c.y) + std::fabs(at(hn, 2, 2)));
    const bool w_is_noise = std::fabs(w) <= w_noise;
    if (!w_is_noise && all_finite(H * (1.0 / w))) {
        H = H * (1.0 / w);
        set(H, 2, 2, 1.0);
    } else {
        // m22 = 0 (the origin is sent to infinity): unit Frobenius norm, first clearly non-zero entry positive.
        const Mat3 n = H * (1.0 / s);
        double len = 0;
        for (double x : to_rows(n)) len += x * x;
        len = std::sqrt(len);
        double sign = 1;
        for (double x : to_rows(n))
            if (std::fabs(x) > 1e-9) { sign = x < 0 ? -1 : 1; break; }
        H = n * (sign / len);
        if (w_is_noise) set(H, 2, 2, 0.0);
    }
    if (auto ok = check_solution(hn, H, fs, fd, src); !ok) return R(ok.err());
    return without_negative_zero(H);
}

// ---- Reading one "x,y->u,v" pair ------------------------------------------------------------------------
Result<PointPair> parse_point_pair(const std::string& text, int index) {
    using R = Result<PointPair>;
    const std::string form = "pair " + std::to_string(index) + " " + display_quoted(text) + ": ";
    const auto arrow = text.find("->");
    if (arrow == std::string::npos) return R::fail(form + "expected x,y->u,v (e.g. 0,0->3,1)");
    // one side "x,y" -> the point, or the message
    auto side = [&](const std::string& t, const char* which) -> Result<Vec2> {
        int depth = 0;
        size_t comma = std::string::npos;
        for (size_t i = 0; i < t.size(); ++i) {
            if (t[i] == '(') ++depth;
            else if (t[i] == ')') --depth;
            else if (t[i] == ',' && depth == 0) {
                if (comma != std::string::npos)
                    return Result<Vec2>::fail(form + "the " + which + " point has more than 2 coordinates; expected x,y->u,v");
                comma = i;
            }
        }
        if (comma == std::string::npos)
            return Result<Vec2>::fail(form + "the " + which + " point needs 2 coordinates separated by ','; expected x,y->u,v");
        const std::string parts[2] = {t.substr(0, comma), t.substr(comma + 1)};
        double xy[2];
        for (int k = 0; k < 2; ++k) {
            auto r = eval_number(parts[k]);
            if (!r) return Result<Vec2>::fail(r.code(), form + which + " " + (k ? "y" : "x") + " " + display_quoted(parts[k]) + ": " + r.error());
            xy[k] = r.value();
        }
        return Vec2(xy[0], xy[1]);
    };
    auto from = side(text.substr(0, arrow), "source");
    if (!from) return from.err();
    auto to = side(text.substr(arrow + 2), "image");
    if (!to) return to.err();
    return PointPair{from.value(), to.value()};
}

}  // namespace tl
