// ifs_json.hpp — the IFS results as JSON, built once here for both the CLI (`ifs-info --json`) and the
// page (bindings_ifs.cpp passes the text through unchanged). Keys are snake_case; numbers that are not
// finite are null (never NaN); text is dumped with invalid UTF-8 replaced (a Latin-1 entry name from an
// imported file never aborts the wasm module, which has no exceptions).
//
// Section index
//   1. Text and the failure shape
//   2. An IFS: info, rows, a parsed file
//   3. Views, adaptive pieces, cube meshes, camera
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "camera3d.hpp"
#include "chaos.hpp"
#include "cube_mesh.hpp"
#include "ifs.hpp"
#include "ifs_file.hpp"
#include "ifs_view.hpp"
#include "result.hpp"

namespace tl {

// ---- 1. Text and the failure shape --------------------------------------------------------------------
std::string json_text(const nlohmann::json& j, int indent = -1);  // dump(), invalid UTF-8 replaced, never throws
nlohmann::json num_or_null(double v);                    // v, or null when not finite
nlohmann::json failure_json(const Error& e);             // {"ok": false, "error", "code", "column"}
nlohmann::json failure_json(const std::string& message); // {"ok": false, "error", "code": "invalid", "column": -1}

// ---- 2. An IFS: info, rows, a parsed file ----------------------------------------------------------------
// The warnings shown for an IFS: the reader's, then validation's (a validation NegativeProbability only
// when the reader has not reported negative probabilities already).
std::vector<Warning> reported_warnings(const Ifs& ifs, const Validation& v);
std::vector<double> fractint_rows(const Ifs& ifs);       // flat rows, 7 numbers per 2D map (a b c d e f p), 13 per 3D map
// The inverse: flat rows (as the page holds them) + "given" | "equal" | "det" -> an IFS. Errors name the count;
// more than kMaxIfsMaps maps is Errc::Budget.
Result<Ifs> ifs_from_rows(const std::vector<double>& rows, int dim, const std::string& mode);
// Everything the info panel and `ifs-info` show: {"ok", "name", "dim", "maps" (rows without p),
// "probabilities", "contraction", "det", "fractal_dimension" (null: not a similarity IFS), "warnings",
// "errors", "error" (the first, "" when none), "code" (the first error's Errc name; only when not ok),
// "non_contractive" (0-based indices), "non_contractive_factors"}.
nlohmann::json ifs_info_json(const Ifs& ifs);
// The limits of ifs_limits.hpp, for the page and the CLI to quote the same numbers:
// {"max_file_bytes": 4194304, "max_entries": 10000, "max_maps": 255, "max_translation": 1e12}.
nlohmann::json ifs_limits_json();
// A read file: {"ok": true, "entries": [{"name", "dim", "rows", "warnings"}], "warnings", "limits"} or
// {"ok": false, "error", "code" ("syntax", or "budget" for a limit), "column", "line", "entry", "expected",
// "found", "limits"}; "limits" is ifs_limits_json().
nlohmann::json ifs_read_json(const IfsReadOutcome& out);

// {"ok": true, "text"}: one entry in .ifs format (name "untitled" when empty)
nlohmann::json ifs_write_json(Ifs ifs);
// The parity reference: the first n points of the double one-walker game and the engine's fingerprint,
// {"ok", "fingerprint", "points", "engine_fingerprint"} (the points as `transformlab points` prints them).
nlohmann::json chaos_points_json(const Ifs& ifs, uint64_t seed, size_t n, int burn_in);
nlohmann::json piece_count_json(size_t maps, int level, size_t cap);  // {"ok": true, "count"} or the cap error

// ---- 3. Views, adaptive pieces, cube meshes, camera ------------------------------------------------------
nlohmann::json bounds_json(const Bounds2& b);             // {"xmin", "xmax", "ymin", "ymax"}
// {"ok": true, "pieces", "min_level", "max_level", "pixels" (the size used), "cap"}
nlohmann::json adaptive_json(const AdaptiveFit& fit, size_t cap);
// {"ok": true, "count" (pieces), "faces", "visible_faces", "triangles", "coarse_level" (-1: none),
//  "coarse_count", "build_ms"}
nlohmann::json cube_mesh_json(const CubeMesh& mesh, int coarse_level, const CubeMesh& coarse, double build_ms);
nlohmann::json camera_json(const OrbitCamera& c);         // {"yaw", "pitch" (radians), "distance"}

}  // namespace tl
