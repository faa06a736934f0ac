// cmd_transform.cpp — the transform subcommands of `transformlab`: eval, invert, apply, classify,
// decompose (2D or 3D: the expression's dimension decides, expr.hpp), solve (2D). Each has --json (shapes in src/core/report2d.hpp); bad input exits 2 with a message
// on stderr that names the problem (for an expression: its column, with a caret under it).
#include <iostream>
#include <memory>
#include <sstream>
#include <type_traits>

#include "commands.hpp"
#include "expr.hpp"
#include "report2d.hpp"
#include "report3d.hpp"
#include "viewing/viewing.hpp"
#include "viewing/viewing_report.hpp"

namespace {

using nlohmann::json;

// Reports bad input: message on stderr, exit code 2.
void bad(const std::string& cmd, const std::string& msg) {
    std::cerr << "transformlab " << cmd << ": " << msg << "\n";
    tl::cli::exit_code() = tl::cli::kBadInput;
}

// An expression error, with the expression and a caret under the column.
void bad_expr(const std::string& cmd, const std::string& what, const std::string& text, const std::string& msg, int col) {
    bad(cmd, what + msg);
    if (col >= 1) {
        std::cerr << "  " << text << "\n  " << std::string(static_cast<size_t>(col - 1), ' ') << "^\n";
    }
}

// An expression evaluated in its own dimension: a 3x3 (2D, or "either" such as S(2)) or a 4x4 (3D), with
// the notes of what evaluating did (a quaternion normalized, ...).
struct Evaluated {
    bool three = false;
    tl::Mat3 m2{1.0};
    tl::Mat4 m4{1.0};
    std::vector<std::string> notes;
};

// Parses and evaluates EXPR (in 3D when it is 3D, or when it fits both and `prefer3d`), or reports the error.
bool eval_or_report(const std::string& cmd, const std::string& text, Evaluated& out, bool prefer3d = false) {
    auto e = tl::parse_transform(text);
    if (!e) {
        bad_expr(cmd, "bad expression: ", text, e.error(), e.column());
        return false;
    }
    const tl::Dim d = tl::dimension(*e).value();  // parse_transform refused a mix
    out.three = d == tl::Dim::Three || (d == tl::Dim::Either && prefer3d);
    if (out.three) {
        auto r = tl::evaluate3d(*e);
        if (!r) {
            bad_expr(cmd, "bad expression: ", text, r.error(), r.column());
            return false;
        }
        out.m4 = *r;
        out.notes = tl::evaluation_notes(*e);
    } else {
        auto r = tl::evaluate(*e);
        if (!r) {
            bad_expr(cmd, "bad expression: ", text, r.error(), r.column());
            return false;
        }
        out.m2 = *r;
    }
    return true;
}

// The notes on stderr (text output) or as "notes" (JSON, only when there are some).
void print_notes(const Evaluated& ev) {
    for (const auto& n : ev.notes) std::cerr << "note: " << n << "\n";
}
void add_notes(nlohmann::json& j, const Evaluated& ev) {
    if (!ev.notes.empty()) j["notes"] = ev.notes;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

// A projection: a 4x4 whose last row is not 0 0 0 1 (P(d), Pa(d), frustum, perspective, a projective
// literal). apply shows its clip coordinates, the divide and the NDC point (viewing.hpp's divide).
bool is_projection(const tl::Mat4& m) {
    return !(m[0][3] == 0 && m[1][3] == 0 && m[2][3] == 0 && m[3][3] == 1);
}

// The human-readable report: the matrix as the lecture prints it, det, class, preserved properties.
template <class M>
void print_report(const std::string& title, const M& m) {
    const tl::Classification c = tl::classify(m);
    if (!title.empty()) std::cout << title << "\n";
    std::cout << tl::display_matrix(m, "  ");
    if constexpr (std::is_same_v<M, tl::Mat3>) std::cout << "det:       " << tl::det_text(m) << "\n";
    else std::cout << "det:       " << tl::display_number(tl::det(m)) << "\n";
    std::cout << "class:     " << tl::kind_name(c.kind) << (c.reflection ? " (with a reflection)" : "") << "\n";
    std::cout << "preserves: " << (c.preserves.empty() ? "nothing (not invertible)" : join(c.preserves, ", ")) << "\n";
    std::cout << c.summary << "\n";
}

struct ExprArgs {
    std::string expr;
    bool json = false;
};

CLI::App* add_expr_command(CLI::App& app, const char* name, const char* help, std::shared_ptr<ExprArgs> a) {
    CLI::App* s = app.add_subcommand(name, help);
    s->add_option("EXPR", a->expr, "transform expression, e.g. \"T(3,1) S(2,2)\" (rightmost applied first)")->required();
    s->add_flag("--json", a->json, "machine-readable output");
    return s;
}


}  // namespace

void tl::cli::register_transform_commands(CLI::App& app) {
    // ---- eval ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto* s = add_expr_command(app, "eval", "evaluate a transform expression: its matrix (3x3 in 2D, 4x4 in 3D), det, class, preserved properties", a);
        s->callback([a] {
            Evaluated ev;
            if (!eval_or_report("eval", a->expr, ev)) return;
            if (a->json) {
                json j = ev.three ? transform_report(ev.m4) : transform_report(ev.m2);
                j["expression"] = normalize_transform(a->expr);
                add_notes(j, ev);
                std::cout << j.dump() << "\n";
            } else {
                print_notes(ev);
                if (ev.three) print_report(normalize_transform(a->expr), ev.m4);
                else print_report(normalize_transform(a->expr), ev.m2);
            }
        });
    }
    // ---- invert ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto* s = add_expr_command(app, "invert", "the inverse of a transform (or why it has none)", a);
        s->callback([a] {
            Evaluated ev;
            if (!eval_or_report("invert", a->expr, ev)) return;
            const std::string title = "inv(" + normalize_transform(a->expr) + ")";
            auto report = [&](const auto& m) {
                auto inv = inverse(m);
                if (!inv) {
                    bad("invert", inv.error());
                    return;
                }
                if (a->json) {
                    json j = transform_report(*inv);
                    j["expression"] = title;
                    add_notes(j, ev);
                    std::cout << j.dump() << "\n";
                } else {
                    print_notes(ev);
                    print_report(title, *inv);
                }
            };
            if (ev.three) report(ev.m4);
            else report(ev.m2);
        });
    }
    // ---- apply ----
    {
        struct ApplyArgs { std::string expr; std::vector<std::string> coords; bool json = false; };
        auto a = std::make_shared<ApplyArgs>();
        CLI::App* s = app.add_subcommand("apply", "apply a transform to a point: 2D X Y (w = 1) or X Y W; 3D X Y Z (w = 1) or X Y Z W "
                                                  "(W = 0: a direction). A 3D projection (last row not 0 0 0 1: P(d), Pa(d), "
                                                  "frustum(...), perspective(...)) shows the clip coordinates, the divide by w "
                                                  "and the NDC point, with a note when w <= 0 (behind the eye) or w = 0 (at "
                                                  "infinity); --json adds \"clip\", \"w\", \"divide\" and \"ndc\"");
        s->add_option("EXPR", a->expr, "transform expression")->required();
        s->add_option("COORDS", a->coords, "coordinates, numbers or expressions: X Y [W] in 2D, X Y Z [W] in 3D (put -- before a value like -pi)")->required();
        s->add_flag("--json", a->json, "machine-readable output");
        s->callback([a] {
            const size_t n = a->coords.size();
            if (n < 2 || n > 4) {
                bad("apply", "expected 2 or 3 coordinates in 2D (X Y, X Y W) or 3 or 4 in 3D (X Y Z, X Y Z W), got " + std::to_string(n));
                return;
            }
            Evaluated ev;
            if (!eval_or_report("apply", a->expr, ev, n == 4)) return;
            if (!ev.three && n == 4) {
                bad("apply", "4 coordinates X Y Z W are a 3D point, but " + normalize_transform(a->expr) +
                                 " is a 2D transform: give X Y or X Y W");
                return;
            }
            if (ev.three && n == 2) {
                bad("apply", normalize_transform(a->expr) + " is a 3D transform: give X Y Z (a point) or X Y Z W");
                return;
            }
            const int dims = ev.three ? 4 : 3;
            const bool homogeneous = static_cast<int>(n) == dims;
            double v[4] = {0, 0, 0, 0};
            v[dims - 1] = 1;
            const char* names2[3] = {"X", "Y", "W"};
            const char* names3[4] = {"X", "Y", "Z", "W"};
            for (size_t k = 0; k < n; ++k) {
                const char* name = ev.three ? names3[k] : names2[k];
                auto r = eval_number(a->coords[k]);
                if (!r) {
                    bad_expr("apply", std::string("bad ") + name + ": ", a->coords[k], r.error(), r.column());
                    return;
                }
                v[k] = r.value();
            }
            bool all_zero = true;
            for (int k = 0; k < dims; ++k) all_zero = all_zero && v[k] == 0;
            if (homogeneous && all_zero) {
                bad("apply", ev.three ? "(0, 0, 0, 0) is not a point: at least one of X, Y, Z, W must be non-zero"
                                      : "(0, 0, 0) is not a point: at least one of X, Y, W must be non-zero");
                return;
            }
            auto f = [](double x) { return display_number(x); };
            std::string src = "(";
            for (size_t k = 0; k < n; ++k) src += (k ? ", " : "") + f(v[k]);
            src += ")";
            if (ev.three) {
                const Vec4 in(v[0], v[1], v[2], v[3]);
                auto rep = image_report(ev.m4, in);
                if (!rep) {
                    bad("apply", rep.error());
                    return;
                }
                const bool projection = is_projection(ev.m4);
                viewing::Trace tr;
                if (projection) {
                    viewing::Pipeline pl;
                    pl.projection = ev.m4;
                    auto t = viewing::trace_point(pl, in);
                    if (!t) {
                        bad("apply", t.error());
                        return;
                    }
                    tr = *t;
                }
                if (a->json) {
                    json j = *rep;
                    j["matrix"] = matrix_rows_json(ev.m4);
                    if (projection) {
                        // the clip coordinates, the divide by w and the NDC point (viewing_report.hpp)
                        const json t = viewing::trace_json(tr);
                        j["clip"] = t["stages"].back()["vector"];
                        j["w"] = t["divide"]["w"];
                        j["divide"] = t["divide"];
                        j["ndc"] = t["ndc"];
                        for (const auto& n : t["notes"]) ev.notes.push_back(n.get<std::string>());
                    }
                    add_notes(j, ev);
                    std::cout << j.dump() << "\n";
                    return;
                }
                print_notes(ev);
                if (projection) {
                    const viewing::Divided& dv = tr.divide;
                    const Vec4 c = dv.clip;
                    std::cout << src << " -> clip (x, y, z, w) = (" << f(c.x) << ", " << f(c.y) << ", " << f(c.z) << ", "
                              << f(c.w) << ")\n";
                    if (dv.vanishes)
                        std::cout << "divide: nothing to divide: the image is (0, 0, 0, 0), no point at all\n";
                    else if (dv.side == viewing::Side::EyePlane)
                        std::cout << "divide: w = " << f(c.w) << ": on the plane of the eye, a point at infinity in the direction ("
                                  << f(dv.direction.x) << ", " << f(dv.direction.y) << ", " << f(dv.direction.z) << ")\n";
                    else
                        std::cout << "divide: by w = " << f(c.w) << "\nndc: (" << f(dv.ndc.x) << ", " << f(dv.ndc.y) << ", "
                                  << f(dv.ndc.z) << ")" << (dv.inside ? " (inside the view volume)" : "") << "\n";
                    for (const auto& n : tr.notes) std::cout << "note: " << n << "\n";
                    return;
                }
                const Image3 im = apply(ev.m4, in);
                if (im.at_infinity)
                    std::cout << src << " -> a point at infinity in the direction (" << f(im.direction.x) << ", "
                              << f(im.direction.y) << ", " << f(im.direction.z) << ")\n";
                else
                    std::cout << src << " -> (" << f(im.point.x) << ", " << f(im.point.y) << ", " << f(im.point.z) << ")\n";
                std::cout << "homogeneous: (" << f(im.homogeneous.x) << ", " << f(im.homogeneous.y) << ", "
                          << f(im.homogeneous.z) << ", " << f(im.homogeneous.w) << ")\n";
                return;
            }
            const Vec3 in(v[0], v[1], v[2]);
            auto rep = image_report(ev.m2, in);
            if (!rep) {
                bad("apply", rep.error());
                return;
            }
            if (a->json) {
                json j = *rep;
                j["matrix"] = matrix_rows_json(ev.m2);
                std::cout << j.dump() << "\n";
                return;
            }
            const Image im = apply(ev.m2, in);
            if (im.at_infinity)
                std::cout << src << " -> a point at infinity in the direction (" << f(im.direction.x) << ", "
                          << f(im.direction.y) << ")\n";
            else
                std::cout << src << " -> (" << f(im.point.x) << ", " << f(im.point.y) << ")\n";
            std::cout << "homogeneous: (" << f(im.homogeneous.x) << ", " << f(im.homogeneous.y) << ", "
                      << f(im.homogeneous.z) << ")\n";
        });
    }
    // ---- classify ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto tol = std::make_shared<double>(1e-9);
        auto* s = add_expr_command(app, "classify", "class of a transform (identity, rigid, similarity, linear, affine, projective, degenerate) and what it preserves", a);
        s->add_option("--tol", *tol, "the one tolerance of the scale-free tests (README: classes and invertibility; default 1e-9)");
        s->callback([a, tol] {
            Evaluated ev;
            if (!eval_or_report("classify", a->expr, ev)) return;
            if (!(*tol >= 0 && *tol < 1)) {
                bad("classify", "--tol must be between 0 and 1");
                return;
            }
            const Classification c = ev.three ? classify(ev.m4, *tol) : classify(ev.m2, *tol);
            if (a->json) {
                json j = ev.three ? classify_report(ev.m4, *tol) : classify_report(ev.m2, *tol);
                j["expression"] = normalize_transform(a->expr);
                add_notes(j, ev);
                std::cout << j.dump() << "\n";
                return;
            }
            print_notes(ev);
            std::cout << "class:     " << kind_name(c.kind) << (c.reflection ? " (with a reflection)" : "") << "\n";
            std::cout << "preserves: " << (c.preserves.empty() ? "nothing (not invertible)" : join(c.preserves, ", ")) << "\n";
            std::cout << c.summary << "\n";
        });
    }
    // ---- decompose ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto* s = add_expr_command(app, "decompose", "decompose the linear part: 2D polar, SVD, eigen, rotation x scale x shear; 3D polar R S and the scale factors", a);
        s->callback([a] {
            Evaluated ev;
            if (!eval_or_report("decompose", a->expr, ev)) return;
            if (ev.three) {
                auto rep = decomposition_report(ev.m4);
                if (!rep) {
                    bad("decompose", rep.error());
                    return;
                }
                if (a->json) {
                    json j = *rep;
                    j["matrix"] = matrix_rows_json(ev.m4);
                    j["expression"] = normalize_transform(a->expr);
                    add_notes(j, ev);
                    std::cout << j.dump() << "\n";
                    return;
                }
                print_notes(ev);
                const Decomposition3 d = decompose(ev.m4).value();  // succeeded above
                auto f = [](double x) { return display_number(x); };
                std::cout << display_matrix(ev.m4, "  ");
                std::cout << "polar:  A = R S, R " << (d.reflection ? "(a reflection, det R = -1)" : "(a rotation)") << " =\n"
                          << display_matrix(d.polar_r, "    ") << "        S (the stretch) =\n" << display_matrix(d.polar_s, "    ");
                std::cout << "scale factors: " << f(d.scale_factors[0]) << ", " << f(d.scale_factors[1]) << ", "
                          << f(d.scale_factors[2]) << "\n";
                std::cout << "translation: (" << f(d.translation.x) << ", " << f(d.translation.y) << ", " << f(d.translation.z) << ")\n";
                return;
            }
            const Mat3& m = ev.m2;
            auto rep = decomposition_report(m);
            if (!rep) {
                bad("decompose", rep.error());
                return;
            }
            if (a->json) {
                json j = *rep;
                j["matrix"] = matrix_rows_json(m);
                j["expression"] = normalize_transform(a->expr);
                std::cout << j.dump() << "\n";
                return;
            }
            const Decomposition d = decompose(m).value();  // succeeded above
            auto f = [](double x) { return display_number(x); };
            std::cout << display_matrix(m, "  ");
            std::cout << "SVD:    A = R(" << f(d.svd_alpha_deg) << ") S(" << f(d.sigma1) << ", " << f(d.sigma2) << ") R("
                      << f(d.svd_beta_deg) << ")\n";
            std::cout << "polar:  A = Q P, Q = " << (d.reflection ? "R(" + f(d.rotation_deg) + ") Rex" : "R(" + f(d.rotation_deg) + ")")
                      << ", P = [" << f(d.polar_p[0][0]) << " " << f(d.polar_p[1][0]) << "; " << f(d.polar_p[0][1]) << " "
                      << f(d.polar_p[1][1]) << "]\n";
            if (d.eigen_real)
                std::cout << "eigen:  " << f(d.eigenvalues[0]) << " along (" << f(d.eigenvectors[0].x) << ", "
                          << f(d.eigenvectors[0].y) << "), " << f(d.eigenvalues[1]) << " along (" << f(d.eigenvectors[1].x)
                          << ", " << f(d.eigenvectors[1].y) << ")" << (d.eigen_diagonalizable ? "" : " (only one eigen direction)")
                          << "\n";
            else
                std::cout << "eigen:  no real eigenvalues (it turns every direction)\n";
            std::cout << "shear:  A = R(" << f(d.theta_deg) << ") [" << f(d.scale_x) << " " << f(d.shear) << "; 0 "
                      << f(d.scale_y) << "]\n";
            std::cout << "translation: (" << f(d.translation.x) << ", " << f(d.translation.y) << ")\n";
        });
    }
    // ---- solve ----
    {
        struct SolveArgs { std::vector<std::string> pairs; bool json = false; };
        auto a = std::make_shared<SolveArgs>();
        CLI::App* s = app.add_subcommand("solve", "the matrix mapping 3 points (affine) or 4 points (projective) to their images");
        s->add_option("PAIRS", a->pairs, "3 or 4 pairs \"x,y->u,v\", e.g. 0,0->3,1 1,0->5,1 0,1->3,3")->required();
        s->add_flag("--json", a->json, "machine-readable output");
        s->callback([a] {
            const size_t n = a->pairs.size();
            if (n != 3 && n != 4) {
                bad("solve", "expected 3 pairs (affine) or 4 pairs (projective) of the form x,y->u,v, got " + std::to_string(n));
                return;
            }
            std::vector<PointPair> pp(n);
            for (size_t k = 0; k < n; ++k) {
                auto p = parse_point_pair(a->pairs[k], static_cast<int>(k + 1));
                if (!p) {
                    bad("solve", p.error());
                    return;
                }
                pp[k] = p.value();
            }
            auto r = solve_pairs(pp);
            if (!r) {
                bad("solve", r.error());
                return;
            }
            if (a->json)
                std::cout << solve_report(pp, *r).dump() << "\n";
            else
                print_report(n == 3 ? "affine map from 3 pairs:" : "homography from 4 pairs (scaled so that m22 = 1 where possible):", *r);
        });
    }
}
