// euler.cpp — Euler angles in all 12 orders, intrinsic and extrinsic; see euler.hpp.
//
// matrix_to_euler (Shoemake's reduction, as SciPy): an intrinsic order (i, j, k) is XYZ (Tait–Bryan) or
// XYX (proper Euler) after renaming the axes. With P the permutation matrix taking x, y, z to i, j and the
// third axis k' (k' = k for Tait–Bryan, the axis not named for proper Euler) and e = det P (+1 for the
// cyclic orders), P R_x(t) P^T = R_i(e t), so R_ijk(a, b, c) = P R_XYZ(e a, e b, e c) P^T: the matrix
// M[r][c] = R[axis r][axis c] is solved as XYZ / XYX and the angles multiplied by e. Extrinsic (a, b, c)
// about (i, j, k) is intrinsic (c, b, a) about (k, j, i).
//
// XYZ, M = Rx(a) Ry(b) Rz(c):  M02 = sin b, M12 = -sin a cos b, M22 = cos a cos b, M00 = cos b cos c,
//   M10 + M21 = (1 + sin b) sin(a + c),  M11 - M20 = (1 + sin b) cos(a + c),
//   M10 - M21 = (1 - sin b) sin(c - a),  M11 + M20 = (1 - sin b) cos(c - a).
// XYX, M = Rx(a) Ry(b) Rx(c):  M00 = cos b, M10 = sin a sin b, M20 = -cos a sin b,
//   M21 - M12 = (1 + cos b) sin(a + c),  M11 + M22 = (1 + cos b) cos(a + c),
//   M21 + M12 = (1 - cos b) sin(a - c),  M11 - M22 = (1 - cos b) cos(a - c).
// The middle angle is atan2 of its sine and cosine, the small one of the two read as the mean of its two
// spellings (row and column); the distance from the lock is atan2 of the small one and the large one: a
// robust measure in degrees, also for a matrix slightly off orthonormal. The first angle comes from its
// column, the third from the combination a ± c that is well determined on that side of the lock (the
// factor 1 + ... is near 2 there): near the lock the first angle is poorly determined by the matrix (and
// its rounding error only moves the triple along the nearly locked family), while the combination the
// matrix does fix stays accurate. At the lock (first + sign * third = sum) the sum is that combination.
#include "euler.hpp"

#include <cmath>

#include "../display.hpp"
#include "detail.hpp"

