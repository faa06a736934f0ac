// bindings_fig3d.cpp — embind bindings of the 3D figures' numbers (#fig=rodrigues, #fig=slerp, #fig=hierarchy)
// in the 3D module transformlab3d. Marshal only: each returns the JSON text the core builds
// (src/core/figures3d.hpp, src/core/hierarchy.hpp), tested natively.
//   fig3dRodrigues(kx, ky, kz, alpha, vx, vy, vz)  -> rodrigues_figure JSON
//   fig3dSlerp(requestJson)                        -> slerp_figure JSON
#include <emscripten/bind.h>

#include <string>

#include "figures3d.hpp"

namespace {
std::string rodrigues_json(double kx, double ky, double kz, double alpha, double vx, double vy, double vz) {
    return tl::rodrigues_figure(tl::Vec3(kx, ky, kz), alpha, tl::Vec3(vx, vy, vz)).dump();
}
std::string slerp_json(const std::string& request) { return tl::slerp_figure(request).dump(); }
}  // namespace

EMSCRIPTEN_BINDINGS(tl_fig3d) {
    emscripten::function("fig3dRodrigues", &rodrigues_json);
    emscripten::function("fig3dSlerp", &slerp_json);
}
