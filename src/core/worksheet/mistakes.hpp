// mistakes.hpp — the built-in mistakes: their ids, and the wrong answers they make, as rewrites of
// the answer's syntax tree (reverse the factors, leave one out, invert, turn the angles the other way,
// read degrees as radians) or of its matrix (transpose, the row-vector layout, a dropped bottom row, a
// flipped sign, a multiple). Diagnosing a student's answer with them is in diagnose.hpp.
//
// Built-in ids:
//   transpose        the transpose of the answer
//   reversed_order   the factors multiplied in the reverse order (says which is applied first)
//   inverse          the inverse of the answer
//   degrees_radians  degrees taken as radians, or radians as degrees
//   wrong_direction  rotation in the wrong direction (clockwise for counter-clockwise)
//   row_vector       translation in the bottom row (row-vector convention)
//   homogeneous_row  bottom row missing or not 0 0 1 for an affine answer
//   sign_error       one entry with the wrong sign (names the cell)
//   missing_factor   one factor of a product left out
//   scaled           a multiple of the answer where the normalized form is asked (affine)
//   direction_point  point steps: the point treated as a direction (w = 0: translation dropped)
//   no_divide        point steps: (x, y, w) not divided by w
//   opposite_direction  direction steps: the direction reversed (a negative multiple)
// Other diagnosis ids in verdicts: "option:<id>" (choice feedback), "map_count", "non_contractive",
// "low_overlap" (ifs steps), and the step's own custom mistake ids.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "expr.hpp"
#include "transform2d.hpp"

namespace tl::ws {

const std::vector<std::string>& mistake_ids();
bool is_builtin_mistake(const std::string& id);

// ---- Rewrites of the tree (empty when the mistake does not apply to this expression) -----------
Expr reversed_factors(const std::vector<Expr>& factors);                       // F_n … F_1
Expr without_factor(const std::vector<Expr>& factors, std::size_t k);          // the product less F_k
Expr inverted(const Expr& e);                                                  // inv(e)
// The inverse of one factor written as a primitive: T(a, b) -> T(-a, -b), R(a) -> R(-a), S(a, b) ->
// S(1/a, 1/b), Hx(k) -> Hx(-k), reflections themselves; inv(f) for a factor with no such spelling.
Expr inverse_primitive(const Expr& f);
std::optional<Expr> angles_negated(const Expr& e);      // every rotation R(a…) as R(-a…): none when there is none
std::optional<Expr> angle_units_swapped(const Expr& e); // R(a) -> R(a rad), R(a rad) -> R(a)
bool has_radians(const Expr& e);                        // some angle is written with 'rad'

// ---- Rewrites of the matrix ---------------------------------------------------------------------
Mat3 transposed(const Mat3& m);
std::optional<Mat3> row_vector_layout(const Mat3& m);   // translation moved to the bottom row (affine with a translation)
std::optional<Mat3> bottom_row_dropped(const Mat3& m);  // affine: the 1 of the bottom row left out
std::optional<Mat3> sign_flipped(const Mat3& m, int* row = nullptr, int* col = nullptr);  // the most telling non-zero entry
bool is_affine(const Mat3& m);                          // bottom row 0 0 1 (to 1e-12)
bool same_matrix(const Mat3& a, const Mat3& b, double eps = 1e-9);  // entrywise, relative

// ---- How a reader names a factor ---------------------------------------------------------------
// T(3, 1) -> "translates by (3, 1)", S(2, 2) -> "scales by (2, 2)", inv(X) -> "undoes X".
std::string describe_factor(const Expr& f);
// T(3, 1) -> "the translation T(3, 1)", R(30) -> "the rotation R(30)".
std::string noun_factor(const Expr& f);

}  // namespace tl::ws
