// expr.hpp — the transform expression language (used by the CLI, the page and the worksheets).
//
//   expr    := factor ( ['*'] factor )*         juxtaposition or '*'; the rightmost is applied first
//   factor  := atom [ '^' ['-'] INTEGER ]        R(30)^3, T(1,2)^-1 ((A^2)^3 needs the parentheses)
//   atom    := NAME [ '(' num (',' num)* ')' ] | 'inv' '(' expr ')' | '(' expr ')' | matrix
//   matrix  := '[' row (';' row)* ']'            3x3, 2x3 (affine) or 2x2 (linear); entries split by
//                                                spaces or ','; "[1 -2]" is two entries, "[1 - 2]" one
//   NAME    := T(tx,ty) | R(deg) | R(deg,cx,cy) | S(s) | S(sx,sy) | S(sx,sy,cx,cy) | H(shx,shy) | Hx(k)
//            | Hy(k) | Rx (across the x axis) | Ry (across the y axis) | Rl(deg) (across the line at deg)
//            | M(a,b,c,d,e,f) | M(a,...,i) | I
//   num     := sum ['rad' | 'deg' | '°']         'rad' only where an angle is expected: R(pi/4 rad)
//   sum/term/unary/power: + - * / ^ (right-assoc., -2^2 = -4), unary minus, parentheses, numbers
//              (3, .5, 1e-3; always '.'), pi, sqrt(x), abs(x), sin/cos/tan(x) in degrees,
//              asin/acos/atan(x) and atan2(y, x) giving degrees. Also accepted: − × · π °.
//
// Errors name the 1-based column (in characters) and what was expected, e.g.
//   "column 5: expected ',' or ')' in the arguments of T(tx, ty), found the number 2"
//   "column 1: unknown transform 'Q'; known: T, R, S, ..."      "column 7: division by zero"
// Evaluation never yields NaN or Inf (division by zero, sqrt(-1), overflow, inv of a singular matrix are errors).
// The full language reference is in the README ("The transform expression language").
#pragma once
#include <string>

#include "result.hpp"
#include "transform2d.hpp"

namespace tl {

Result<Mat3> eval_transform(const std::string& text);   // a whole transform expression
Result<double> eval_number(const std::string& text);    // one number cell: "1/2", "sqrt(2)/2", "cos(45)"
// Canonical spelling: "T(3,1)S(2.0)" -> "T(3, 1) S(2)"; keeps pi, rad and the grouping that matters, so
// eval(normalize(x)) == eval(x) bit for bit and normalize is idempotent. Empty when x does not parse
// (an expression that parses but fails to evaluate, e.g. S(1/0), still has a canonical spelling).
std::string normalize_transform(const std::string& text);
std::string format_number(double v);                     // shortest round-tripping decimal, "-0" printed as "0"
// printf's %.*g with '.' as the decimal point whatever the locale and the exponent as e5 / e-5 ("1e+06" ->
// "1e6"): the base of format_number and of the short numbers in messages (here and in transform2d.cpp).
std::string g_format(double v, int prec);

}  // namespace tl
