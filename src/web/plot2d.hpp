// plot2d.hpp — the WebGL2 2D plot renderer of the Compose / Invert / Classify figures (bound to JS as
// the embind class Plot2D in plot2d.cpp).
//
// A Plot2D owns one WebGL2 context on one canvas. JS fills a scene (grids and shapes given in world
// coordinates WITH the 3x3 matrix that maps them, points and arrows in world coordinates), then calls
// render(). render() sizes the drawing buffer to CSS size × devicePixelRatio, maps everything through
// its matrix in homogeneous coordinates, clips in homogeneous clip space (so a projective map never
// draws through infinity: pieces on both sides of w = 0 are drawn, the line at infinity is not), and
// turns lines into pixel-exact antialiased quads. Text labels are HTML overlays placed by JS with
// worldToScreen().
//
// JS API (matrices are arrays of 9 numbers rows first; colours '#rrggbb' or '#rrggbbaa'; widths in CSS px)
//   const p = new core.Plot2D('#canvas-id');  p.ok(), p.error()
//   p.setView(xmin, xmax, ymin, ymax)        requested window; the actual one keeps x and y scales equal
//   p.setBackground('#ffffff')
//   p.clear()                                 empty the scene
//   p.addGrid(M, extent, step, color, width)  lines x = k·step and y = k·step over [-extent, extent]², mapped by M
//   p.addAxes(color, width)                   the (undeformed) x and y axes with unit ticks and arrow heads
//   p.addPolygon(M, [x0,y0,x1,y1,…], fill, stroke, width, dashed)   convex polygon mapped by M
//                                             (fill '' = none, stroke '' = none)
//   p.addPolyline(M, [x0,y0,…], color, width, dashed, closed)       mapped by M
//   p.addPoint(x, y, color, radius)           a disc in world coordinates (JS maps points itself)
//   p.addRing(x, y, color, radius, width)     a circle outline in world coordinates
//   p.addArrow(x0, y0, x1, y1, color, width)  a straight arrow in world coordinates
//   p.render() -> bool                        draw now (call again after a resize)
//   p.worldToScreen(x, y) -> {x, y}           CSS pixels from the canvas' top-left (after the last render)
//   p.screenToWorld(px, py) -> {x, y}
//   p.viewBounds() -> {xmin, xmax, ymin, ymax, width, height, pixelRatio}   actual window, buffer size
//   p.destroy()                               release the GL context (also done by delete())
#pragma once
#include <array>
#include <string>
#include <vector>

#include <emscripten/val.h>

#include "gl_util.hpp"
#include "transform2d.hpp"

namespace tl::web {

class Plot2D {
public:
    explicit Plot2D(std::string selector);
    ~Plot2D();
    Plot2D(const Plot2D&) = delete;
    Plot2D& operator=(const Plot2D&) = delete;

    bool ok() const { return ctx_.ok() && program_ != 0; }
    bool contextLost() const { return watch_.lost(); }
    std::string error() const { return error_; }
    void destroy();

    void setView(double xmin, double xmax, double ymin, double ymax);
    void setBackground(const std::string& color);
    void clear();
    void addGrid(emscripten::val m, double extent, double step, const std::string& color, double width);
    void addAxes(const std::string& color, double width);
    void addPolygon(emscripten::val m, emscripten::val points, const std::string& fill, const std::string& stroke,
                    double width, bool dashed);
    void addPolyline(emscripten::val m, emscripten::val points, const std::string& color, double width, bool dashed,
                     bool closed);
    void addPoint(double x, double y, const std::string& color, double radius);
    void addRing(double x, double y, const std::string& color, double radius, double width);
    void addArrow(double x0, double y0, double x1, double y1, const std::string& color, double width);
    bool render();

    emscripten::val worldToScreen(double x, double y) const;
    emscripten::val screenToWorld(double px, double py) const;
    emscripten::val viewBounds() const;

private:
    using Rgba = std::array<float, 4>;
    // One scene item; geometry is built at render time because line widths are in pixels.
    struct Item {
        enum Type { Grid, Axes, Polygon, Polyline, Point, Ring, Arrow } type;
        Mat3 m{1.0};
        std::vector<Vec2> pts;
        double extent = 0, step = 1, width = 1, radius = 3;
        Rgba fill{0, 0, 0, 0}, stroke{0, 0, 0, 1};
        bool has_fill = false, has_stroke = true, dashed = false, closed = false;
    };
    struct H { double x, y, w; };   // homogeneous point in drawing-buffer pixel space

    void init_gl();        // program, VAO, VBO in the current context (again after a context loss)
    void fit_view();
    H to_pixel_h(const Mat3& m, Vec2 p) const;              // world point mapped by m -> pixel homogeneous
    void segment_h(H a, H b, double half, const Rgba& c, bool dashed, bool joints);
    void line_px(Vec2 a, Vec2 b, double half, const Rgba& c, bool dashed, double along0 = 0);
    void disc_px(Vec2 c, double r, const Rgba& col);
    void ring_px(Vec2 c, double r, double half, const Rgba& col);
    void fill_polygon_h(const std::vector<H>& poly, const Rgba& c);
    void triangle_px(Vec2 a, Vec2 b, Vec2 c, const Rgba& col);
    void vertex(Vec2 p, const Rgba& c, float lx, float ly, float kind, float param);
    void build(const Item& it);

    GlContext ctx_;
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
    GLint u_size_ = -1, u_dash_ = -1;
    std::string error_;
    ContextWatch watch_;
    std::vector<Item> items_;
    std::vector<float> verts_;
    Rgba background_{1, 1, 1, 1};
    double req_[4] = {-1, 5, -1, 5};                         // requested xmin, xmax, ymin, ymax
    double xmin_ = -1, xmax_ = 5, ymin_ = -1, ymax_ = 5;     // actual, after fitting the aspect
    double scale_ = 1;                                       // buffer pixels per world unit
    int width_ = 1, height_ = 1;                             // drawing buffer
    double dpr_ = 1;
};

// Parse '#rgb', '#rrggbb' or '#rrggbbaa' (no exceptions); false on anything else.
bool parse_color(const std::string& s, std::array<float, 4>& out);

}  // namespace tl::web
