// hutchinson.hpp — the deterministic algorithm: apply the Hutchinson operator W(S) = ∪ fᵢ(S) k times
// to a start shape; level k has m^k pieces (m maps), capped with a clear message. The adaptive
// variant subdivides each piece only until it is small enough (e.g. one pixel across), so a slowly
// contracting map (the fern's frond, 0.85) gets deep pieces and the fast ones stop early.
//
// Section index
//   1. Start shapes
//   2. Composed maps of a level (2D and 3D: one affine map per piece, e.g. for instanced cubes)
//   3. 2D polygons of levels 0..k
//   4. Adaptive pieces: every piece at most a given size across (2D)
//   5. Rasterizing a level (coverage mask / density for the CLI and the tests)
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "chaos.hpp"
#include "ifs.hpp"
#include "result.hpp"

namespace tl {

constexpr size_t kDefaultPieceCap = 2000000;            // default cap on m^k (Menger level 4 = 160,000)

// ---- 1. Start shapes -------------------------------------------------------------------------------
using Polygon = std::vector<Vec2>;                       // closed implicitly (last vertex joins the first)
Polygon unit_square();                                   // (0,0) (1,0) (1,1) (0,1)
Polygon unit_triangle();                                 // (0,0) (1,0) (0.5, sqrt(3)/2)
Polygon rect_polygon(const Bounds2& b);                  // the 4 corners of b

// m^k, or an error when it exceeds cap: "level 12 of a 3-map IFS has 3^12 = 531441 pieces, more than
// the cap of 100000: choose level <= 10" (Errc::Budget). Also an error for k < 0 or an IFS without maps.
Result<size_t> piece_count(size_t maps, int level, size_t cap = kDefaultPieceCap);

// ---- 2. Composed maps -------------------------------------------------------------------------------
struct LevelPiece {
    IfsMap map;                                          // f_{i1} ∘ f_{i2} ∘ … ∘ f_{ik} (identity at level 0)
    int first = -1;                                      // i1: the outermost map (colour by map), -1 at level 0
};
// The m^k pieces of level k (dim 2 or 3). Order: lexicographic in (i1, i2, …, ik).
Result<std::vector<LevelPiece>> level_pieces(const Ifs& ifs, int level, size_t cap = kDefaultPieceCap);

// ---- 3. Polygons -------------------------------------------------------------------------------------
struct Level {
    int level = 0;                                       // k (adaptive: the deepest piece's k)
    std::vector<Polygon> pieces;                         // images of the start shape
    std::vector<int> first;                              // outermost map of each piece (-1 at level 0)
    std::vector<int> depth;                              // adaptive only: k of each piece (empty for a fixed level)
};
// Level k alone: every composed map applied to `start` (2D; 3D IFS use their x, y part).
Result<Level> hutchinson_level(const Ifs& ifs, const Polygon& start, int level, size_t cap = kDefaultPieceCap);
// Levels 0..k, each available separately (the cap applies to the total of all levels).
Result<std::vector<Level>> hutchinson_levels(const Ifs& ifs, const Polygon& start, int k, size_t cap = kDefaultPieceCap);

// ---- 4. Adaptive pieces ---------------------------------------------------------------------------------
// Recurses into f_{i1} ∘ … ∘ f_{ik}(start) while that piece's diameter (the largest distance between
// two of its vertices, exact for the polygon) exceeds max_piece_size, and keeps it once it is at most
// that size: a complete set of words, so with a start shape containing the attractor the pieces still
// cover it, each within max_piece_size of it. Pieces in lexicographic order of (i1, i2, …) like
// level_pieces(); `depth` holds each piece's k. 2D (3D IFS use their x, y part); det = 0 maps are fine.
// Errors: no maps, a non-finite coefficient, fewer than 2 start vertices, a size that is not a finite
// number > 0 (Errc::Range), more than `cap` pieces needed (Errc::Budget: a larger size may fit), or a piece still too large at level 100,000 (how a map
// that does not contract ends: never a hang, memory = depth): "the adaptive deterministic algorithm
// needs more than 100000 pieces to make every piece at most 0.001 across: choose a larger piece size
// or raise the cap" (plus "; map 2 does not contract (factor 1.2 >= 1), so its pieces need not shrink").
Result<Level> hutchinson_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size,
                                  size_t cap = kDefaultPieceCap);
double polygon_diameter(const Polygon& p);               // largest distance between two vertices (0 when empty, NaN for a NaN vertex)
double pixel_size(const Bounds2& view, int width, int height);  // larger side of one pixel of the view, in its units

// ---- 5. Rasterizing ------------------------------------------------------------------------------------
// Draws every piece into h: the pixels whose centre is inside, plus the pixels its outline passes
// through (so thin and sub-pixel pieces are never lost, like the chaos game's "any point in the
// pixel"). Adds 1 per piece per marked pixel (boundary pixels may get 2) to counts, and to the plane of
// `first` when h.planes > 0. h.plotted counts the pieces drawn.
void rasterize_level(const Level& level, Histogram& h);
// Coverage of level k of the deterministic algorithm started from `start`.
Result<Mask> deterministic_mask(const Ifs& ifs, const Polygon& start, int level, int width, int height,
                                const Bounds2& view, size_t cap = kDefaultPieceCap);
// The adaptive pieces (hutchinson_adaptive) drawn straight into h as they are made, so memory does not
// grow with the piece count (same marking as rasterize_level). Errors as hutchinson_adaptive's.
struct AdaptiveStats {
    size_t pieces = 0;                                   // pieces made (also those outside the view)
    int min_level = 1 << 30, max_level = 0;              // shallowest and deepest piece's k
};
Result<AdaptiveStats> rasterize_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, Histogram& h,
                                         size_t cap = kDefaultPieceCap);
// The same walk without drawing: how many pieces (and levels) a size needs, or the cap error
// (about 5x faster than drawing them; to pick a size before drawing).
Result<AdaptiveStats> count_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size,
                                     size_t cap = kDefaultPieceCap);
// Coverage of the adaptive pieces (max_piece_size in the view's units; pixel_size() is one pixel).
Result<Mask> deterministic_mask_adaptive(const Ifs& ifs, const Polygon& start, double max_piece_size, int width,
                                         int height, const Bounds2& view, size_t cap = kDefaultPieceCap);

}  // namespace tl
