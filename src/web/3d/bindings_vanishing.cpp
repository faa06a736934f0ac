// bindings_vanishing.cpp — embind binding of the #fig=vanishing numbers in the 3D module transformlab3d.
// Marshal only: returns the JSON text the core builds (src/core/viewing/vanishing_figure.hpp), tested natively.
//   figVanishing(yawDeg, pitchDeg) -> vanishing_figure JSON (or an error naming "yaw" or "pitch")
#include <emscripten/bind.h>

#include <string>

#include "viewing/vanishing_figure.hpp"

namespace {
std::string vanishing_json(double yaw, double pitch) { return tl::viewing::vanishing_figure(yaw, pitch).dump(); }
}  // namespace

EMSCRIPTEN_BINDINGS(tl_vanishing) {
    emscripten::function("figVanishing", &vanishing_json);
}
