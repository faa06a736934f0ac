// raster.hpp — a small software rasterizer: convex hulls, convex polygon fill into an RGB canvas with a
// depth buffer, and the depth-buffered, lit picture of a 3D IFS that `transformlab render` writes
// (the page draws 3D with WebGL instead).
//
// Section index
//   1. Convex hull
//   2. RgbCanvas and convex fill
//   3. 3D IFS, shaded (chaos-game points with a depth buffer, or the level-k boxes, painter's algorithm)
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "hutchinson.hpp"
#include "ifs.hpp"
#include "result.hpp"
#include "tonemap.hpp"

namespace tl {

// ---- 1. Convex hull ----------------------------------------------------------------------------------
// Monotone chain, counter-clockwise, collinear points dropped; fewer than 3 points come back sorted.
Polygon convex_hull(std::vector<Vec2> points);

// ---- 2. RgbCanvas and convex fill --------------------------------------------------------------------
// w×h RGB pixels (row 0 at the top = view.ymax), a depth per pixel (larger = nearer) and the map per pixel.
struct RgbCanvas {
    int w = 0, h = 0;
    Bounds2 view;                                        // world window the pixels cover
    std::vector<float> depth;                            // -inf where nothing was drawn
    std::vector<uint8_t> rgb;                            // 3 bytes per pixel, black at first
    std::vector<int> map;                                // -1 where nothing was drawn
    RgbCanvas(int width, int height, const Bounds2& v);
    double px(double x) const { return (x - view.xmin) / view.width() * w; }   // world x -> pixel column
    double py(double y) const { return (view.ymax - y) / view.height() * h; }  // world y -> pixel row (down)
};
// Fills a convex polygon given in pixel coordinates with one colour (pixel-centre rule: a pixel is
// filled when its centre is inside; huge or off-canvas coordinates are clipped, never overflow).
void fill_convex(RgbCanvas& c, const std::vector<Vec2>& pixel_polygon, const Rgb8& colour);

// ---- 3. 3D IFS, shaded -----------------------------------------------------------------------------------
struct ShadedOptions {
    int size = 512;                                      // width = height in pixels, 1..16384
    uint64_t points = 0;                                 // chaos-game points; 0 = 40 per pixel, at least 1e6
    uint64_t seed = 1;
    int burn_in = 20, walkers = 8;
    int level = -1;                                      // >= 0: the level-k boxes instead of points
    glm::dmat4 projection{1.0};                          // world -> view (oblique_projection(yaw, pitch))
    std::optional<Bounds2> view;                         // none: frame the projected attractor (margin 0.04)
};
struct ShadedImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;                           // width·height·4, rows top first, alpha 255
    Bounds2 view;                                        // the view window drawn
    size_t covered = 0;                                  // pixels that are not background
};
// Chaos-game points kept by a depth buffer (the nearest per pixel), lit from the upper left with
// normals from the depth buffer's slopes and fogged by depth, coloured by map; or (level >= 0) the
// level-k images of the attractor's bounding box drawn back to front with flat-shaded faces.
// Errors: a size outside 1..16384, validate()'s (with its code), the IFS's (piece cap, bounds).
Result<ShadedImage> render3d_shaded(const Ifs& ifs, const ShadedOptions& options);

}  // namespace tl
