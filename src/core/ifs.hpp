// ifs.hpp — the IFS model: N affine maps (2D or 3D) with probabilities, probability modes,
// validation, contraction factors and the similarity dimension.
//
// Section index
//   1. Maps (one type for 2D and 3D) and conversions to GLM matrices
//   2. The IFS and its probability modes
//   3. Validation and contractivity
//   4. Similarity dimension
//   5. Bounds (2D view window, 3D box) shared by chaos.hpp / hutchinson.hpp
//
// Conventions (Fractint's): a 2D row "a b c d e f p" is x' = a·x + b·y + e, y' = c·x + d·y + f.
// A 3D row "a b c d e f g h i j k l p" has linear-part rows (a b c), (d e f), (g h i) and
// translation (j k l). Both are stored in IfsMap as a row-major 3x3 linear part `m` and a
// translation `t`; a 2D map uses only m[0], m[1], m[3], m[4] (the rest stays identity/zero).
// Everything here is double precision; chaos.hpp converts to float for its hot loop.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ifs_limits.hpp"
#include "result.hpp"
#include "transform2d.hpp"

namespace tl {

// ---- 1. Maps -------------------------------------------------------------------------------------
struct IfsMap {
    std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};  // linear part, row-major (row i = m[3i..3i+2])
    std::array<double, 3> t{0, 0, 0};                   // translation
    double p = 1;                                       // probability / weight as given (not normalized)

    static IfsMap from_2d(double a, double b, double c, double d, double e, double f, double p = 1);  // Fractint 2D row
    static IfsMap from_3d(const std::array<double, 12>& abcdefghijkl, double p = 1);                // Fractint 3D row
    double a() const { return m[0]; }  // x' = a x + b y + e
    double b() const { return m[1]; }
    double c() const { return m[3]; }  // y' = c x + d y + f
    double d() const { return m[4]; }
    double e() const { return t[0]; }
    double f() const { return t[1]; }
    Vec2 apply(Vec2 q) const;                                      // 2D image (ignores z terms)
    glm::dvec3 apply(const glm::dvec3& q) const;                   // 3D image
};

Mat3 to_mat3(const IfsMap& map);                         // 2D homogeneous [a b e; c d f; 0 0 1]
IfsMap map_from_mat3(const Mat3& m, double p = 1);       // inverse of to_mat3 (ignores a projective row)
glm::dmat4 to_mat4(const IfsMap& map);                   // 3D homogeneous (GLM column-major), 2D maps as z-identity
glm::mat4 to_mat4f(const IfsMap& map);                   // same in float (GL uniforms)
IfsMap map_from_mat4(const glm::dmat4& m, double p = 1); // inverse of to_mat4
IfsMap compose(const IfsMap& first, const IfsMap& then); // "first `first`, then `then`" (then ∘ first), p = product

// ---- 2. The IFS and its probability modes --------------------------------------------------------
// What a non-blocking warning is about, for code that must tell warnings apart (never by their text).
enum class WarnCode {
    NegativeProbability,   // a given p < 0, treated as 0
    ZeroProbabilitySum,    // every given p <= 0 (read anyway; validate() reports the error)
    DuplicateEntry,        // a second entry of the same name in one file
    NonContractive,        // a map with contraction factor >= 1
};
struct Warning {
    WarnCode code;
    std::string message;                                 // for people: "map 1: negative probability -0.14 treated as 0"
};

enum class ProbMode {
    Given,  // the p column, normalized to sum 1
    Equal,  // 1/N each
    Det     // proportional to |det| of the linear part, det 0 floored at 0.01 (IFS Construction Kit)
};
std::string prob_mode_name(ProbMode m);                  // "given", "equal", "det"
Result<ProbMode> parse_prob_mode(const std::string& s);  // inverse of prob_mode_name (also "|det|", "area")

constexpr double kDetFloor = 0.01;                       // |det| weight floor of ProbMode::Det

struct Ifs {
    std::string name;                                    // entry name ("fern")
    int dim = 2;                                         // 2 or 3
    std::vector<IfsMap> maps;
    ProbMode mode = ProbMode::Given;
    std::vector<Warning> warnings;                       // from reading, e.g. NegativeProbability "map 1: negative probability -0.14 treated as 0"
};

double linear_det(const IfsMap& map, int dim);           // det of the 2x2 (dim 2) or 3x3 (dim 3) linear part
// Normalized probabilities under ifs.mode (sum 1). Error when there are no maps, a weight is not
// finite, or (Given) the weights sum to 0: "probabilities sum to 0: give at least one map p > 0".
// Negative given weights count as 0 (the reader already warned).
Result<std::vector<double>> probabilities(const Ifs& ifs);
std::vector<double> raw_weights(const Ifs& ifs);         // unnormalized weights under ifs.mode (negatives as 0)

