// rotation_report.cpp — the rotation part of a 4x4 transform and one rotation in every representation;
// see rotation_report.hpp.
#include "rotation_report.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "../display.hpp"
#include "../report2d.hpp"
#include "euler.hpp"
#include "expmap.hpp"
#include "quaternion.hpp"

namespace tl {

namespace {

using nlohmann::json;

double det3x3(const Mat3& a) {
    auto r = [&a](int i, int j) { return at(a, i, j); };
    return r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) - r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
           r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
}

json triple(double a, double b, double c) { return json{no_negative_zero(a), no_negative_zero(b), no_negative_zero(c)}; }

// Why an orthonormality check failed, in words: a uniform scale by s, a collapse, or the columns' lengths
// and angles.
std::string not_orthonormal_text(const Mat3& l, double tol) {
    const Mat3 g = glm::transpose(l) * l;   // the Gram matrix of the columns
    const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
    double off = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) off = std::max(off, std::fabs(g[j][i] - (i == j ? s2 : 0.0)));
    if (s2 > 0 && off <= 2 * tol * s2) return "it scales by " + display_short(std::sqrt(s2));
    const double d = det3x3(l);
    if (d == 0 || std::fabs(d) <= tol * std::pow(std::max(s2, 0.0), 1.5))
        return "det = 0: it collapses space (a rotation keeps every length)";
    const double len[3] = {std::sqrt(g[0][0]), std::sqrt(g[1][1]), std::sqrt(g[2][2])};
    const double big = std::max(len[0], std::max(len[1], len[2]));
    bool unit = true, perpendicular = true;
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(len[i] - 1) > tol) unit = false;
        for (int j = i + 1; j < 3; ++j)
            if (std::fabs(g[j][i]) > 2 * tol * len[i] * len[j]) perpendicular = false;
    }
    std::string t = "its columns ";
    if (!unit)
        t += "have lengths " + display_short(len[0], big) + ", " + display_short(len[1], big) + ", " +
             display_short(len[2], big) + (perpendicular ? "" : " and ");
    if (!perpendicular) t += "are not perpendicular";
    return t + " (a rotation's columns are perpendicular unit vectors)";
}

}  // namespace

Result<Mat3> rotation_part(const Mat4& m, double tol) {
    if (!(tol >= 0 && tol < 1)) tol = kTol;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(at(m, r, c)))
                return Result<Mat3>::fail("not a rotation: an entry is not a finite number");
    const double g = at(m, 3, 0), h = at(m, 3, 1), i = at(m, 3, 2), w = at(m, 3, 3);
    if (w == 0 || std::max(std::fabs(g), std::max(std::fabs(h), std::fabs(i))) > tol * std::fabs(w))
        return Result<Mat3>::fail("not a rotation: it is projective (bottom row " + display_number(g) + " " +
                                  display_number(h) + " " + display_number(i) + " " + display_number(w) + ")");
    // up to the factor w: [L t; 0 w] is [L/w t/w; 0 1]
    Mat3 l;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) set(l, r, c, at(m, r, c) / w);
    const Vec3 t(at(m, 0, 3) / w, at(m, 1, 3) / w, at(m, 2, 3) / w);
    if (!all_finite(l) || !std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
        return Result<Mat3>::fail("not a rotation: its entries divided by w are beyond double precision");
    double lmax = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) lmax = std::max(lmax, std::fabs(at(l, r, c)));
    const double tmax = std::max(std::fabs(t.x), std::max(std::fabs(t.y), std::fabs(t.z)));
    if (tmax > tol * std::max(1.0, lmax))
        return Result<Mat3>::fail("not a rotation about the origin: it has a translation (" + display_short(t.x, tmax) +
                                  ", " + display_short(t.y, tmax) + ", " + display_short(t.z, tmax) + ")");
    // orthonormal: L^T L = I, each singular value within about tol of 1
    const Mat3 gram = glm::transpose(l) * l;
    double dev = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) dev = std::max(dev, std::fabs(gram[c][r] - (r == c ? 1.0 : 0.0)));
    if (dev > 2 * tol) return Result<Mat3>::fail("not a rotation: it is not orthonormal: " + not_orthonormal_text(l, tol));
    if (det3x3(l) < 0) return Result<Mat3>::fail("not a rotation: det = -1: a reflection");
    return l;
}

std::string rotation_json(const Mat3& r) {
    json j;
    j["matrix"] = matrix_rows_json(r);
    const Quat q = quat_from_matrix(r);
    j["quaternion"] = json{no_negative_zero(q.w), no_negative_zero(q.x), no_negative_zero(q.y), no_negative_zero(q.z)};
    j["quaternion_order"] = "wxyz";
    const AxisAngle aa = log_map(r);
    j["axis"] = triple(aa.axis.x, aa.axis.y, aa.axis.z);
    j["angle"] = no_negative_zero(aa.angle_deg);
    j["rotation_vector"] = triple(aa.rotation_vector_deg.x, aa.rotation_vector_deg.y, aa.rotation_vector_deg.z);
    json euler = json::object(), lock = json::object(), second = json::object();
    for (const EulerOrder& o : all_euler_orders()) {
        const EulerSolution s = matrix_to_euler(r, o);
        const std::string name = o.name();
        euler[name] = triple(s.angles[0], s.angles[1], s.angles[2]);
        lock[name] = json{{"locked", s.gimbal_lock}, {"sign", s.lock_sign < 0 ? -1 : 1}, {"sum", no_negative_zero(s.lock_sum)}};
        if (s.has_second) second[name] = triple(s.second[0], s.second[1], s.second[2]);
    }
    j["euler"] = euler;
    j["gimbal_lock"] = lock;
    j["second"] = second;
    return j.dump();
}

}  // namespace tl
