// bindings_ffd.cpp — embind binding of the #fig=ffd numbers in the 3D module transformlab3d. Marshal only: the
// inputs arrive as JSON text, the core (src/core/deform/ffd.hpp, tested natively) reads and checks them and its
// figure JSON goes back as text.
//   figFfd(inputsJson) -> ffd_figure JSON ({"nu", "nv", "control"}), or an error JSON naming the field
#include <emscripten/bind.h>

#include <string>

#include "deform/ffd.hpp"

namespace {
std::string ffd_json(const std::string& text) {
    const nlohmann::json in = nlohmann::json::parse(text, nullptr, false);   // no exceptions in the wasm build
    if (in.is_discarded()) return nlohmann::json{{"error", "the inputs are not JSON"}, {"code", "syntax"}, {"column", -1}, {"field", "input"}}.dump();
    return tl::ffd::ffd_figure(in).dump();
}
}  // namespace

EMSCRIPTEN_BINDINGS(tl_ffd) { emscripten::function("figFfd", &ffd_json); }
