// display.hpp — numbers and matrices for people: the one place where the core formats numbers as text
// for humans (CLI output, summaries, error messages). Machine spellings stay in expr.hpp:
// format_number() (shortest round-trip decimal, what JSON and normalized expressions use) and g_format()
// (printf %.*g with '.' and e5 exponents); everything here is built on them.
//
// Rules, for every function below:
//   * 12 significant digits at most (1.5000000000000004 -> "1.5", 1/3 -> "0.333333333333"); tiny values
//     keep their digits (1e-13 -> "1e-13"); only an exact zero prints "0"; -0 prints "0".
//   * the decimal point is always '.', exponents read "1e-13", "2.5e20" (no '+', no leading zeros).
//   * never "nan" or "inf": a caller that can meet a non-finite value checks is_displayable() first and
//     says what went wrong in words (e.g. "entries too large to decompose: scale the matrix"). As a last
//     line of defence a non-finite value prints as "(not a finite number)".
#pragma once
#include <cstddef>
#include <string>

#include "transform2d.hpp"
#include "transform3d.hpp"

namespace tl {

bool is_displayable(double v);                         // finite
std::string display_number(double v);                  // 12 significant digits (see above)
// A short number for sentences: 6 significant digits. A value below 1e-12 * `scale` is rounding noise next
// to the other numbers of the sentence and reads "0" (scale = 0: only an exact 0 does).
std::string display_short(double v, double scale = 0);
// A worksheet number (feedback, worked solutions, MathML matrices): whole numbers plain, others to at most
// `decimals` decimals with trailing zeros dropped (0.70710678 -> "0.7071", 2.5 -> "2.5"); below 5e-13 -> "0".
std::string display_decimals(double v, int decimals = 4);
// "(x, y)" in short numbers, noise relative to the larger coordinate shown as 0.
std::string display_point(double x, double y);
// The matrix as the lecture prints it: three bracketed rows, columns right-aligned, display_number() entries,
// each row prefixed by `indent` and ended by a newline.
std::string display_matrix(const Mat3& m, const std::string& indent = "");
std::string display_matrix(const Mat4& m, const std::string& indent = "");   // the 4x4, the same way
// A text a person typed, quoted in a message: in full up to kQuotedBytes bytes, else its start (never cut
// inside a UTF-8 character), "…" and its length — a hostile 60,000-character input must not make a
// 60,000-character message. "\"1,2\"", "\"1+1+1+…\" (60003 bytes)".
constexpr std::size_t kQuotedBytes = 60;
std::string display_quoted(const std::string& text);
// Old names (kept compiling for existing callers).
inline std::string display_number(double v, double /*scale, no longer used: nothing is rounded to 0*/) {
    return display_number(v);
}
inline std::string matrix_text(const Mat3& m, const std::string& indent = "") { return display_matrix(m, indent); }

}  // namespace tl
