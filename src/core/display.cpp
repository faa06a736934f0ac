// display.cpp — numbers and matrices for people; see display.hpp for the rules.
#include "display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "expr.hpp"

namespace tl {

bool is_displayable(double v) { return std::isfinite(v); }

std::string display_number(double v) {
    if (!std::isfinite(v)) return "(not a finite number)";
    if (v == 0) return "0";                                  // also -0
    const std::string full = format_number(v);               // shortest round trip
    // Rounded to 12 significant digits, then spelled the way format_number spells that value.
    auto rounded = eval_number(g_format(v, 12));
    if (!rounded.ok() || !std::isfinite(rounded.value()) || rounded.value() == 0) return full;
    const std::string s = format_number(rounded.value());
    return s.size() <= full.size() ? s : full;  // at most 12 significant digits unless the exact spelling is shorter
}

std::string display_short(double v, double scale) {
    if (!std::isfinite(v)) return "(not a finite number)";
    if (v == 0 || std::fabs(v) < 1e-12 * scale) return "0";
    const std::string s = g_format(v, 6);
    return s == "-0" ? "0" : s;
}

std::string display_point(double x, double y) {
    const double s = std::max(std::fabs(x), std::fabs(y));
    return "(" + display_short(x, s) + ", " + display_short(y, s) + ")";
}

namespace {
// The rows of an n x n matrix, each column right-aligned to its widest entry.
template <class M, int N>
std::string matrix_lines(const M& m, const std::string& indent) {
    std::string cell[N][N];
    size_t width[N] = {};
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) {
            cell[r][c] = display_number(m[c][r]);
            width[c] = std::max(width[c], cell[r][c].size());
        }
    std::string out;
    for (int r = 0; r < N; ++r) {
        out += indent + "[";
        for (int c = 0; c < N; ++c) out += " " + std::string(width[c] - cell[r][c].size(), ' ') + cell[r][c];
        out += " ]\n";
    }
    return out;
}
}  // namespace

std::string display_matrix(const Mat3& m, const std::string& indent) { return matrix_lines<Mat3, 3>(m, indent); }
std::string display_matrix(const Mat4& m, const std::string& indent) { return matrix_lines<Mat4, 4>(m, indent); }

std::string display_quoted(const std::string& text) {
    if (text.size() <= kQuotedBytes) return "\"" + text + "\"";
    std::size_t cut = kQuotedBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    return "\"" + text.substr(0, cut) + "…\" (" + std::to_string(text.size()) + " bytes)";
}

std::string display_decimals(double v, int decimals) {
    if (std::fabs(v) < 5e-13) return "0";
    char buf[48];
    double r = std::round(v);
    if (std::fabs(v - r) < 1e-9 * (1 + std::fabs(v))) {
        std::snprintf(buf, sizeof buf, "%.0f", r);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

}  // namespace tl
