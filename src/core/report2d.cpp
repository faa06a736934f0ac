// report2d.cpp — JSON shapes of the 2D engine's answers and the page's JSON API; see report2d.hpp.
#include "report2d.hpp"

#include <cmath>

#include "expr.hpp"

namespace tl {

using nlohmann::json;

double no_negative_zero(double v) { return v == 0 ? 0.0 : v; }

namespace {
json pair_json(double x, double y) { return json{no_negative_zero(x), no_negative_zero(y)}; }
json triple_json(Vec3 v) { return json{no_negative_zero(v.x), no_negative_zero(v.y), no_negative_zero(v.z)}; }
json det_json(const Mat3& m) {
    const double d = det(m);
    return std::isfinite(d) ? json(d) : json(nullptr);
}
}  // namespace

json matrix_rows_json(const Mat3& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r)
        rows.push_back({no_negative_zero(at(m, r, 0)), no_negative_zero(at(m, r, 1)), no_negative_zero(at(m, r, 2))});
    return rows;
}

json transform_report(const Mat3& m, double tol) {
    const Classification c = classify(m, tol);
    json j;
    j["matrix"] = matrix_rows_json(m);
    j["det"] = det_json(m);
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

json classify_report(const Mat3& m, double tol) {
    const Classification c = classify(m, tol);
    json j = transform_report(m, tol);
    j["is_rigid"] = c.is_rigid;
    j["is_similarity"] = c.is_similarity;
    j["is_affine"] = c.is_affine;
    j["is_linear"] = c.is_linear;
    j["tol"] = tol;
    return j;
}

Result<json> image_report(const Mat3& m, Vec3 input) {
    const Image im = apply(m, input);
    if (im.vanishes)
        return Result<json>::fail(Errc::Singular, "the image is (0, 0, 0), which is no point and no direction: the matrix is "
                                                  "singular and sends this input nowhere");
    {
        // name the coordinates that overflowed: "x", "x and y", "x, y and w" (the homogeneous image)
        std::vector<std::string> over;
        if (!std::isfinite(im.homogeneous.x)) over.push_back("x");
        if (!std::isfinite(im.homogeneous.y)) over.push_back("y");
        if (!std::isfinite(im.homogeneous.z)) over.push_back("w");
        if (!over.empty()) {
            std::string names = over[0];
            for (size_t k = 1; k < over.size(); ++k) names += (k + 1 == over.size() ? " and " : ", ") + over[k];
            return Result<json>::fail(Errc::Range, "the image's " + names + " coordinate" + (over.size() > 1 ? "s are" : " is") +
                                                       " beyond double precision (above about 1.8e308): scale the matrix or the point");
        }
    }
    json j;
    j["input"] = triple_json(input);
    j["homogeneous"] = triple_json(im.homogeneous);
    j["at_infinity"] = im.at_infinity;
    if (im.at_infinity) {
        j["point"] = nullptr;
        j["direction"] = pair_json(im.direction.x, im.direction.y);
    } else {
        j["point"] = pair_json(im.point.x, im.point.y);
        j["direction"] = nullptr;
    }
    return j;
}

Result<json> decomposition_report(const Mat3& m) {
    auto r = decompose(m);
    if (!r) return Result<json>(r.err());
    const Decomposition& d = *r;
    auto m2 = [](const Mat2& a) { return json{pair_json(a[0][0], a[1][0]), pair_json(a[0][1], a[1][1])}; };
    json j;
    j["polar"] = {{"Q", m2(d.polar_q)}, {"P", m2(d.polar_p)}, {"rotation_deg", no_negative_zero(d.rotation_deg)},
                  {"reflection", d.reflection}};
    j["svd"] = {{"alpha_deg", no_negative_zero(d.svd_alpha_deg)}, {"sigma1", no_negative_zero(d.sigma1)},
                {"sigma2", no_negative_zero(d.sigma2)}, {"beta_deg", no_negative_zero(d.svd_beta_deg)}};
    json e = {{"real", d.eigen_real}};
    if (d.eigen_real) {
        e["values"] = pair_json(d.eigenvalues[0], d.eigenvalues[1]);
        e["vectors"] = {pair_json(d.eigenvectors[0].x, d.eigenvectors[0].y), pair_json(d.eigenvectors[1].x, d.eigenvectors[1].y)};
        e["diagonalizable"] = d.eigen_diagonalizable;
    }
    j["eigen"] = e;
    j["rotation_shear"] = {{"theta_deg", no_negative_zero(d.theta_deg)}, {"scale_x", no_negative_zero(d.scale_x)},
                           {"scale_y", no_negative_zero(d.scale_y)}, {"shear", no_negative_zero(d.shear)}};
    j["translation"] = pair_json(d.translation.x, d.translation.y);
    return j;
}

Result<Mat3> solve_pairs(const std::vector<PointPair>& pp, double tol) {
    if (pp.size() != 3 && pp.size() != 4)
        return Result<Mat3>::fail(Errc::Invalid, "expected 3 pairs (affine) or 4 pairs (projective), got " + std::to_string(pp.size()));
    return pp.size() == 3 ? solve_affine({pp[0], pp[1], pp[2]}, tol) : solve_projective({pp[0], pp[1], pp[2], pp[3]}, tol);
}

json solve_report(const std::vector<PointPair>& pp, const Mat3& solved) {
    json j = transform_report(solved);
    j["kind"] = pp.size() == 3 ? "affine" : "projective";
    json pj = json::array();
    for (const auto& p : pp) pj.push_back({{"from", pair_json(p.from.x, p.from.y)}, {"to", pair_json(p.to.x, p.to.y)}});
    j["pairs"] = pj;
    return j;
}

json error_json(const Error& e) { return json{{"error", e.message}, {"code", errc_name(e.code)}, {"column", e.column}}; }

json field_error_json(Errc code, const std::string& field, const std::string& message, int index) {
    json j = error_json(Error{code, message, -1});
    j["field"] = field;
    if (index >= 0) j["index"] = index;
    return j;
}

std::string det_text(const Mat3& m) {
    const double d = det(m);
    if (!std::isfinite(d)) return "too large for double precision (above about 1.8e308)";
    if (d == 0 && all_finite(m) && conditioning(m).invertible())
        return "0 in double precision (it underflows: below about 1e-308), although the matrix is invertible";
    return display_number(d);
}

// ---- page API ------------------------------------------------------------------------------------------
namespace api2d {
namespace {

std::string fail(Errc code, const std::string& message, int column = -1) {
    return error_json(Error{code, message, column}).dump();
}

// A JSON array of 9 finite numbers (rows first) -> Mat3.
Result<Mat3> read_matrix(const std::string& text, const std::string& what = "") {
    const json j = json::parse(text, nullptr, false);
    const std::string pre = what.empty() ? "" : what + ": ";
    if (j.is_discarded() || !j.is_array()) return Result<Mat3>::fail(Errc::Invalid, pre + "expected a matrix as an array of 9 numbers (rows first)");
    if (j.size() != 9) return Result<Mat3>::fail(Errc::Invalid, pre + "expected 9 matrix entries, got " + std::to_string(j.size()));
    std::array<double, 9> r{};
    for (size_t i = 0; i < 9; ++i) {
        if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
            return Result<Mat3>::fail(Errc::Invalid, pre + "matrix entry row " + std::to_string(i / 3 + 1) + ", column " +
                                                         std::to_string(i % 3 + 1) + " is not a finite number");
        r[i] = j[i].get<double>();
    }
    return from_rows(r);
}

std::string matrix_only(const Mat3& m) {
    if (!all_finite(m)) return fail(Errc::Range, "the result is beyond double precision (above about 1.8e308): scale the matrices");
    return json{{"matrix", matrix_rows_json(m)}}.dump();
}

}  // namespace

std::string eval_transform(const std::string& text) {
    auto r = tl::eval_transform(text);
    if (!r) return error_json(r.err()).dump();
    if (!all_finite(*r)) return fail(Errc::Range, "the matrix is beyond double precision");
    return json{{"matrix", matrix_rows_json(*r)}, {"expression", normalize_transform(text)}}.dump();
}

std::string eval_number(const std::string& text) {
    auto r = tl::eval_number(text);
    if (!r) return error_json(r.err()).dump();
    if (!std::isfinite(*r)) return fail(Errc::Range, "the value is beyond double precision");
    return json{{"value", no_negative_zero(*r)}}.dump();
}

std::string det(const std::string& matrix) {
    auto m = read_matrix(matrix);
    if (!m) return error_json(m.err()).dump();
    json j{{"det", det_json(*m)}};
    if (j["det"].is_null()) j["det_overflows"] = true;
    return j.dump();
}

std::string compose(const std::string& first, const std::string& then) {
    auto a = read_matrix(first, "first");
    if (!a) return error_json(a.err()).dump();
    auto b = read_matrix(then, "then");
    if (!b) return error_json(b.err()).dump();
    return matrix_only(tl::compose(*a, *b));
}

std::string invert(const std::string& matrix) {
    auto m = read_matrix(matrix);
    if (!m) return error_json(m.err()).dump();
    auto inv = inverse(*m);
    if (!inv) return error_json(inv.err()).dump();
    return transform_report(*inv).dump();
}

std::string apply(const std::string& matrix, double x, double y, double w) {
    auto m = read_matrix(matrix);
    if (!m) return error_json(m.err()).dump();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(w)) return fail(Errc::Invalid, "the point is not finite");
    if (x == 0 && y == 0 && w == 0) return fail(Errc::Invalid, "(0, 0, 0) is not a point: at least one of x, y, w must be non-zero");
    auto r = image_report(*m, Vec3(x, y, w));
    return r ? r->dump() : error_json(r.err()).dump();
}

std::string classify(const std::string& matrix) {
    auto m = read_matrix(matrix);
    if (!m) return error_json(m.err()).dump();
    return classify_report(*m).dump();
}

std::string decompose(const std::string& matrix) {
    auto m = read_matrix(matrix);
    if (!m) return error_json(m.err()).dump();
    auto r = decomposition_report(*m);
    return r ? r->dump() : error_json(r.err()).dump();
}

std::string solve(const std::string& pairs) {
    const json j = json::parse(pairs, nullptr, false);
    if (j.is_discarded() || !j.is_array() || (j.size() != 3 && j.size() != 4))
        return fail(Errc::Invalid, "expected 3 or 4 point pairs [x, y, u, v]");
    std::vector<PointPair> pp;
    for (size_t i = 0; i < j.size(); ++i) {
        const json& p = j[i];
        bool good = p.is_array() && p.size() == 4;
        double q[4] = {0, 0, 0, 0};
        for (size_t k = 0; good && k < 4; ++k) {
            good = p[k].is_number() && std::isfinite(p[k].get<double>());
            if (good) q[k] = p[k].get<double>();
        }
        if (!good) return fail(Errc::Invalid, "pair " + std::to_string(i + 1) + " is not four finite numbers [x, y, u, v]");
        pp.push_back(PointPair{Vec2(q[0], q[1]), Vec2(q[2], q[3])});
    }
    auto r = solve_pairs(pp);
    return r ? solve_report(pp, *r).dump() : error_json(r.err()).dump();
}

}  // namespace api2d

}  // namespace tl
