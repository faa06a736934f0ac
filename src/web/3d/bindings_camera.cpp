// bindings_camera.cpp — embind bindings of #fig=camera's numbers in the 3D module transformlab3d. Marshal only:
// each takes the figure's state as JSON text and returns the JSON text the core builds
// (src/core/viewing/camera_figure.hpp), tested natively.
//   figCamera(stateJson)                  -> camera_figure JSON (matrices, view volume, scene, morph, depth)
//   figCameraPick(stateJson, px, py, w, h) -> camera_pick JSON (the ray of a canvas pixel and what it hits)
#include <emscripten/bind.h>

#include <string>

#include "viewing/camera_figure.hpp"

namespace {
nlohmann::json parse(const std::string& s) { return nlohmann::json::parse(s, nullptr, false); }   // a bad text: discarded -> refused
std::string camera_json(const std::string& state) { return tl::viewing::camera_figure(parse(state)).dump(); }
std::string camera_pick_json(const std::string& state, double px, double py, double w, double h) {
    return tl::viewing::camera_pick(parse(state), px, py, w, h).dump();
}
}  // namespace

EMSCRIPTEN_BINDINGS(tl_camera) {
    emscripten::function("figCamera", &camera_json);
    emscripten::function("figCameraPick", &camera_pick_json);
}
