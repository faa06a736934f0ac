// cmd_viewing.cpp — the viewing subcommands of `transformlab` (the maths is in src/core/viewing/):
//
//   transformlab unproject --proj EXPR [--view EXPR] --viewport X Y W H PX PY [DEPTH] [--json]
//       a window pixel (PX, PY, y up from the viewport's lower-left corner, as OpenGL) with a DEPTH in [0, 1]
//       back to a world point (gluUnProject); without DEPTH, the world ray through that pixel.
//   transformlab vanish --proj EXPR [--view EXPR] [--viewport X Y W H] DX DY DZ [--json]
//   transformlab vanish --proj EXPR [--view EXPR] [--viewport X Y W H] --horizon NX NY NZ [--json]
//       the vanishing point of the world direction (DX, DY, DZ) in NDC (and in pixels with a viewport), "at
//       infinity" when the direction is parallel to the image plane; or the horizon of the planes with normal N.
//
// --view defaults to I (world = camera). Every number is a number or an expression ("-1", "sqrt(2)", "cos(30)").
// --json prints the core's JSON (viewing_report.hpp) with the matrices and the inputs. Bad input exits 2 with
// a message that names the argument (--proj, --view, --viewport WIDTH, PX, DEPTH, DZ, --horizon NY, ...).
#include <array>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "display.hpp"
#include "expr.hpp"
#include "report3d.hpp"
#include "viewing/picking.hpp"
#include "viewing/vanishing.hpp"
#include "viewing/viewing.hpp"
#include "viewing/viewing_report.hpp"

namespace {

using nlohmann::json;

void bad(const std::string& cmd, const std::string& msg) {
    std::cerr << "transformlab " << cmd << ": " << msg << "\n";
    tl::cli::exit_code() = tl::cli::kBadInput;
}

// A 3D transform expression of an option (--proj, --view); the error names the option, with a caret.
bool matrix_arg(const std::string& cmd, const std::string& name, const std::string& text, tl::Mat4& out) {
    auto m = tl::eval_transform3d(text);
    if (!m) {
        bad(cmd, name + ": bad expression: " + m.error());
        if (m.column() >= 1) std::cerr << "  " << text << "\n  " << std::string(static_cast<size_t>(m.column() - 1), ' ') << "^\n";
        return false;
    }
    out = *m;
    return true;
}

// One number (or arithmetic) of a named argument.
bool number_arg(const std::string& cmd, const std::string& name, const std::string& text, double& out) {
    auto r = tl::eval_number(text);
    if (!r) {
        bad(cmd, name + ": " + r.error());
        if (r.column() >= 1) std::cerr << "  " << text << "\n  " << std::string(static_cast<size_t>(r.column() - 1), ' ') << "^\n";
        return false;
    }
    out = *r;
    return true;
}

bool numbers_arg(const std::string& cmd, const std::vector<std::string>& texts, const std::vector<std::string>& names,
                 std::vector<double>& out) {
    out.assign(texts.size(), 0.0);
    for (size_t k = 0; k < texts.size(); ++k)
        if (!number_arg(cmd, names[k], texts[k], out[k])) return false;
    return true;
}

// --viewport X Y W H, checked by the core (make_viewport); the error names the value.
bool viewport_arg(const std::string& cmd, const std::vector<std::string>& texts, tl::viewing::Viewport& out) {
    const std::vector<std::string> names = {"--viewport X", "--viewport Y", "--viewport WIDTH", "--viewport HEIGHT"};
    std::vector<double> v;
    if (!numbers_arg(cmd, texts, names, v)) return false;
    int arg = -1;
    auto r = tl::viewing::make_viewport(v[0], v[1], v[2], v[3], &arg);
    if (!r) {
        bad(cmd, (arg >= 0 && arg < 4 ? names[static_cast<size_t>(arg)] : std::string("--viewport")) + ": " + r.error());
        return false;
    }
    out = *r;
    return true;
}

json vec_json(const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(x == 0 ? 0.0 : x);
    return a;
}

std::string triple(tl::Vec3 v) {
    return "(" + tl::display_number(v.x) + ", " + tl::display_number(v.y) + ", " + tl::display_number(v.z) + ")";
}
std::string pair(tl::Vec2 v) { return "(" + tl::display_number(v.x) + ", " + tl::display_number(v.y) + ")"; }

struct ViewArgs {
    std::string proj, view = "I";
    std::vector<std::string> viewport;
    bool json = false;
};

void add_view_options(CLI::App* s, ViewArgs& a, bool viewport_required) {
    s->add_option("--proj", a.proj,
                  "the projection P: a 3D expression, e.g. \"perspective(60, 1.5, 1, 10)\", \"frustum(-1,1,-1,1,1,10)\", "
                  "\"ortho(-2,2,-2,2,1,10)\"")
        ->required();
    s->add_option("--view", a.view, "the view matrix V (world -> camera), e.g. \"lookat(3,2,5, 0,0,0, 0,1,0)\" (default I)");
    auto* o = s->add_option("--viewport", a.viewport, "glViewport X Y WIDTH HEIGHT in pixels (y up from the lower-left corner)")
                  ->expected(4)
                  ->allow_extra_args(false);
    if (viewport_required) o->required();
    s->add_flag("--json", a.json, "machine-readable output");
}

}  // namespace

