// cmd_transform.cpp — the 2D transform subcommands of `transformlab`: eval, invert, apply, classify,
// decompose, solve. Each has --json (shapes in src/core/report2d.hpp); bad input exits 2 with a message
// on stderr that names the problem (for an expression: its column, with a caret under it).
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "expr.hpp"
#include "report2d.hpp"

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

// Evaluates EXPR or reports the error; nullptr-like empty optional on failure.
bool eval_or_report(const std::string& cmd, const std::string& text, tl::Mat3& out) {
    auto r = tl::eval_transform(text);
    if (!r) {
        bad_expr(cmd, "bad expression: ", text, r.error(), r.column());
        return false;
    }
    out = r.value();
    return true;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

// The human-readable report: the matrix as the lecture prints it, det, class, preserved properties.
void print_report(const std::string& title, const tl::Mat3& m) {
    const tl::Classification c = tl::classify(m);
    if (!title.empty()) std::cout << title << "\n";
    std::cout << tl::display_matrix(m, "  ");
    std::cout << "det:       " << tl::det_text(m) << "\n";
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
        auto* s = add_expr_command(app, "eval", "evaluate a transform expression: its 3x3 matrix, det, class, preserved properties", a);
        s->callback([a] {
            Mat3 m;
            if (!eval_or_report("eval", a->expr, m)) return;
            if (a->json) {
                json j = transform_report(m);
                j["expression"] = normalize_transform(a->expr);
                std::cout << j.dump() << "\n";
            } else {
                print_report(normalize_transform(a->expr), m);
            }
        });
    }
    // ---- invert ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto* s = add_expr_command(app, "invert", "the inverse of a transform (or why it has none)", a);
        s->callback([a] {
            Mat3 m;
            if (!eval_or_report("invert", a->expr, m)) return;
            auto inv = inverse(m);
            if (!inv) {
                bad("invert", inv.error());
                return;
            }
            const std::string title = "inv(" + normalize_transform(a->expr) + ")";
            if (a->json) {
                json j = transform_report(*inv);
                j["expression"] = title;
                std::cout << j.dump() << "\n";
            } else {
                print_report(title, *inv);
            }
        });
    }
    // ---- apply ----
    {
        struct ApplyArgs { std::string expr; std::vector<std::string> coords; bool json = false; };
        auto a = std::make_shared<ApplyArgs>();
        CLI::App* s = app.add_subcommand("apply", "apply a transform to a point X Y (w = 1) or to X Y W (W = 0: a direction)");
        s->add_option("EXPR", a->expr, "transform expression")->required();
        s->add_option("X Y [W]", a->coords, "coordinates (numbers or expressions; put -- before a value like -pi)")->required();
        s->add_flag("--json", a->json, "machine-readable output");
        s->callback([a] {
            if (a->coords.size() < 2 || a->coords.size() > 3) {
                bad("apply", "expected 2 coordinates X Y (a point) or 3 coordinates X Y W (homogeneous), got " +
                                 std::to_string(a->coords.size()));
                return;
            }
            Mat3 m;
            if (!eval_or_report("apply", a->expr, m)) return;
            double v[3] = {0, 0, 1};
            const char* names[3] = {"X", "Y", "W"};
            for (size_t k = 0; k < a->coords.size(); ++k) {
                auto r = eval_number(a->coords[k]);
                if (!r) {
                    bad_expr("apply", std::string("bad ") + names[k] + ": ", a->coords[k], r.error(), r.column());
                    return;
                }
                v[k] = r.value();
            }
            if (a->coords.size() == 3 && v[0] == 0 && v[1] == 0 && v[2] == 0) {
                bad("apply", "(0, 0, 0) is not a point: at least one of X, Y, W must be non-zero");
                return;
            }
            const Vec3 in(v[0], v[1], v[2]);
            auto rep = image_report(m, in);
            if (!rep) {
                bad("apply", rep.error());
                return;
            }
            if (a->json) {
                json j = *rep;
                j["matrix"] = matrix_rows_json(m);
                std::cout << j.dump() << "\n";
                return;
            }
            const Image im = apply(m, in);
            auto f = [](double x) { return display_number(x); };
            std::string src = a->coords.size() == 3 ? "(" + f(v[0]) + ", " + f(v[1]) + ", " + f(v[2]) + ")"
                                                    : "(" + f(v[0]) + ", " + f(v[1]) + ")";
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
            Mat3 m;
            if (!eval_or_report("classify", a->expr, m)) return;
            if (!(*tol >= 0 && *tol < 1)) {
                bad("classify", "--tol must be between 0 and 1");
                return;
            }
            const Classification c = classify(m, *tol);
            if (a->json) {
                json j = classify_report(m, *tol);
                j["expression"] = normalize_transform(a->expr);
                std::cout << j.dump() << "\n";
                return;
            }
            std::cout << "class:     " << kind_name(c.kind) << (c.reflection ? " (with a reflection)" : "") << "\n";
            std::cout << "preserves: " << (c.preserves.empty() ? "nothing (not invertible)" : join(c.preserves, ", ")) << "\n";
            std::cout << c.summary << "\n";
        });
    }
    // ---- decompose ----
    {
        auto a = std::make_shared<ExprArgs>();
        auto* s = add_expr_command(app, "decompose", "decompose the linear part: polar, SVD, eigen, rotation x scale x shear", a);
        s->callback([a] {
            Mat3 m;
            if (!eval_or_report("decompose", a->expr, m)) return;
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
            std::cout << "polar:  A = Q P, Q = " << (d.reflection ? "R(" + f(d.rotation_deg) + ") Rx" : "R(" + f(d.rotation_deg) + ")")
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
