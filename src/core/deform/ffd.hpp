// ffd.hpp — free-form deformation (Sederberg & Parry 1986) in the plane, for #fig=ffd (RPI lecture 1's
// "general transformation"): a bivariate Bezier lattice of nu x nv control points P_ij over a box; a point p
// with lattice coordinates (s, t) in [0, 1]^2 goes to
//     FFD(p) = sum_i sum_j B_i^(nu-1)(s) B_j^(nv-1)(t) P_ij,      B_i^n(t) = C(n, i) t^i (1 - t)^(n - i)
// (the 2D, bivariate form the slide shows; the paper's is the trivariate one). The undisturbed lattice (P_ij on a
// regular grid over the box) is the identity (linear precision); moving one control point moves p by its weight.
// Beside it, the figure's comparison cases come from the same lattice: the affine map fixed by three of its corners
// (lines stay lines, parallels stay parallel) and the homography fixed by its four corners (lines stay lines,
// parallels meet); straightness is measured by bend(): 0 for both, > 0 for an FFD once a control point moves
// off the affine image of the grid.
//
// JSON of ffd_figure (numbers are doubles, no -0, no NaN or infinity ever written):
//   {"nu": nu, "nv": nv, "degree": [nu - 1, nv - 1], "box": {"lo": [x, y], "hi": [x, y]},
//    "control": [[x, y] x nu nv] (index j nu + i: i along x, j along y), "rest": [[x, y] x nu nv] (undisturbed),
//    "shape": {"grid": [polyline], "outline": [polyline]}   (the straight lines of the shape, sampled; polyline = [[x, y]...])
//    "ffd":        {"grid", "outline", "bend": b, "bend_line": {"kind": "grid" | "outline", "index": k}},
//    "affine":     {"ok": true, "matrix": 2 rows of 3, "grid", "outline", "bend": b} | {"ok": false, "note": "..."},
//    "projective": {"ok": true, "matrix": 3 rows of 3, "grid", "outline", "bend": b} | {"ok": false, "note": "..."}}
// or an error {"error", "code", "column": -1, "field": "nu" | "nv" | "control" | "input", "index": k}.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "../result.hpp"
#include "../transform2d.hpp"

namespace tl::ffd {

// ---- Limits (hostile inputs) ------------------------------------------------------------------------
constexpr int kMinControl = 2;          // control points per side: 2..5 (degree 1..4)
constexpr int kMaxControl = 5;
constexpr double kMaxAbs = 100;         // |control point coordinates| at most this
constexpr int kGridSamples = 41;        // points per sampled grid line
constexpr int kOutlineSamples = 17;     // points per sampled outline edge

// ---- 1. Bernstein polynomials -------------------------------------------------------------------------
double binomial(int n, int k);                 // C(n, k); 0 outside 0 <= k <= n
double bernstein(int n, int i, double t);      // C(n, i) t^i (1 - t)^(n - i)

// ---- 2. The lattice ---------------------------------------------------------------------------------------
struct Lattice {
    int nu = 3, nv = 3;                 // control points along x and along y
    Vec2 lo{0, 0}, hi{4, 4};            // the box the lattice spans
    std::vector<Vec2> points;           // nu * nv, index j * nu + i
    Vec2 at(int i, int j) const { return points[static_cast<std::size_t>(j * nu + i)]; }
};
// The undisturbed lattice: P_ij = lo + (i / (nu - 1), j / (nv - 1)) * (hi - lo). Precondition: sizes in range, lo < hi.
Lattice undisturbed(int nu, int nv, Vec2 lo = {0, 0}, Vec2 hi = {4, 4});
Vec2 lattice_coords(const Lattice& l, Vec2 p);              // (s, t) = (p - lo) / (hi - lo)
double weight(const Lattice& l, int i, int j, Vec2 p);      // B_i(s) B_j(t): how much P_ij pulls p
Vec2 deform(const Lattice& l, Vec2 p);                      // FFD(p)

// ---- 3. The shape and straightness -----------------------------------------------------------------------
using Polyline = std::vector<Vec2>;
struct Shape { std::vector<Polyline> grid, outline; };
// A house (walls, roof, an off-centre door, a window: asymmetric) with a 9 x 9 grid of lines over the box [0, 4]^2,
// every line a straight segment sampled at kGridSamples / kOutlineSamples points.
const Shape& house_shape();
// The largest distance of a point of `line` from the straight line (chord) through its two ends; 0 for a straight
// polyline. When the ends coincide: the largest distance from that point.
double bend(const Polyline& line);

// ---- 4. The comparison cases -------------------------------------------------------------------------------
// The affine map taking the box corners lo, (hi.x, lo.y), (lo.x, hi.y) to P_00, P_(nu-1)0, P_0(nv-1)
// (Errc::Degenerate when the three are collinear).
Result<Mat3> corner_affine(const Lattice& l);
// The homography taking the box's four corners to the four corner control points (Errc::Degenerate when three
// of those are collinear).
Result<Mat3> corner_projective(const Lattice& l);

// ---- 5. The figure --------------------------------------------------------------------------------------------
// {"nu", "nv", "control": [[x, y] ...] (optional: the undisturbed lattice when missing)} -> the JSON above.
nlohmann::json ffd_figure(const nlohmann::json& input);

}  // namespace tl::ffd