// ---- 3. Validation and contractivity -------------------------------------------------------------
double contraction_factor(const IfsMap& map, int dim);   // largest singular value of the linear part
std::vector<double> contraction_factors(const Ifs& ifs); // one per map

struct NonContractive { int index; double factor; };     // 0-based map index and its factor (>= 1)

// Does the chaos game stay bounded? Its growth rate λ is the mean log stretch per step of the random
// product of the linear parts (the top Lyapunov exponent): λ < 0 means the points settle on a bounded
// picture (for every start point), λ > 0 that they run away with probability 1 — a map that stretches
// can still be part of a picture when the others contract enough on average (Barnsley–Elton).
// bound = Σ pᵢ log rᵢ (rᵢ the contraction factor, maps with pᵢ > 0) is an upper bound of λ:
//   bound < 0                    -> contracts on average; rate = bound, no steps
//   every used map a similarity  -> λ = bound exactly; rate = bound
//   otherwise                    -> rate = min(bound, an estimate from kGrowthSteps seeded steps)
struct Growth {
    double bound = 0;                                    // Σ p log r over the maps with p > 0
    double rate = 0;                                     // λ as decided (see above); -inf: a map collapses the plane
    double spread = 0;                                   // estimate only: 3 standard errors of rate (else 0)
    int steps = 0;                                       // work: steps of the estimate (0 when none was needed)
    int worst = -1;                                      // 0-based map with p > 0 that stretches most
    double worst_factor = 0, worst_p = 0;                // its contraction factor and normalized probability
    bool estimated() const { return steps > 0; }
    bool runs_away() const { return rate - spread > kGrowthTolerance; }   // what validate() refuses
};
// Errors: no maps, a number that is not finite, probabilities that do not normalize (probabilities()).
Result<Growth> growth(const Ifs& ifs);

struct Validation {
    std::vector<std::string> errors;                     // blocking: "map 2: number 5 (e) is not finite"
    Errc code = Errc::Invalid;                           // the first error's code (Invalid when ok())
    std::vector<Warning> warnings;                       // non-blocking: NonContractive "map 3 does not contract: factor 1.000 (>= 1)"
    std::vector<NonContractive> non_contractive;         // maps with factor >= 1 (rendering stays bounded anyway)
    bool ok() const { return errors.empty(); }           // renderable
    std::string message() const;                         // errors then warnings, one per line
    Error error() const;                                 // the errors joined by "; " with the first one's code
};
// Checks, in order (the limits are ifs_limits.hpp's):
//   dim 2 or 3; at least one map and at most kMaxIfsMaps (Errc::Budget); every number finite (the message
//   names the map, 1-based, and the coefficient letter); every translation within ±kMaxIfsTranslation
//   (Errc::Range); weights >= 0 with a positive sum under the mode; the growth rate (growth()): maps that
//   stretch on average have no bounded attractor (Errc::Degenerate: "the IFS has no bounded attractor: map
//   1 stretches by 1e300 and is chosen with probability 0.5, ..."). Warnings: every map with factor >= 1
//   (NonContractive), saying whether the maps still contract on average.
Validation validate(const Ifs& ifs);

// ---- 4. Similarity dimension -----------------------------------------------------------------------
// Ratio r when the linear part is r times an orthogonal matrix (within tol, relative), else nullopt.
std::optional<double> similarity_ratio(const IfsMap& map, int dim, double tol = 1e-6);
// The s with Σ rᵢ^s = 1 when every map is a similarity with 0 < rᵢ < 1, else nullopt (e.g. the fern).
// (Equals the Hausdorff dimension under the open set condition; overlaps make it an upper bound.)
std::optional<double> similarity_dimension(const Ifs& ifs);

// ---- 5. Bounds -----------------------------------------------------------------------------------
struct Bounds2 {
    double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    double width() const { return xmax - xmin; }
    double height() const { return ymax - ymin; }
    bool valid() const;                                  // finite and xmax > xmin, ymax > ymin
    Bounds2 padded(double fraction) const;               // grown by fraction of the size on every side
    Bounds2 with_aspect(double width_over_height) const; // grown (never shrunk) about the centre to that aspect
};
Result<Bounds2> parse_bounds(const std::string& s);     // "xmin,xmax,ymin,ymax"
struct Bounds3 {
    glm::dvec3 lo{0.0}, hi{1.0};
    bool valid() const;                                  // finite and hi >= lo on every axis
};

}  // namespace tl
