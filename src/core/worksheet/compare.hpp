// compare.hpp — comparing a student's numbers with the reference: per cell with a tolerance, up to a
// non-zero factor (projective matrices, homogeneous points), up to a positive factor (directions), and
// reading a grid of cells typed as arithmetic.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "transform2d.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

// Typed text without the white space around it ("  1/2 " -> "1/2").
std::string trimmed(const std::string& s);

// |a - b| <= tol.abs + tol.rel * |b| (false for anything not finite)
bool close(double a, double b, const Tolerance& tol);

struct MatrixMatch {
    bool correct = false;
    std::array<bool, 9> wrong{};     // row-major flags, true = wrong cell
    double scale = 1;                // projective: the factor k with k * given ≈ expected
    int wrong_count = 0;
};
// Cell by cell; projective: the best non-zero k (least squares) first, then cells of k*given.
MatrixMatch compare_matrix(const Mat3& given, const Mat3& expected, const Tolerance& tol, bool projective);

// Homogeneous point up to a non-zero factor (projective) or exactly.
bool same_point(const Vec3& given, const Vec3& expected, const Tolerance& tol, bool projective);
// A direction (w = 0) up to a positive factor: (2, 4, 0) is the direction (1, 2, 0), (-1, -2, 0) is not.
bool same_direction(const Vec3& given, const Vec3& expected, const Tolerance& tol);

// A 3x3 grid of cell strings read with eval_number; errors per cell (row, col, message).
struct CellError { int row = 0, col = 0; std::string message; };
struct ReadCells { bool ok = false; Mat3 m{1.0}; std::vector<CellError> errors; };
ReadCells read_cells(const nlohmann::json& cells);  // cells: 3 arrays of 3 strings or numbers

}  // namespace tl::ws
