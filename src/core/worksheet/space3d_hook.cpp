// space3d_hook.cpp — where the 3D engine's entry points are kept (see space3d.hpp). Only data: this
// file refers to none of the 3D code, so the 2D module links it without the 3D engine.
#include "worksheet/space3d.hpp"

namespace tl::ws {

namespace {
const Engine3d* g_engine3d = nullptr;
}

const Engine3d* engine3d() { return g_engine3d; }
void set_engine3d(const Engine3d* e) { g_engine3d = e; }

const std::vector<std::string>& mistake_ids_3d() {
    static const std::vector<std::string> ids = {
        "left_handed", "wrong_axis_order", "intrinsic_extrinsic",  // matrix steps (and euler, axis_angle)
        "xyzw_order", "not_normalized", "conjugate", "slerp_long", "half_angle",   // quaternion steps
        "radians", "full_trace"};                                 // euler / axis_angle / number steps
    return ids;
}

}  // namespace tl::ws
