// ifs_view.hpp — what a picture of an IFS is drawn from, shared by `transformlab render` and the page
// (IfsLab2D's adaptive view and its PNG export): the start shape, the adaptive piece-size search, and
// one histogram of a chosen algorithm (chaos game, level k, adaptive) in a given or framed view.
// Tone mapping (tonemap.hpp) and writing the pixels stay with the caller.
//
// Section index
//   1. Start shapes by name
//   2. The adaptive piece-size search
//   3. One histogram of an IFS: algorithm, view framing
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "chaos.hpp"
#include "hutchinson.hpp"
#include "ifs.hpp"
#include "result.hpp"

namespace tl {

// ---- 1. Start shapes by name ------------------------------------------------------------------------
enum class StartShape { Box, Square, Triangle };         // the attractor's bounding box, unit square, triangle
Result<StartShape> parse_start_shape(const std::string& name);  // "box", "square", "triangle"
// The 2D start polygon; Box is `box` grown by 1e-3 where it is flat (a segment attractor).
Polygon start_polygon(StartShape shape, Bounds2 box);

// ---- 2. The adaptive piece-size search ------------------------------------------------------------------
struct AdaptiveFit {
    AdaptiveStats stats;                                 // pieces and levels drawn
    double pixels = 0;                                   // the largest piece size used, in h's pixels
};
// The adaptive pieces of `start` drawn into h, each at most `pixels` of h's pixels across; while that
// needs more than `cap` pieces (Errc::Budget) and twice the size is at most `max_pixels`, the size
// doubles (found by counting, before anything is drawn). max_pixels <= pixels: the size is fixed.
// Errors: rasterize_adaptive's (the cap error when even the largest size does not fit).
Result<AdaptiveFit> rasterize_adaptive_fit(const Ifs& ifs, const Polygon& start, Histogram& h, double pixels,
                                           double max_pixels, size_t cap = kDefaultPieceCap);

// ---- 3. One histogram of an IFS ---------------------------------------------------------------------------
enum class ImageAlgorithm { Chaos, Level, Adaptive };
struct ImageRequest {
    int width = 512, height = 512;                       // histogram pixels, 1..16384
    std::optional<Bounds2> view;                         // none: frame what is drawn (margin 0.04)
    ImageAlgorithm algorithm = ImageAlgorithm::Chaos;
    uint64_t points = 0;                                 // Chaos: points; 0 = 40 per pixel, at least 1e6
    uint64_t seed = 1;                                   // Chaos walkers and the attractor-bounds estimate
    int burn_in = 20, walkers = 8;                       // Chaos
    glm::dmat4 projection{1.0};                          // 3D IFS: histogram (x, y) = (P·p).xy
    int level = 0;                                       // Level: k
    StartShape start = StartShape::Box;                  // Level and Adaptive (3D Level: Square = unit cube, else the box)
    double piece_pixels = 1, max_piece_pixels = 1;       // Adaptive: rasterize_adaptive_fit's sizes
    size_t cap = kDefaultPieceCap;                       // Level and Adaptive piece cap
    int max_planes = 64;                                 // per-map planes (more maps fold into the last)
    uint64_t bounds_points = 400000;                     // points of the attractor-bounds estimate (Adaptive, Chaos)
};
struct IfsImage {
    Histogram hist;                                      // counts (+ planes), hist.view = the view drawn
    AdaptiveFit adaptive;                                // Adaptive: what was drawn
    size_t pieces = 0;                                   // Level: pieces drawn
};
// Errors: sizes out of range, validate()'s (with its code), Adaptive for a 3D IFS, and the algorithm's
// (engine, caps, bounds).
Result<IfsImage> render_ifs_histogram(const Ifs& ifs, const ImageRequest& request);

}  // namespace tl
