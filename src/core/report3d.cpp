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

Result<json> image_report(const Mat4& m, Vec4 input) {
    const Image3 im = apply(m, input);
    if (im.vanishes)
        return Result<json>::fail(Errc::Singular, "the image is (0, 0, 0, 0), which is no point and no direction: the matrix "
                                                  "is singular and sends this input nowhere");
    std::vector<std::string> over;
    const char* names[4] = {"x", "y", "z", "w"};
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(im.homogeneous[k])) over.push_back(names[k]);
    if (!over.empty()) {
        std::string list = over[0];
        for (size_t k = 1; k < over.size(); ++k) list += (k + 1 == over.size() ? " and " : ", ") + over[k];
        return Result<json>::fail(Errc::Range, "the image's " + list + " coordinate" + (over.size() > 1 ? "s are" : " is") +
                                                   " beyond double precision (above about 1.8e308): scale the matrix or the point");
    }
    auto vec = [](const double* v, int n) {
        json a = json::array();
        for (int k = 0; k < n; ++k) a.push_back(no_negative_zero(v[k]));
        return a;
    };
    const double in[4] = {input.x, input.y, input.z, input.w};
    const double h[4] = {im.homogeneous.x, im.homogeneous.y, im.homogeneous.z, im.homogeneous.w};
    const double p[3] = {im.point.x, im.point.y, im.point.z};
    const double d[3] = {im.direction.x, im.direction.y, im.direction.z};
    json j;
    j["input"] = vec(in, 4);
    j["homogeneous"] = vec(h, 4);
    j["at_infinity"] = im.at_infinity;
    j["point"] = im.at_infinity ? json(nullptr) : vec(p, 3);
    j["direction"] = im.at_infinity ? vec(d, 3) : json(nullptr);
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
    j["polar"] = {{"R", matrix3_rows_json(d.polar_r)}, {"S", matrix3_rows_json(d.polar_s)}, {"reflection", d.reflection},
                  {"rotation_deg", no_negative_zero(d.rotation.angle_deg)},
                  {"axis", {no_negative_zero(d.rotation.axis.x), no_negative_zero(d.rotation.axis.y), no_negative_zero(d.rotation.axis.z)}}};
    j["scale_factors"] = {no_negative_zero(d.scale_factors[0]), no_negative_zero(d.scale_factors[1]),
                          no_negative_zero(d.scale_factors[2])};
    j["svd"] = {{"U", matrix3_rows_json(d.svd_u)}, {"V", matrix3_rows_json(d.svd_v)}};
    j["translation"] = {no_negative_zero(d.translation.x), no_negative_zero(d.translation.y), no_negative_zero(d.translation.z)};
    return j;
}

// ---- page API ------------------------------------------------------------------------------------------
namespace api3d {

Result<Mat4> read_matrix4(const std::string& text) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return Result<Mat4>::fail(Errc::Invalid, "expected a 4x4 matrix as an array of 16 numbers (rows first)");
    if (j.size() != 16) return Result<Mat4>::fail(Errc::Invalid, "expected 16 matrix entries, got " + std::to_string(j.size()));
    std::array<double, 16> r{};
    for (size_t i = 0; i < 16; ++i) {
        if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
            return Result<Mat4>::fail(Errc::Invalid, "matrix entry row " + std::to_string(i / 4 + 1) + ", column " +
                                                         std::to_string(i % 4 + 1) + " is not a finite number");
        r[i] = j[i].get<double>();
    }
    return from_rows4(r);
}

std::string classify(const std::string& matrix) {
    auto m = read_matrix4(matrix);
    if (!m) return error_json(m.err()).dump();
    return classify_report(*m).dump();
}

std::string decompose(const std::string& matrix) {
    auto m = read_matrix4(matrix);
    if (!m) return error_json(m.err()).dump();
    auto r = decomposition_report(*m);
    return r ? r->dump() : error_json(r.err()).dump();
}

std::string invert(const std::string& matrix) {
    auto m = read_matrix4(matrix);
    if (!m) return error_json(m.err()).dump();
    auto inv = inverse(*m);
    if (!inv) return error_json(inv.err()).dump();
    return transform_report(*inv).dump();
}

}  // namespace api3d

}  // namespace tl
