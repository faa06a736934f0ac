// bindings_view.cpp — embind bindings of the viewing figures' numbers (#fig=projection) in the 3D module
// transformlab3d (the 2D module never links the viewing core). Marshal only: each returns the JSON text the
// core builds (src/core/viewing/projection_figure.hpp), tested natively.
//   figProjection(d, infinite, pointIndex) -> projection_figure JSON (d ignored when infinite)
//   figDepth(near, far, a, b)               -> depth_figure JSON
#include <emscripten/bind.h>

#include <string>

#include "viewing/projection_figure.hpp"

namespace {
std::string projection_json(double d, bool infinite, int point) { return tl::viewing::projection_figure(d, infinite, point).dump(); }
std::string depth_json(double n, double f, double a, double b) { return tl::viewing::depth_figure(n, f, a, b).dump(); }
}  // namespace

EMSCRIPTEN_BINDINGS(tl_view) {
    emscripten::function("figProjection", &projection_json);
    emscripten::function("figDepth", &depth_json);
}
