// compare.cpp — tolerant comparisons and cell reading (see compare.hpp).
#include "worksheet/compare.hpp"

#include <cmath>

#include "expr.hpp"

namespace tl::ws {
using nlohmann::json;

std::string trimmed(const std::string& s) {
    std::size_t a = s.find_first_not_of(" \t\n"), b = s.find_last_not_of(" \t\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

namespace {
std::string cell_name(int r, int c) { return "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1); }
}  // namespace

bool close(double a, double b, const Tolerance& tol) {
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
    return std::fabs(a - b) <= tol.abs + tol.rel * std::fabs(b);
}

MatrixMatch compare_matrix(const Mat3& given, const Mat3& expected, const Tolerance& tol, bool projective) {
    MatrixMatch v;
    double k = 1;
    if (projective) {
        double gg = 0, ge = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                gg += at(given, r, c) * at(given, r, c);
                ge += at(given, r, c) * at(expected, r, c);
            }
        k = gg > 0 ? ge / gg : 0;
    }
    v.scale = k;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            bool bad = !close(k * at(given, r, c), at(expected, r, c), tol) || (projective && k == 0);
            v.wrong[r * 3 + c] = bad;
            v.wrong_count += bad ? 1 : 0;
        }
    v.correct = v.wrong_count == 0;
    return v;
}

bool same_point(const Vec3& given, const Vec3& expected, const Tolerance& tol, bool projective) {
    double k = 1;
    if (projective) {
        double gg = glm::dot(given, given), ge = glm::dot(given, expected);
        if (!(gg > 0)) return false;
        k = ge / gg;
        if (k == 0) return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!close(k * given[i], expected[i], tol)) return false;
    return true;
}

ReadCells read_cells(const json& cells) {
    ReadCells out;
    if (!cells.is_array() || cells.size() != 3) {
        out.errors.push_back({0, 0, "expected 3 rows of 3 cells"});
        return out;
    }
    for (int r = 0; r < 3; ++r) {
        const json& row = cells[r];
        if (!row.is_array() || row.size() != 3) {
            out.errors.push_back({r, 0, "row " + std::to_string(r + 1) + " needs 3 cells"});
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            const json& cell = row[c];
            double v = 0;
            if (cell.is_number()) v = cell.get<double>();
            else if (cell.is_string()) {
                std::string t = trimmed(cell.get<std::string>());
                if (t.empty()) { out.errors.push_back({r, c, cell_name(r, c) + " is empty"}); continue; }
                auto n = eval_number(t);
                if (!n) { out.errors.push_back({r, c, cell_name(r, c) + ": " + n.error()}); continue; }
                v = *n;
            } else {
                out.errors.push_back({r, c, cell_name(r, c) + " must be a number"});
                continue;
            }
            if (!std::isfinite(v)) { out.errors.push_back({r, c, cell_name(r, c) + " is not a finite number"}); continue; }
            set(out.m, r, c, v);
        }
    }
    out.ok = out.errors.empty();
    return out;
}


bool same_direction(const Vec3& given, const Vec3& expected, const Tolerance& tol) {
    if (!close(given.z, 0.0, tol)) return false;
    const double gg = given.x * given.x + given.y * given.y;
    if (!(gg > 0)) return false;
    const double k = (given.x * expected.x + given.y * expected.y) / gg;   // least squares: k * given ≈ expected
    if (!(k > 0)) return false;
    return close(k * given.x, expected.x, tol) && close(k * given.y, expected.y, tol);
}

}  // namespace tl::ws
