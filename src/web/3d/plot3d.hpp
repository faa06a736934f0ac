// plot3d.hpp — the WebGL2 3D renderer of the rotation figures (bound to JS as the embind class Plot3D in
// plot3d.cpp; the figures use it through web/js/plot3d.js).
//
// A Plot3D owns one WebGL2 context (depth buffer, MSAA when the browser gives it) on one canvas. JS fills
// a scene and calls render(). The world is right-handed with +y up on the screen (the orbit camera of
// src/core/camera3d.hpp: yaw about +y, 0 = looking from +z; pitch up to ±89°). Meshes are lit by one
// light fixed to the camera (Lambert, both sides); lines and points have widths in CSS pixels (drawn as
// screen-space quads: WebGL2's lineWidth is 1). Text labels are HTML over the canvas, placed with
// project(). After a WebGL context loss the GL objects are made again and the kept scene is redrawn
// (gl_util.hpp ContextWatch), as Plot2D does.
//
// JS API (angles in degrees; a model matrix is an array of 16 numbers, the 4 rows of the 4x4 as the core
// prints them, p' = M p; colours r, g, b, a in [0, 1]; widths and sizes in CSS px)
//   const p = new core.Plot3D('#canvas-id');  p.ok(), p.error(), p.contextLost(), p.msaaSamples()
//   p.setView(yaw, pitch, distance, fovy, ortho)   orbit camera around the target; pitch clamped to ±89,
//                                  distance to [0.05, 1000], fovy to [5, 120]; ortho: an orthographic view
//                                  showing at the target what the perspective one shows there
//   p.setTarget(x, y, z)           the point the camera orbits and looks at
//                                  (setView and setTarget go back to the orbit camera after setMatrices)
//   p.setMatrices(view16, proj16) -> bool   draw with these world -> eye and eye -> clip matrices (4 rows
//                                  each, as the core prints them) instead of the orbit camera, until setView,
//                                  setTarget or useOrbit; GL clips to the given view volume (a figure's camera
//                                  view). The picture is stretched to the canvas: give the canvas P's aspect.
//                                  false (and nothing changed) for matrices that are not 16 finite numbers
//   p.useOrbit()                   back to the orbit camera
//   p.view() -> {yaw, pitch, distance, fovy, ortho, target: [x, y, z]}
//   p.cameraAxes() -> {eye: [..], right: [..], up: [..], back: [..]}   world coordinates, unit axes
//   p.setBackground(r, g, b)
//   p.clear()                      empty the scene
//   p.addMesh(kind, model16, r, g, b, a, lit) -> bool     a built-in mesh (meshes3d.hpp): 'box', 'sphere',
//                                  'cylinder', 'cone', 'arrow', 'torus', 'plane', 'letterF'; lit = false:
//                                  flat colour; a < 1: drawn after the opaque ones, no depth writes
//   p.addLines(xyz, r, g, b, a, widthPx) -> bool          a polyline through [x0, y0, z0, x1, …]
//                                  (xyz: an array or a typed array; a Float64Array is read in one copy: faster
//                                  for long lists)
//   p.addSegments(xyz, r, g, b, a, widthPx) -> bool       separate segments: points pairwise
//   p.addArrow(x0, y0, z0, x1, y1, z1, widthPx, r, g, b, a) -> bool   a line with a cone head at the end
//   p.addPoint(x, y, z, sizePx, r, g, b, a) -> bool        a disc of diameter sizePx
//   p.addRing(model16, radius, widthPx, r, g, b, a) -> bool  the circle of `radius` in the model's xy
//                                  plane (its normal the model's z axis), as a wide line
//   p.render() -> bool             draw now (call again after a resize: the buffer follows the CSS size)
//   p.project(x, y, z) -> [px, py, depth]   CSS px from the canvas' top-left; depth in [0, 1] in the view
//                                  volume (smaller is nearer), -1 when the point is behind the eye
//   p.unproject(px, py) -> {origin: [x, y, z], direction: [x, y, z]}   the world ray through the pixel
//                                  (direction unit length, away from the eye)
//   p.destroy()                    release the GL context (also done by delete())
// Every add* returns false and adds nothing on bad input (an unknown kind, a matrix that is not 16 finite
// numbers, non-finite coordinates, a negative width) or when the scene is full (kMaxItems, kMaxLinePoints).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <emscripten/val.h>

