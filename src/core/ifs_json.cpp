// ifs_json.cpp — IFS results as JSON (see ifs_json.hpp).
//
// Section index
//   1. Text and the failure shape
//   2. An IFS: info, rows, a parsed file
//   3. Views, adaptive pieces, cube meshes, camera
#include "ifs_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hutchinson.hpp"

namespace tl {

using nlohmann::json;

// ---- 1. Text and the failure shape --------------------------------------------------------------------
std::string json_text(const json& j, int indent) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

json num_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json failure_json(const Error& e) {
    return json{{"ok", false}, {"error", e.message}, {"code", errc_name(e.code)}, {"column", e.column}};
}
json failure_json(const std::string& message) { return failure_json(Error{Errc::Invalid, message, -1}); }

// ---- 2. An IFS: info, rows, a parsed file ----------------------------------------------------------------
std::vector<Warning> reported_warnings(const Ifs& ifs, const Validation& v) {
    bool read_negative = false;
    for (const auto& w : ifs.warnings) read_negative |= w.code == WarnCode::NegativeProbability;
    std::vector<Warning> out = ifs.warnings;
    for (const auto& w : v.warnings)
        if (!(read_negative && w.code == WarnCode::NegativeProbability)) out.push_back(w);
    return out;
}

std::vector<double> fractint_rows(const Ifs& ifs) {
    std::vector<double> r;
    for (const auto& m : ifs.maps) {
        if (ifs.dim == 2) {
            r.insert(r.end(), {m.a(), m.b(), m.c(), m.d(), m.e(), m.f(), m.p});
        } else {
            r.insert(r.end(), m.m.begin(), m.m.end());
            r.insert(r.end(), m.t.begin(), m.t.end());
            r.push_back(m.p);
        }
    }
    return r;
}

Result<Ifs> ifs_from_rows(const std::vector<double>& v, int dim, const std::string& mode) {
    using R = Result<Ifs>;
    if (dim != 2 && dim != 3) return R::fail("dimension must be 2 or 3");
    const size_t per = dim == 2 ? 7 : 13;
    if (v.empty()) return R::fail("the IFS has no maps: add at least one map");
    if (v.size() % per != 0) return R::fail("each map needs " + std::to_string(per) + " numbers");
    if (v.size() / per > kMaxIfsMaps)
        return R::fail(Errc::Budget, "the IFS has " + std::to_string(v.size() / per) + " maps, more than the lab's limit of " +
                                         std::to_string(kMaxIfsMaps) + ": use at most " + std::to_string(kMaxIfsMaps) + " maps");
    auto pm = parse_prob_mode(mode);
    if (!pm.ok()) return pm.err();
    Ifs ifs;
    ifs.dim = dim;
    ifs.mode = pm.value();
    for (size_t i = 0; i < v.size(); i += per) {
        if (dim == 2) {
            ifs.maps.push_back(IfsMap::from_2d(v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5], v[i + 6]));
        } else {
            std::array<double, 12> a{};
            std::copy(v.begin() + long(i), v.begin() + long(i) + 12, a.begin());
            ifs.maps.push_back(IfsMap::from_3d(a, v[i + 12]));
        }
    }
    return ifs;
}

json ifs_write_json(Ifs ifs) {
    if (ifs.name.empty()) ifs.name = "untitled";
    return json{{"ok", true}, {"text", write_ifs_entry(ifs)}};
}

json chaos_points_json(const Ifs& ifs, uint64_t seed, size_t n, int burn_in) {
    auto pts = chaos_points(ifs, seed, n, burn_in);
    if (!pts) return failure_json(pts.err());
    json o{{"ok", true}, {"fingerprint", points_fingerprint(pts.value())}, {"points", pts.value()}};
    ChaosOptions opt;
    opt.seed = seed;
    opt.burn_in = burn_in;
    auto eng = ChaosEngine::create(ifs, opt);
    if (eng.ok()) o["engine_fingerprint"] = points_fingerprint(eng.value().sample(n));
    return o;
}

json piece_count_json(size_t maps, int level, size_t cap) {
    auto r = piece_count(maps, level, cap);
    if (!r) return failure_json(r.err());
    return json{{"ok", true}, {"count", r.value()}};
}

