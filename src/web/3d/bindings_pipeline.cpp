// bindings_pipeline.cpp — embind binding of the #fig=pipeline numbers in the 3D module transformlab3d. Marshal
// only: the inputs arrive as JSON text, are read by the core (pipeline_input_from_json) and the core's figure
// JSON (src/core/viewing/pipeline_figure.hpp, tested natively) goes back as text.
//   figPipeline(inputsJson) -> pipeline_figure JSON, or an error JSON naming the field
#include <emscripten/bind.h>

#include <string>

#include "viewing/pipeline_figure.hpp"

namespace {
std::string pipeline_json(const std::string& text) {
    const nlohmann::json in = nlohmann::json::parse(text, nullptr, false);   // no exceptions in the wasm build
    tl::viewing::PipelineInput p;
    nlohmann::json err;
    if (in.is_discarded()) return nlohmann::json{{"error", "the inputs are not JSON"}, {"code", "syntax"}, {"column", -1}, {"field", "input"}}.dump();
    if (!tl::viewing::pipeline_input_from_json(in, p, err)) return err.dump();
    return tl::viewing::pipeline_figure(p).dump();
}
}  // namespace

EMSCRIPTEN_BINDINGS(tl_pipeline) { emscripten::function("figPipeline", &pipeline_json); }
