// report3d.cpp — JSON shapes of the 3D engine's answers; see report3d.hpp.
#include "report3d.hpp"

#include <cmath>

namespace tl {

using nlohmann::json;

json matrix_rows_json(const Mat4& m) {
    json rows = json::array();
    for (int r = 0; r < 4; ++r) {
        json row = json::array();
        for (int c = 0; c < 4; ++c) row.push_back(no_negative_zero(at(m, r, c)));
        rows.push_back(row);
    }
    return rows;
}

json matrix3_rows_json(const Mat3& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({no_negative_zero(at(m, r, 0)), no_negative_zero(at(m, r, 1)), no_negative_zero(at(m, r, 2))});
    return rows;
}

json transform_report(const Mat4& m, double tol) {
    const Classification c = classify(m, tol);
    json j;
    j["matrix"] = matrix_rows_json(m);
    const double d = det(m);
    j["det"] = std::isfinite(d) ? json(d) : json(nullptr);
    if (j["det"].is_null()) j["det_overflows"] = true;
    j["class"] = kind_name(c.kind);
    j["preserves"] = c.preserves;
    j["reflection"] = c.reflection;
    j["invertible"] = c.invertible;
    j["summary"] = c.summary;
    const Conditioning cd = all_finite(m) ? conditioning(m, tol) : Conditioning{};
    j["rcond"] = no_negative_zero(cd.rcond);
    j["rank"] = cd.rank;
    return j;
}

json classify_report(const Mat4& m, double tol) {
    const Classification c = classify(m, tol);
    json j = transform_report(m, tol);
    j["is_rigid"] = c.is_rigid;
    j["is_similarity"] = c.is_similarity;
    j["is_affine"] = c.is_affine;
    j["is_linear"] = c.is_linear;
    j["tol"] = tol;
    return j;
}

Result<json> decomposition_report(const Mat4& m) {
    auto r = decompose(m);
    if (!r) return Result<json>(r.err());
    const Decomposition3& d = *r;
    json j;
    j["polar"] = {{"R", matrix3_rows_json(d.polar_r)}, {"S", matrix3_rows_json(d.polar_s)}, {"reflection", d.reflection}};
    j["scale_factors"] = {no_negative_zero(d.scale_factors[0]), no_negative_zero(d.scale_factors[1]),
                          no_negative_zero(d.scale_factors[2])};
    j["svd"] = {{"U", matrix3_rows_json(d.svd_u)}, {"V", matrix3_rows_json(d.svd_v)}};
    j["translation"] = {no_negative_zero(d.translation.x), no_negative_zero(d.translation.y), no_negative_zero(d.translation.z)};
    return j;
}

}  // namespace tl
