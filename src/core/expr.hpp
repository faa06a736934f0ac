// expr.hpp — the transform expression language (used by the CLI, the page and the worksheets).
//
//   expr    := factor ( ['*'] factor )*         juxtaposition or '*'; the rightmost is applied first
//   factor  := atom [ '^' ['-'] INTEGER ]        R(30)^3, T(1,2)^-1 ((A^2)^3 needs the parentheses)
//   atom    := NAME [ '(' num (',' num)* ')' ] | 'inv' '(' expr ')' | '(' expr ')' | matrix
//   matrix  := '[' row (';' row)* ']'            2D: 3x3, 2x3 (affine) or 2x2 (linear); 3D: 4x4 or 3x4 (affine);
//                                                entries split by spaces or ','; "[1 -2]" is two entries, "[1 - 2]" one
//   NAME, 2D := T(tx,ty) | R(deg) | R(deg,cx,cy) | S(sx,sy) | S(sx,sy,cx,cy) | H(shx,shy) | Hx(k) | Hy(k)
//            | Rex (across the x axis) | Rey (across the y axis) | Rl(deg) (across the line at deg)
//            | M(a,b,c,d,e,f) | M(a,...,i)
//   NAME, 3D := T(x,y,z) | S(sx,sy,sz) | Rx(deg) | Ry(deg) | Rz(deg) | R(deg, kx,ky,kz) (about the axis k,
//              normalized) | R(deg, kx,ky,kz, px,py,pz) (about the axis through p) | Q(w,x,y,z) (a quaternion,
//              scalar first, normalized) | Euler(ORDER, a,b,c) (ORDER: XYZ ... intrinsic, xyz ... extrinsic,
//              as in SciPy) | Rv(rx,ry,rz) (a rotation vector in degrees: angle |r| about r)
//            | viewing (src/core/viewing/viewing.hpp, OpenGL conventions: camera down -z, NDC z in [-1, 1]):
//              lookat(ex,ey,ez, tx,ty,tz, ux,uy,uz) (gluLookAt) | ortho(l,r,b,t,n,f) (glOrtho)
//              | frustum(l,r,b,t,n,f) (glFrustum) | perspective(fovy_deg, aspect, n, f) (gluPerspective,
//              top = n tan(fovy/2)) | Po | P(d) | Pa(d) (RPI's orthographic, eye-at-origin z = d and eye-at-(0,0,-d)
//              forms); a bad argument (l = r, n <= 0, up along the view, d = 0, ...) is an error at its column
//   NAME, both := S(s) | I
// Dimension: each name (with its argument count) and each matrix shape is 2D, 3D or either; a tree is
// the dimension of its parts, "either" alone counting as 2D. Mixing 2D and 3D parts is a parse error
// naming both. The 2D reflections are Rex/Rey (CS184's Re_x, Re_y): Rx, Ry, Rz are the 3D rotations.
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
#include <map>
#include <string>
#include <vector>

#include "result.hpp"
#include "transform2d.hpp"
#include "transform3d.hpp"