namespace {
json numbers(const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(num_or_null(x));
    return a;
}
json messages(const std::vector<Warning>& v) {
    json a = json::array();
    for (const auto& w : v) a.push_back(w.message);
    return a;
}
}  // namespace

json ifs_info_json(const Ifs& ifs) {
    const Validation v = validate(ifs);
    json e;
    e["ok"] = v.ok();
    e["name"] = ifs.name;
    e["dim"] = ifs.dim;
    e["maps"] = json::array();
    for (const auto& m : ifs.maps) {
        json row = json::array();
        if (ifs.dim == 2) {
            for (double x : {m.m[0], m.m[1], m.m[3], m.m[4], m.t[0], m.t[1]}) row.push_back(num_or_null(x));
        } else {
            for (double x : m.m) row.push_back(num_or_null(x));
            for (double x : m.t) row.push_back(num_or_null(x));
        }
        e["maps"].push_back(row);
    }
    auto p = probabilities(ifs);
    e["probabilities"] = p ? numbers(p.value()) : json::array();
    e["contraction"] = numbers(contraction_factors(ifs));
    std::vector<double> dets;
    for (const auto& m : ifs.maps) dets.push_back(linear_det(m, ifs.dim));
    e["det"] = numbers(dets);
    auto d = similarity_dimension(ifs);
    e["fractal_dimension"] = d ? num_or_null(*d) : json(nullptr);
    e["warnings"] = messages(reported_warnings(ifs, v));
    e["errors"] = v.errors;
    e["error"] = v.errors.empty() ? std::string() : v.errors.front();
    if (!v.ok()) e["code"] = errc_name(v.code);
    e["non_contractive"] = json::array();
    e["non_contractive_factors"] = json::array();
    for (const auto& nc : v.non_contractive) {
        e["non_contractive"].push_back(nc.index);
        e["non_contractive_factors"].push_back(num_or_null(nc.factor));
    }
    return e;
}

json ifs_limits_json() {
    return json{{"max_file_bytes", kMaxIfsFileBytes}, {"max_entries", kMaxIfsEntries}, {"max_maps", kMaxIfsMaps},
                {"max_translation", kMaxIfsTranslation}};
}

json ifs_read_json(const IfsReadOutcome& out) {
    if (!out.ok) {
        json o = failure_json(Error{out.error.code, out.error.message(), out.error.column});
        o["line"] = out.error.line;
        o["entry"] = out.error.entry;
        o["expected"] = out.error.expected;
        o["found"] = out.error.found;
        o["limits"] = ifs_limits_json();
        return o;
    }
    json o{{"ok", true}, {"entries", json::array()}, {"warnings", messages(out.file.warnings)}, {"limits", ifs_limits_json()}};
    for (const Ifs& e : out.file.entries)
        o["entries"].push_back(json{{"name", e.name}, {"dim", e.dim}, {"rows", numbers(fractint_rows(e))}, {"warnings", messages(e.warnings)}});
    return o;
}

// ---- 3. Views, adaptive pieces, cube meshes, camera ------------------------------------------------------
json bounds_json(const Bounds2& b) {
    return json{{"xmin", num_or_null(b.xmin)}, {"xmax", num_or_null(b.xmax)}, {"ymin", num_or_null(b.ymin)}, {"ymax", num_or_null(b.ymax)}};
}

json adaptive_json(const AdaptiveFit& fit, size_t cap) {
    return json{{"ok", true}, {"pieces", fit.stats.pieces}, {"min_level", fit.stats.min_level},
                {"max_level", fit.stats.max_level}, {"pixels", num_or_null(fit.pixels)}, {"cap", cap}};
}

json cube_mesh_json(const CubeMesh& mesh, int coarse_level, const CubeMesh& coarse, double build_ms) {
    return json{{"ok", true}, {"count", mesh.pieces}, {"faces", mesh.faces_total}, {"visible_faces", mesh.faces_visible},
                {"triangles", mesh.indices.size() / 3}, {"coarse_level", coarse_level},
                {"coarse_count", coarse.pieces}, {"build_ms", num_or_null(build_ms)}};
}

json camera_json(const OrbitCamera& c) {
    return json{{"yaw", num_or_null(c.yaw())}, {"pitch", num_or_null(c.pitch())}, {"distance", num_or_null(c.distance())}};
}

}  // namespace tl