#include "camera3d.hpp"
#include "gl_util.hpp"
#include "meshes3d.hpp"

namespace tl::web {

// Limits of one Plot3D scene (what the figures draw is far below them).
inline constexpr int kPlot3dMaxItems = 10000;         // meshes + lines + points + rings: add* returns false beyond
inline constexpr int kPlot3dMaxLinePoints = 200000;   // points of all lines, rings and arrows together: add* returns false beyond
inline constexpr double kPlot3dMaxWidthPx = 64;       // widths and point sizes are clamped to this
inline constexpr double kPlot3dMaxAbs = 1e6;          // coordinates and matrix entries beyond: refused as not finite

class Plot3D {
public:
    explicit Plot3D(std::string selector);
    ~Plot3D();
    Plot3D(const Plot3D&) = delete;
    Plot3D& operator=(const Plot3D&) = delete;

    bool ok() const { return ctx_.ok() && mesh_prog_ != 0 && line_prog_ != 0; }
    bool contextLost() const { return watch_.lost(); }
    std::string error() const { return error_; }
    int msaaSamples() const { return samples_; }
    void destroy();

    void setView(double yaw, double pitch, double distance, double fovy, bool ortho);
    void setTarget(double x, double y, double z);
    bool setMatrices(emscripten::val view, emscripten::val proj);
    void useOrbit() { fixed_ = false; }
    emscripten::val view() const;
    emscripten::val cameraAxes() const;
    void setBackground(double r, double g, double b);
    void clear();
    bool addMesh(const std::string& kind, emscripten::val model, double r, double g, double b, double a, bool lit);
    bool addLines(emscripten::val xyz, double r, double g, double b, double a, double width);
    bool addSegments(emscripten::val xyz, double r, double g, double b, double a, double width);
    bool addArrow(double x0, double y0, double z0, double x1, double y1, double z1, double width, double r, double g,
                  double b, double a);
    bool addPoint(double x, double y, double z, double size, double r, double g, double b, double a);
    bool addRing(emscripten::val model, double radius, double width, double r, double g, double b, double a);
    bool render();
    emscripten::val project(double x, double y, double z) const;
    emscripten::val unproject(double px, double py) const;

private:
    using Rgba = std::array<float, 4>;
    struct MeshItem { int range = 0; std::array<float, 16> model{}; Rgba color{}; bool lit = true; };
    // Lines: segments (a, b) with a colour and a half width in CSS px; points have a = b.
    struct Seg { std::array<float, 3> a, b; Rgba color; float half; bool point; };

    void init_gl();   // programs, buffers and the built-in meshes in the current context (again after a loss)
    bool room(int items, int points) const;
    void push_polyline(const std::vector<double>& p, bool pairs, const Rgba& c, double width);
    void update_matrices();
    Mat4 view_m_{1.0}, proj_m_{1.0};
    bool fixed_ = false, fixed_ortho_ = false;   // setMatrices: the given matrices instead of the orbit camera
    Mat4 fixed_view_{1.0}, fixed_proj_{1.0};

    GlContext ctx_;
    ContextWatch watch_;
    std::string error_;
    GLuint mesh_prog_ = 0, line_prog_ = 0, mesh_vao_ = 0, mesh_vbo_ = 0, line_vao_ = 0, line_vbo_ = 0;
    GLint um_model_ = -1, um_view_ = -1, um_proj_ = -1, um_normal_ = -1, um_color_ = -1, um_lit_ = -1, um_ortho_ = -1;
    GLint ul_vp_ = -1, ul_size_ = -1, ul_bias_ = -1;
    int samples_ = 0;
    std::vector<MeshRange> ranges_;
    std::vector<MeshItem> meshes_;
    std::vector<Seg> segs_;
    std::vector<float> line_verts_;
    int items_ = 0, line_points_ = 0;
    OrbitCamera cam_;
    bool ortho_ = false;
    std::array<float, 3> background_{1, 1, 1};
    int width_ = 1, height_ = 1;
    double dpr_ = 1;
};

}  // namespace tl::web
