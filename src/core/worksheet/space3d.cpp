// space3d.cpp — install_3d(): the 3D engine's entry points put into the hook (space3d.hpp), and the
// kind-specific fields of a 3D step in the player's JSON. The only file the 2D side names that pulls in the
// 3D engine, so only a program that calls install_3d() links it.
#include "worksheet/space3d.hpp"

#include "worksheet/engine3d.hpp"
#include "worksheet/lang3d.hpp"
#include "worksheet/policy.hpp"

namespace tl::ws {
using nlohmann::json;

namespace {

Result<std::vector<std::vector<double>>> matrix_rows3d(const Expr& e) {
    auto m = d3::eval3(e, Params{});
    if (!m) return Result<std::vector<std::vector<double>>>(m.err());
    return d3::rows_of(*m, 4);
}

// What the player needs to show a 3D step (instantiate, render.cpp): no answers.
//   matrix-like: "size" 4 | 3, "accept", "policy", "projective" (+ "target_matrix" for manipulate)
//   point: "dims" 3, "homogeneous", "from" [x, y, z(, w)]
//   quaternion / euler / axis_angle / number: "cells": the labels of the cells the student fills
//     (["w","x","y","z"], the three angles, ["axis x","axis y","axis z","angle"] or ["r_x","r_y","r_z"], ["angle"]);
//     euler adds "order" ("XYZ"), a quaternion slerp step "slerp": true and "t".
void step_fields(const Step& s, const Params& p, json& j, std::string& err) {
    j["space"] = "3d";
    switch (s.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate:
            j["size"] = s.size;
            j["accept"] = s.accept;
            j["policy"] = policy_json(s.policy);
            j["projective"] = s.projective;
            if (const auto* t = std::get_if<TransformAnswer>(&s.answer); t && s.kind == StepKind::Manipulate) {
                auto m = d3::eval3(t->expr, p);
                if (m) j["target_matrix"] = d3::rows_of(*m, s.size);
                else if (err.empty()) err = m.error();
            }
            break;
        case StepKind::Point: {
            j["homogeneous"] = s.homogeneous;
            j["dims"] = 3;
            json from = json::array();
            if (const auto* im = std::get_if<ImageAnswer>(&s.answer))
                for (const auto& c : im->to) {
                    auto v = evaluate(c, p);
                    if (v) from.push_back(*v);
                    else if (err.empty()) err = "\"to\": " + v.error();
                }
            j["from"] = from;
            j["cells"] = d3::cell_labels(s);
            break;
        }
        case StepKind::Quaternion:
        case StepKind::Euler:
        case StepKind::AxisAngle:
        case StepKind::Number:
            j["cells"] = d3::cell_labels(s);
            if (const auto* e = std::get_if<EulerAnswer>(&s.answer)) j["order"] = e->order;
            if (const auto* q = std::get_if<QuaternionAnswer>(&s.answer); q && q->slerp_to) {
                j["slerp"] = true;
                auto t = evaluate(q->t, p);
                if (t) j["t"] = *t;
                else if (err.empty()) err = "\"t\": " + t.error();
            }
            break;
        default: break;
    }
}

const Engine3d kEngine{
    &d3::dimension_problem, &d3::check3d, &matrix_rows3d, &step_fields, &d3::solution3d, &d3::validate3d,
};

}  // namespace

void install_3d() { set_engine3d(&kEngine); }

}  // namespace tl::ws