namespace tl {

// ---- Limits (hostile inputs) -------------------------------------------------------------------
// Every walk over a tree (evaluate, print, substitute, walk, factors, copies, destructors, the worksheet
// checker's rewrites) recurses once per level, so no tree may be deeper than the stack allows. The
// parser enforces these limits before any walk sees a tree; each refusal is an Error with Errc::Range
// and the column where the limit was crossed. Sized for the wasm build (1 MiB stack, see
// src/web/CMakeLists.txt), where about 4,000 levels still evaluate, with a wide margin below that.
constexpr int kMaxExprChars = 4096;  // characters in one expression (a longer text is refused unread)
constexpr int kMaxExprNodes = 1000;  // tree nodes: numbers, operators, functions, transforms, matrices
constexpr int kMaxExprDepth = 200;   // tree depth; a chain counts one level per operator (1+1+1: 3 levels)
constexpr int kMaxExprNesting = 100; // parentheses, inv(...), functions, unary minus, ^ inside each other
// evaluate() refuses a tree deeper than this instead of walking it: only a tree built by hand can be
// (the worksheet checker's rewrites of a parsed tree add a level or two).
constexpr int kMaxExprWalkDepth = 2 * kMaxExprDepth;

// Values of named parameters (a worksheet variant's numbers: "tx" -> 3).
using Params = std::map<std::string, double>;

// ---- The syntax tree ---------------------------------------------------------------------------
// One tree serves everything that reads an expression: evaluation, printing, the worksheet checker's
// mistakes (rewrites of the tree), parameter substitution. Columns are 1-based, in characters.

// A number: arithmetic over literals, pi, functions and (in worksheet files) parameter slots.
struct NumExpr {
    enum Op { Lit, Pi, Param, Neg, Add, Sub, Mul, Div, Pow, Call, Rad, Deg } op = Lit;
    double value = 0;                // Lit
    std::string fn;                  // Call: the function ("sqrt", "cos", ...); Param: the parameter's name
    std::vector<NumExpr> kids;       // operands / arguments
    int col = 1;                     // column of the operator / literal / name
};

struct Span { int begin = 1, end = 1; };   // columns [begin, end) of a node in its source text

// A transform: a named call T(3, 1), a matrix literal, inv(E), E^n, or a product of factors.
struct Expr {
    enum Kind { Call, Inv, Product, Matrix, Power } kind = Call;
    std::string name;                // Call: T, R, S, H, Hx, Hy, Rex, Rey, Rl, M, I, Rx, Ry, Rz, Q, Euler, Rv, lookat, ...
    std::string tag;                 // Call Euler: its order as written ("XYZ", "zyx")
    std::vector<NumExpr> args;       // Call arguments, or Matrix entries row by row
    int rows = 0, cols = 0;          // Matrix shape (2x2, 2x3 or 3x3; 3x4 or 4x4)
    std::vector<Expr> kids;          // Inv: 1, Product: >= 2 (leftmost first), Power: 1
    long power = 1;                  // Power: the whole exponent
    int col = 1;                     // column where the node starts
    Span span;                       // the node's source text
};

struct ParseOptions {
    std::vector<std::string> params; // names read as parameter slots (worksheet files); none elsewhere
};

// Parse without evaluating. Errors carry Errc::Syntax and the column (Errc::Range for the limits above).
Result<Expr> parse_transform(const std::string& text, const ParseOptions& opt = {});
Result<NumExpr> parse_number(const std::string& text, const ParseOptions& opt = {});

// Parameter slots replaced by their values (a negative value as -(|v|), so printing keeps its sign
// under ^). Fails naming a parameter that has no value.
Result<Expr> substitute(const Expr& e, const Params& values);
Result<NumExpr> substitute(const NumExpr& n, const Params& values);

// Evaluation: never NaN or Inf (division by zero, sqrt(-1), overflow, inv of a singular matrix are
// errors with the column). A parameter slot is looked up in `values` (an error when absent). A tree
// deeper than kMaxExprDepth (one built by hand; parsed ones never are) is refused, not walked.
// A 3D tree is refused by evaluate() (Errc::Invalid, "Rz(30) is a 3D transform …") and a 2D one by
// evaluate3d(); "either" trees (S(2), I) evaluate in both.
Result<Mat3> evaluate(const Expr& e, const Params& values = {});
Result<Mat4> evaluate3d(const Expr& e, const Params& values = {});

// The dimension of a tree: Either (only S(s), I and what is built of them), Two or Three; a mix of 2D and
// 3D parts is Errc::Syntax naming both parts and their columns (parse_transform already refuses it).
enum class Dim { Either, Two, Three };
Result<Dim> dimension(const Expr& e);
// What evaluating did for the user, for people: "Q(1, 1, 0, 0) is not a unit quaternion (|q| = 1.414):
// normalized", "the axis (0, 0, 2) of R(...) is normalized to (0, 0, 1)". Empty when nothing was done.
std::vector<std::string> evaluation_notes(const Expr& e, const Params& values = {});
Result<double> evaluate(const NumExpr& n, const Params& values = {});
// The depth of a tree (a leaf is 1; a number inside a transform counts the levels above it), measured
// without recursion.
int depth(const Expr& e);
int depth(const NumExpr& n);

// The canonical spelling: "T(3,1)S(2.0)" -> "T(3, 1) S(2)"; parse(print(x)) gives the same tree, so
// evaluating it gives the same bits; parameter slots print as their names.
std::string print(const Expr& e);
std::string print(const NumExpr& n);

// Building and taking apart (for rewrites): the top-level factors, leftmost first (one factor when e is
// not a product), and their product (the identity I for none, the factor itself for one).
std::vector<Expr> factors(const Expr& e);
Expr product_of(std::vector<Expr> fs);
Expr inverse_node(Expr e);                     // inv(e)
Expr matrix_literal(const Mat3& m);            // [a b c; d e f; g h i] with literal entries
Expr matrix_literal(const Mat4& m);            // the 4x4 [a b c d; ...]
NumExpr number_literal(double v);              // v, negative values as -(|v|)

// Visitor: every transform node, pre-order (a node before its kids), then every number node of it.
struct ExprVisitor {
    virtual ~ExprVisitor() = default;
    virtual void transform(const Expr&) {}
    virtual void number(const NumExpr&) {}
};
void walk(const Expr& e, ExprVisitor& v);
void walk(const NumExpr& n, ExprVisitor& v);

// ---- Text in, value out (parse + evaluate) -----------------------------------------------------
Result<Mat3> eval_transform(const std::string& text);   // a whole transform expression (2D)
Result<Mat4> eval_transform3d(const std::string& text); // a whole 3D transform expression (4x4)
Result<double> eval_number(const std::string& text);    // one number cell: "1/2", "sqrt(2)/2", "cos(45)"
// print(parse(text)); empty when the text does not parse (an expression that parses but fails to
// evaluate, e.g. S(1/0), still has a canonical spelling). Idempotent.
std::string normalize_transform(const std::string& text);
std::string format_number(double v);                     // shortest round-tripping decimal, "-0" printed as "0"
// printf's %.*g with '.' as the decimal point whatever the locale and the exponent as e5 / e-5 ("1e+06" ->
// "1e6"): the base of format_number and of the short numbers in messages (here and in transform2d.cpp).
std::string g_format(double v, int prec);

}  // namespace tl
