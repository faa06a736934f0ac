// api.hpp — the worksheet engine as strings in, JSON strings out: what the wasm bindings
// (src/web/bindings_worksheet.cpp) and the CLI call. Each call parses the worksheet text (files are a
// few KB; parsing takes well under a millisecond), so no C++ object lifetimes cross into JavaScript.
//
//   ws_load(text)                         -> {"ok":true,"id","title","section","steps"} | {"ok":false,"errors":[{line,message}]}
//   ws_instantiate(text, variant)         -> the variant (render.hpp)
//   ws_check(text, variant, step, answer, attempts) -> the verdict (verdict.hpp)
//   ws_hints(text, variant, step)         -> {"ok":true,"hints":[…],"hint_segments":[…]}
//   ws_solution(text, variant, step)      -> the worked solution (solution.hpp)
// step is 0-based; variant >= 1 (1 = the lecture's numbers).
//
// The path of one answer (ARCHITECTURE.md): file text -> load_worksheet (model.hpp: answers typed,
// expressions parsed) -> variant_params -> check (check.hpp: reference_answer, policy, compare,
// diagnose) -> Verdict -> to_json -> the player.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "worksheet/model.hpp"

namespace tl::ws {

std::string ws_load(const std::string& json_text);
std::string ws_instantiate(const std::string& json_text, std::uint32_t variant);
std::string ws_check(const std::string& json_text, std::uint32_t variant, int step, const std::string& answer_json,
                     int attempts = 0);
std::string ws_hints(const std::string& json_text, std::uint32_t variant, int step);
std::string ws_solution(const std::string& json_text, std::uint32_t variant, int step);

// Problems as JSON: [{"line": 12, "message": "…", "variants": [2, 5]}] (message as problem_text prints it).
nlohmann::json problems_json(const std::vector<Problem>& ps);
// JSON text for people and programs alike: invalid UTF-8 replaced, never an exception.
std::string dump(const nlohmann::json& j);

}  // namespace tl::ws