namespace tl {

namespace {

using rotation_detail::rad_to_deg;

constexpr char kLower[3] = {'x', 'y', 'z'};

int parity(int i, int j) { return (j == (i + 1) % 3) ? 1 : -1; }   // of (i, j, the third axis)

// The intrinsic solution of the order (i, j, k).
EulerSolution solve_intrinsic(const Mat3& r, int i, int j, int k, double tol_deg) {
    const bool proper = i == k;
    const int ax[3] = {i, j, proper ? 3 - i - j : k};
    const double e = parity(i, j);
    auto m = [&r, &ax](int row, int col) { return at(r, ax[row], ax[col]); };
    // solve the renamed matrix as XYZ / XYX: (a, b, c) with a + s c = sum at the lock
    double a, b, c, lock_dist, lock_b, s, sum;
    if (!proper) {
        const double sb = m(0, 2);
        const double cb = 0.5 * (std::hypot(m(0, 0), m(0, 1)) + std::hypot(m(1, 2), m(2, 2)));
        b = rad_to_deg(std::atan2(sb, cb));
        lock_dist = rad_to_deg(std::atan2(cb, std::fabs(sb)));
        lock_b = sb >= 0 ? 90 : -90;
        s = sb >= 0 ? 1 : -1;
        a = rad_to_deg(std::atan2(-m(1, 2), m(2, 2)));
        if (sb >= 0) {
            sum = rad_to_deg(std::atan2(m(1, 0) + m(2, 1), m(1, 1) - m(2, 0)));   // a + c
            c = sum - a;
        } else {
            sum = rad_to_deg(std::atan2(m(2, 1) - m(1, 0), m(1, 1) + m(2, 0)));   // a - c
            c = a - sum;
        }
    } else {
        const double cb = m(0, 0);
        const double sb = 0.5 * (std::hypot(m(0, 1), m(0, 2)) + std::hypot(m(1, 0), m(2, 0)));
        b = rad_to_deg(std::atan2(sb, cb));
        lock_dist = rad_to_deg(std::atan2(sb, std::fabs(cb)));
        lock_b = cb >= 0 ? 0 : 180;
        s = cb >= 0 ? 1 : -1;
        a = rad_to_deg(std::atan2(m(1, 0), -m(2, 0)));
        if (cb >= 0) {
            sum = rad_to_deg(std::atan2(m(2, 1) - m(1, 2), m(1, 1) + m(2, 2)));   // a + c
            c = sum - a;
        } else {
            sum = rad_to_deg(std::atan2(m(2, 1) + m(1, 2), m(1, 1) - m(2, 2)));   // a - c
            c = a - sum;
        }
    }
    EulerSolution out;
    if (lock_dist <= tol_deg) {
        // renamed back: e a + s e c = sum, so a + s c = e sum; the lock angle itself is unchanged as a
        // rotation (R_j(-90 e) for Tait–Bryan is the other lock, hence the sign follows b's new sign)
        out.gimbal_lock = true;
        out.lock_sign = s;
        out.lock_sum = wrap_deg(e * sum);
        out.angles = {out.lock_sum, proper ? lock_b : e * lock_b, 0.0};
        return out;
    }
    a *= e;
    b *= e;
    c *= e;
    if (proper && b < 0) {   // the middle angle back in [0, 180]: the other triple
        a += 180;
        b = -b;
        c += 180;
    }
    out.angles = {wrap_deg(a), wrap_deg(b) + 0.0, wrap_deg(c)};
    out.has_second = true;
    // Tait–Bryan: (a + 180, 180 - b, c + 180); proper Euler: (a + 180, -b, c + 180)
    out.second = {wrap_deg(a + 180), wrap_deg(proper ? -b : 180 - b), wrap_deg(c + 180)};
    return out;
}

}  // namespace

std::string EulerOrder::name() const {
    std::string n;
    for (int a : axes) n += intrinsic ? static_cast<char>(kLower[a] - 'a' + 'A') : kLower[a];
    return n;
}

Result<EulerOrder> parse_euler_order(const std::string& text) {
    const std::string example = " (an order is three of the letters x, y, z, like XYZ or zyx)";
    if (text.size() != 3)
        return Result<EulerOrder>::fail("the Euler order " + display_quoted(text) + " has " +
                                        std::to_string(text.size()) + (text.size() == 1 ? " character" : " characters") +
                                        ", not 3" + example);
    EulerOrder o;
    int upper = 0;
    for (int p = 0; p < 3; ++p) {
        const char ch = text[static_cast<size_t>(p)];
        const char low = (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
        if (low != 'x' && low != 'y' && low != 'z')
            return Result<EulerOrder>::fail("the Euler order " + display_quoted(text) + " has " + display_quoted(std::string(1, ch)) +
                                                " at position " + std::to_string(p + 1) + ": only x, y and z name axes",
                                            p + 1);
        o.axes[static_cast<size_t>(p)] = low - 'x';
        if (ch != low) ++upper;
    }
    if (upper != 0 && upper != 3)
        return Result<EulerOrder>::fail("the Euler order " + display_quoted(text) + " mixes upper and lower case: write " +
                                        o.name() + " (intrinsic) or " + EulerOrder{o.axes, false}.name() + " (extrinsic)");
    o.intrinsic = upper == 3;
    for (int p = 0; p < 2; ++p)
        if (o.axes[static_cast<size_t>(p)] == o.axes[static_cast<size_t>(p + 1)])
            return Result<EulerOrder>::fail("the Euler order " + display_quoted(text) + " turns about " +
                                                std::string(1, text[static_cast<size_t>(p)]) +
                                                " twice in a row (positions " + std::to_string(p + 1) + " and " +
                                                std::to_string(p + 2) + "): two neighbours must differ",
                                            p + 2);
    return o;
}

const std::vector<EulerOrder>& all_euler_orders() {
    static const std::vector<EulerOrder> orders = [] {
        const std::array<std::array<int, 3>, 12> axes = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                                         {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}}};
        std::vector<EulerOrder> v;
        for (bool intrinsic : {true, false})
            for (const auto& a : axes) v.push_back(EulerOrder{a, intrinsic});
        return v;
    }();
    return orders;
}

Mat3 euler_to_matrix(const EulerOrder& order, const EulerAngles& deg) {
    using rotation_detail::axis_rotation;
    const Mat3 r1 = axis_rotation(order.axes[0], deg[0]);
    const Mat3 r2 = axis_rotation(order.axes[1], deg[1]);
    const Mat3 r3 = axis_rotation(order.axes[2], deg[2]);
    return order.intrinsic ? r1 * r2 * r3 : r3 * r2 * r1;
}

EulerSolution matrix_to_euler(const Mat3& m, const EulerOrder& order, double tol_deg) {
    if (!all_finite(m)) return EulerSolution{};
    if (!(tol_deg >= 0)) tol_deg = 0;
    const auto& ax = order.axes;
    if (order.intrinsic) return solve_intrinsic(m, ax[0], ax[1], ax[2], tol_deg);
    // extrinsic (a, b, c) about (i, j, k) = intrinsic (c, b, a) about (k, j, i)
    EulerSolution s = solve_intrinsic(m, ax[2], ax[1], ax[0], tol_deg);
    std::swap(s.angles[0], s.angles[2]);
    std::swap(s.second[0], s.second[2]);
    if (s.gimbal_lock) {
        // intrinsic family: c + s a = sum, so a + s c = s sum; reported with the third (c) = 0
        s.lock_sum = wrap_deg(s.lock_sign * s.lock_sum);
        s.angles = {s.lock_sum, s.angles[1], 0.0};
    }
    return s;
}

}  // namespace tl
