// cmd_rotation.cpp — `transformlab rotation EXPR [--json]`: one 3D rotation in every representation (the
// matrix, the quaternion (w, x, y, z), axis and angle, the rotation vector, the Euler angles of the 12
// orders, gimbal lock). --json prints rotation_json (src/core/rotation/rotation_report.hpp). EXPR is a 3D
// transform expression; one that is not a rotation about the origin is bad input (exit 2) with the reason.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "display.hpp"
#include "expr.hpp"
#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "rotation/rotation_report.hpp"

namespace {

void bad(const std::string& msg) {
    std::cerr << "transformlab rotation: " << msg << "\n";
    tl::cli::exit_code() = tl::cli::kBadInput;
}

std::string triple(double a, double b, double c) {
    return "(" + tl::display_number(a) + ", " + tl::display_number(b) + ", " + tl::display_number(c) + ")";
}

void print_rotation(const std::string& expr, const tl::Mat3& r) {
    using namespace tl;
    std::cout << expr << "\n" << display_matrix(r, "  ");
    const Quat q = quat_from_matrix(r);
    std::cout << "quaternion (w, x, y, z): (" << display_number(q.w) << ", " << display_number(q.x) << ", "
              << display_number(q.y) << ", " << display_number(q.z) << ")   (-q is the same rotation)\n";
    const AxisAngle aa = log_map(r);
    if (aa.at_zero)
        std::cout << "axis and angle: 0 degrees (the identity: any axis)\n";
    else
        std::cout << "axis and angle: " << triple(aa.axis.x, aa.axis.y, aa.axis.z) << ", " << display_number(aa.angle_deg)
                  << " degrees" << (aa.at_pi ? " (a half turn: the axis and its opposite are the same rotation)" : "")
                  << "\n";
    const Vec3 rv = aa.rotation_vector_deg;
    std::cout << "rotation vector (degrees): " << triple(rv.x, rv.y, rv.z) << "\n";
    std::cout << "Euler angles (a, b, c) in degrees, intrinsic: XYZ is Rx(a) Ry(b) Rz(c)\n"
                 "  (lower case orders are extrinsic: xyz (a, b, c) = ZYX (c, b, a); --json lists all 24)\n";
    std::string locked;
    for (const EulerOrder& o : all_euler_orders()) {
        if (!o.intrinsic) continue;
        const EulerSolution s = matrix_to_euler(r, o);
        const std::string name = o.name();
        std::cout << "  " << name << "  " << triple(s.angles[0], s.angles[1], s.angles[2]);
        if (s.gimbal_lock) {
            const std::string rel = std::string("a ") + (s.lock_sign < 0 ? "-" : "+") + " c = " + display_number(s.lock_sum);
            std::cout << "  gimbal lock: only " << rel << " is determined (shown with c = 0)";
            locked += (locked.empty() ? "" : ", ") + name + " (" + rel + ")";
        } else if (s.has_second) {
            std::cout << "  or " << triple(s.second[0], s.second[1], s.second[2]);
        }
        std::cout << "\n";
    }
    std::cout << "gimbal lock: " << (locked.empty() ? "none of the 12 orders" : locked) << "\n";
}

}  // namespace

void tl::cli::register_rotation_commands(CLI::App& app) {
    struct Args { std::string expr; bool json = false; double tol = kTol; };
    auto a = std::make_shared<Args>();
    CLI::App* s = app.add_subcommand("rotation", "a 3D rotation in every representation: matrix, quaternion, axis-angle, rotation vector, Euler angles, gimbal lock");
    s->add_option("EXPR", a->expr, "3D transform expression, e.g. \"Rz(90) Rx(30)\" (rightmost applied first)")->required();
    s->add_flag("--json", a->json, "machine-readable output");
    s->add_option("--tol", a->tol, "how far from a rotation (orthonormal, det 1, no translation) the matrix may be (default 1e-9)");
    s->callback([a] {
        if (!(a->tol >= 0 && a->tol < 1)) {
            bad("--tol must be between 0 and 1");
            return;
        }
        auto m = eval_transform3d(a->expr);
        if (!m) {
            bad("bad expression: " + m.error());
            if (m.column() >= 1)
                std::cerr << "  " << a->expr << "\n  " << std::string(static_cast<size_t>(m.column() - 1), ' ') << "^\n";
            return;
        }
        auto r = rotation_part(*m, a->tol);
        if (!r) {
            bad(display_quoted(a->expr) + " is " + r.error());
            return;
        }
        if (a->json)
            std::cout << rotation_json(*r) << "\n";
        else
            print_rotation(a->expr, *r);
    });
}