void tl::cli::register_viewing_commands(CLI::App& app) {
    // ---- unproject ----
    {
        struct Args : ViewArgs { std::vector<std::string> coords; };
        auto a = std::make_shared<Args>();
        CLI::App* s = app.add_subcommand(
            "unproject",
            "a window pixel back to the world (gluUnProject): PX PY DEPTH -> the world point; PX PY -> the world ray through "
            "the pixel (origin on the near plane, unit direction). --json: {\"pixel\", \"depth\", \"ndc\", \"point\" | \"ray\", "
            "\"viewport\", \"view\", \"projection\"}");
        add_view_options(s, *a, true);
        s->add_option("PIXEL", a->coords, "PX PY [DEPTH]: pixel coordinates (y up) and the window depth in [0, 1] (0 = near, 1 = far)")
            ->required();
        s->callback([a] {
            const std::string cmd = "unproject";
            const size_t n = a->coords.size();
            if (n != 2 && n != 3) {
                bad(cmd, "expected PX PY (a ray) or PX PY DEPTH (a point), got " + std::to_string(n) + " value" + (n == 1 ? "" : "s"));
                return;
            }
            Mat4 proj, view;
            viewing::Viewport vp;
            std::vector<double> c;
            if (!matrix_arg(cmd, "--proj", a->proj, proj) || !matrix_arg(cmd, "--view", a->view, view) ||
                !viewport_arg(cmd, a->viewport, vp) || !numbers_arg(cmd, a->coords, {"PX", "PY", "DEPTH"}, c))
                return;
            if (n == 3 && !(c[2] >= 0 && c[2] <= 1)) {
                bad(cmd, "DEPTH: must be a window depth from 0 (near) to 1 (far), not " + display_number(c[2]));
                return;
            }
            json j;
            j["pixel"] = vec_json({c[0], c[1]});
            j["depth"] = n == 3 ? json(c[2]) : json(nullptr);
            j["viewport"] = viewing::viewport_json(vp);
            j["view"] = matrix_rows_json(view);
            j["projection"] = matrix_rows_json(proj);
            if (n == 3) {
                const Vec3 ndc = viewing::window_to_ndc(Vec3(c[0], c[1], c[2]), vp);
                auto p = viewing::unproject(Vec3(c[0], c[1], c[2]), proj, view, vp);
                if (!p) {
                    bad(cmd, "--proj/--view: " + p.error());
                    return;
                }
                j["ndc"] = vec_json({ndc.x, ndc.y, ndc.z});
                j["point"] = vec_json({p->x, p->y, p->z});
                if (a->json) {
                    std::cout << j.dump() << "\n";
                    return;
                }
                std::cout << "pixel (" << display_number(c[0]) << ", " << display_number(c[1]) << "), depth "
                          << display_number(c[2]) << " -> ndc " << triple(ndc) << "\n";
                std::cout << "world point: " << triple(*p) << "\n";
                return;
            }
            auto r = viewing::pixel_ray(c[0], c[1], proj, view, vp);
            if (!r) {
                bad(cmd, "--proj/--view: " + r.error());
                return;
            }
            const Vec3 ndc = viewing::window_to_ndc(Vec3(c[0], c[1], 0), vp);
            j["ndc"] = vec_json({ndc.x, ndc.y});
            j["ray"] = viewing::ray_json(*r);
            if (a->json) {
                std::cout << j.dump() << "\n";
                return;
            }
            std::cout << "pixel (" << display_number(c[0]) << ", " << display_number(c[1]) << ") -> ndc ("
                      << display_number(ndc.x) << ", " << display_number(ndc.y) << ")\n";
            std::cout << "world ray: origin " << triple(r->origin) << " (on the near plane), direction " << triple(r->direction)
                      << "\n";
        });
    }
    // ---- vanish ----
    {
        struct Args : ViewArgs { std::vector<std::string> dir, normal; };
        auto a = std::make_shared<Args>();
        CLI::App* s = app.add_subcommand(
            "vanish",
            "the vanishing point of a world direction DX DY DZ under P V (where every line with that direction meets in the "
            "picture; \"at infinity\" when it is parallel to the image plane), or with --horizon NX NY NZ the horizon line of "
            "the planes with that normal. In NDC, and in pixels with --viewport. --json: the direction or normal, "
            "\"vanishing\" {at_infinity, behind, homogeneous, ndc, pixel, ndc_direction, pixel_direction} or \"horizon\" "
            "{at_infinity, ndc, pixel: {a, b, c, point, direction}, a x + b y + c = 0}");
        add_view_options(s, *a, false);
        s->add_option("DIRECTION", a->dir, "DX DY DZ: the world direction of the lines");
        s->add_option("--horizon", a->normal, "NX NY NZ: the normal of the planes whose horizon to draw (instead of DX DY DZ)")
            ->expected(3)
            ->allow_extra_args(false);
        s->callback([a] {
            const std::string cmd = "vanish";
            const bool hz = !a->normal.empty();
            if (hz && !a->dir.empty()) {
                bad(cmd, "give DX DY DZ (a vanishing point) or --horizon NX NY NZ (a horizon), not both");
                return;
            }
            if (!hz && a->dir.size() != 3) {
                bad(cmd, "DIRECTION: expected DX DY DZ (3 values), got " + std::to_string(a->dir.size()) +
                             " (or --horizon NX NY NZ for a horizon)");
                return;
            }
            Mat4 proj, view;
            std::optional<viewing::Viewport> vp;
            std::vector<double> v;
            if (!matrix_arg(cmd, "--proj", a->proj, proj) || !matrix_arg(cmd, "--view", a->view, view)) return;
            if (!a->viewport.empty()) {
                viewing::Viewport w;
                if (!viewport_arg(cmd, a->viewport, w)) return;
                vp = w;
            }
            if (hz ? !numbers_arg(cmd, a->normal, {"--horizon NX", "--horizon NY", "--horizon NZ"}, v)
                   : !numbers_arg(cmd, a->dir, {"DX", "DY", "DZ"}, v))
                return;
            const Mat4 pv = proj * view;
            json j;
            j["view"] = matrix_rows_json(view);
            j["projection"] = matrix_rows_json(proj);
            j["viewport"] = vp ? viewing::viewport_json(*vp) : json(nullptr);
            const Vec3 d(v[0], v[1], v[2]);
            if (hz) {
                auto h = viewing::horizon(d, pv, vp);
                if (!h) {
                    bad(cmd, "--horizon: " + h.error());
                    return;
                }
                j["normal"] = vec_json(v);
                j["horizon"] = viewing::horizon_json(*h);
                if (a->json) {
                    std::cout << j.dump() << "\n";
                    return;
                }
                if (h->at_infinity) {
                    std::cout << "horizon of the planes with normal " << triple(d)
                              << ": at infinity (the planes are parallel to the image plane, or the view is orthographic)\n";
                    return;
                }
                auto line = [](const viewing::Line2& l) {
                    return "a x + b y + c = 0 with (a, b, c) = " + triple(Vec3(l.a, l.b, l.c)) + ", through " + pair(l.point) +
                           ", along " + pair(l.direction);
                };
                std::cout << "horizon of the planes with normal " << triple(d) << "\n  ndc:    " << line(h->ndc) << "\n";
                if (vp) std::cout << "  pixels: " << line(h->pixel) << "\n";
                return;
            }
            auto r = viewing::vanishing_point(d, pv, vp);
            if (!r) {
                bad(cmd, "DX DY DZ: " + r.error());
                return;
            }
            j["direction"] = vec_json(v);
            j["vanishing"] = viewing::vanishing_json(*r);
            if (a->json) {
                std::cout << j.dump() << "\n";
                return;
            }
            const Vec4 hh = r->homogeneous;
            std::cout << "direction " << triple(d) << " -> P V (d, 0) = (" << display_number(hh.x) << ", " << display_number(hh.y)
                      << ", " << display_number(hh.z) << ", " << display_number(hh.w) << ")\n";
            if (r->at_infinity) {
                std::cout << "vanishing point: at infinity (the direction is parallel to the image plane: its lines stay "
                             "parallel in the picture), along "
                          << pair(r->ndc_direction) << " in NDC" << (vp ? ", " + pair(r->pixel_direction) + " in pixels" : "")
                          << "\n";
                return;
            }
            std::cout << "vanishing point: ndc " << pair(r->ndc) << (vp ? ", pixel " + pair(r->pixel) : "") << "\n";
            if (r->behind)
                std::cout << "note: the direction points behind the camera: this is also the vanishing point of the opposite "
                             "direction\n";
        });
    }
}
