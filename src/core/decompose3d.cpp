// decompose3d.cpp — polar decomposition and scale factors of the linear part of a 3D transform
// (decompose3d.hpp), from a one-sided Jacobi SVD on the 3x3 scaled by a power of 2.
#include "decompose3d.hpp"

#include <algorithm>
#include <cmath>

namespace tl {

namespace {

bool finite3(const Mat3& m) {
    for (double v : to_rows(m))
        if (!std::isfinite(v)) return false;
    return true;
}

Mat3 no_negative_zero3(Mat3 m) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (at(m, i, j) == 0) set(m, i, j, 0.0);
    return m;
}

// A = U diag(s) V^T for a 3x3 with entries at most about 1: one-sided Jacobi on the columns of A,
// rotations accumulated in V; s descending. U is completed to an orthonormal basis where s vanishes,
// with det U chosen so that det(U V^T) = +1 then (a singular A gets a rotation).
void svd3(const Mat3& a, Mat3& u, std::array<double, 3>& s, Mat3& v) {
    double col[3][3], vc[3][3];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            col[j][i] = at(a, i, j);
            vc[j][i] = i == j ? 1.0 : 0.0;
        }
    for (int sweep = 0; sweep < 60; ++sweep) {
        bool rotated = false;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                double al = 0, be = 0, ga = 0;
                for (int i = 0; i < 3; ++i) {
                    al += col[p][i] * col[p][i];
                    be += col[q][i] * col[q][i];
                    ga += col[p][i] * col[q][i];
                }
                if (ga == 0 || std::fabs(ga) <= 1e-17 * std::sqrt(al * be)) continue;
                rotated = true;
                const double zeta = (be - al) / (2 * ga);
                const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::fabs(zeta) + std::sqrt(1 + zeta * zeta));
                const double cs = 1 / std::sqrt(1 + t * t), sn = cs * t;
                for (int i = 0; i < 3; ++i) {
                    double x = col[p][i], y = col[q][i];
                    col[p][i] = cs * x - sn * y;
                    col[q][i] = sn * x + cs * y;
                    x = vc[p][i];
                    y = vc[q][i];
                    vc[p][i] = cs * x - sn * y;
                    vc[q][i] = sn * x + cs * y;
                }
            }
        if (!rotated) break;
    }
    std::array<double, 3> sv{};
    for (int j = 0; j < 3; ++j) sv[j] = std::sqrt(col[j][0] * col[j][0] + col[j][1] * col[j][1] + col[j][2] * col[j][2]);
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return sv[x] > sv[y]; });
    Vec3 uc[3], vv[3];
    for (int k = 0; k < 3; ++k) {
        const int j = order[k];
        s[k] = sv[j];
        vv[k] = Vec3(vc[j][0], vc[j][1], vc[j][2]);
        uc[k] = Vec3(col[j][0], col[j][1], col[j][2]);
    }
    // a singular value at the rounding level of the largest carries no direction: complete U instead
    const double floor = 4e-16 * s[0];
    int full = 0;
    for (int k = 0; k < 3; ++k)
        if (s[k] > floor && s[k] > 0) {
            uc[k] /= s[k];
            ++full;
        }
    const double det_v = glm::dot(glm::cross(vv[0], vv[1]), vv[2]);
    if (full == 0) uc[0] = Vec3(1, 0, 0);
    if (full <= 1) {
        // any unit vector perpendicular to uc[0]
        const Vec3 e = std::fabs(uc[0].x) <= std::fabs(uc[0].y) && std::fabs(uc[0].x) <= std::fabs(uc[0].z) ? Vec3(1, 0, 0)
                       : std::fabs(uc[0].y) <= std::fabs(uc[0].z)                                         ? Vec3(0, 1, 0)
                                                                                                           : Vec3(0, 0, 1);
        uc[1] = glm::normalize(glm::cross(uc[0], e));
    }
    if (full <= 2) uc[2] = glm::cross(uc[0], uc[1]) * (det_v < 0 ? -1.0 : 1.0);
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) {
            set(u, i, k, uc[k][i]);
            set(v, i, k, vv[k][i]);
        }
}

}  // namespace

Result<Decomposition3> decompose(const Mat4& m) {
    using R = Result<Decomposition3>;
    if (!all_finite(m)) return R::fail(Errc::Invalid, "the matrix has an entry that is not a finite number");
    const double w = at(m, 3, 3);
    const bool divide = w != 0 && std::fabs(w) > 1e-12 * max_abs(m);
    auto entry = [&](int r, int c) { return divide ? at(m, r, c) / w : at(m, r, c); };
    const char* too_large = "entries too large to decompose: scale the matrix (a multiple of it is the same transform)";
    Decomposition3 d;
    d.translation = Vec3(entry(0, 3), entry(1, 3), entry(2, 3));
    Mat3 a(1.0);
    double sa = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            set(a, i, j, entry(i, j));
            sa = std::max(sa, std::fabs(entry(i, j)));
        }
    if (!std::isfinite(sa) || !std::isfinite(d.translation.x) || !std::isfinite(d.translation.y) ||
        !std::isfinite(d.translation.z))
        return R::fail(Errc::Range, too_large);
    const double k = sa > 0 ? std::ldexp(1.0, std::ilogb(sa)) : 1.0;  // a power of 2: scaling is exact
    Mat3 u(1.0), v(1.0);
    std::array<double, 3> s{};
    svd3(a * (1.0 / k), u, s, v);
    d.svd_u = u;
    d.svd_v = v;
    d.polar_r = u * glm::transpose(v);
    d.reflection = det3(d.polar_r) < 0;
    Mat3 sig(0.0);
    for (int i = 0; i < 3; ++i) set(sig, i, i, s[i]);
    Mat3 sm = v * sig * glm::transpose(v);
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {  // exactly symmetric
            const double o = (at(sm, i, j) + at(sm, j, i)) / 2;
            set(sm, i, j, o);
            set(sm, j, i, o);
        }
    d.polar_s = sm * k;
    for (int i = 0; i < 3; ++i) d.scale_factors[i] = s[i] * k;
    if (sa == 0) {
        d.polar_s = Mat3(0.0);
        d.scale_factors = {0, 0, 0};
    }
    if (!finite3(d.polar_s) || !finite3(d.polar_r) || !std::isfinite(d.scale_factors[0]))
        return R::fail(Errc::Range, too_large);
    d.polar_r = no_negative_zero3(d.polar_r);
    d.polar_s = no_negative_zero3(d.polar_s);
    d.svd_u = no_negative_zero3(d.svd_u);
    d.svd_v = no_negative_zero3(d.svd_v);
    for (double& f : d.scale_factors) f = f == 0 ? 0.0 : f;
    for (int i = 0; i < 3; ++i)
        if (d.translation[i] == 0) d.translation[i] = 0.0;
    return d;
}

}  // namespace tl
