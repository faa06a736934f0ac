// bindings_fig3d.cpp — embind bindings of the 3D figures' numbers (#fig=rodrigues, #fig=slerp, #fig=hierarchy)
// in the 3D module transformlab3d. Marshal only: each returns the JSON text the core builds
// (src/core/figures3d.hpp, src/core/hierarchy_figure.hpp), tested natively.
//   fig3dRodrigues(kx, ky, kz, alpha, vx, vy, vz)  -> rodrigues_figure JSON
//   fig3dSlerp(requestJson)                        -> slerp_figure JSON
//   fig3dHierarchy(program, poseJson, baseJson)    -> hierarchy_figure JSON (baseJson "": the hierarchy)
//   fig3dHierarchyPresets()                        -> hierarchy_presets JSON
#include <emscripten/bind.h>

#include <string>

#include "figures3d.hpp"
#include "hierarchy_figure.hpp"

namespace {
std::string rodrigues_json(double kx, double ky, double kz, double alpha, double vx, double vy, double vz) {
    return tl::rodrigues_figure(tl::Vec3(kx, ky, kz), alpha, tl::Vec3(vx, vy, vz)).dump();
}
std::string slerp_json(const std::string& request) { return tl::slerp_figure(request).dump(); }
std::string hierarchy_json(const std::string& program, const std::string& pose, const std::string& base) {
    return tl::hierarchy_figure(program, pose, base).dump();
}
std::string presets_json() { return tl::hierarchy_presets().dump(); }
}  // namespace

EMSCRIPTEN_BINDINGS(tl_fig3d) {
    emscripten::function("fig3dRodrigues", &rodrigues_json);
    emscripten::function("fig3dSlerp", &slerp_json);
    emscripten::function("fig3dHierarchy", &hierarchy_json);
    emscripten::function("fig3dHierarchyPresets", &presets_json);
}
