// solve_degeneracy.hpp — why point pairs do not determine the map solve.hpp's solvers look for, as data
// (kept out of solve.hpp, which every transform2d.hpp user includes: only the solver and the page API need it).
#pragma once
#include <optional>
#include <vector>

#include "solve.hpp"

namespace tl {

// Why a set of points does not determine the map, for code (the figure names and marks the points from it;
// the solver's Errc::Degenerate message is made from the same value): which set, what is wrong, which points.
struct Degeneracy {
    enum class Kind { Coincident, Collinear };
    Kind kind = Kind::Coincident;
    bool image = false;          // false: the source points; true: the images
    std::vector<int> points;     // 1-based: 2 points (coincident) or 3 (collinear)
};
// The first degeneracy solve_affine (3 pairs) or solve_projective (4 pairs) refuses, in the order they check
// (sources: coincident, then collinear triples; for 4 pairs the images the same way), or none. Any other
// count of pairs, or a coordinate that is not finite, gives none (the solvers say Invalid for those).
std::optional<Degeneracy> find_degeneracy(const std::vector<PointPair>& pairs, double tol = kTol);
// "coincident" / "collinear" (the JSON name of the kind).
const char* degeneracy_kind_name(Degeneracy::Kind k);

}  // namespace tl
