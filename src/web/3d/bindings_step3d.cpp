// bindings_step3d.cpp — the figures of 3D worksheet steps (src/core/worksheet/figure3d.hpp) for the player's
// step figures (web/js/step-figure3d.js). Marshalling only, the convention of bindings_worksheet.cpp:
//   wsFigure3d(text, variant, step) -> {"ok": true, "figure", "matrices": {key: 4 rows}, "mark", "pose", "t"}
//                                      | {"ok": false, "error", "field"}
// step is 0-based; a variant that is not a whole number in 1..2^32-1 is refused.
#include <emscripten/bind.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "worksheet/figure3d.hpp"

namespace {

std::string figure(const std::string& text, double variant, double step) {
    if (!std::isfinite(variant) || variant < 1 || variant > 4294967295.0 || std::floor(variant) != variant ||
        !std::isfinite(step) || step < 0 || step > 1e6 || std::floor(step) != step)
        return R"({"ok":false,"error":"the variant or step is not a whole number in range","field":""})";
    return tl::ws::ws_figure3d(text, static_cast<std::uint32_t>(variant), static_cast<int>(step));
}

}  // namespace

EMSCRIPTEN_BINDINGS(tl_step3d) {
    emscripten::function("wsFigure3d", &figure);
}
