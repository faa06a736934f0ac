// reference.cpp — reference answers: one case per kind of answer (see reference.hpp).
#include "worksheet/reference.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

#include "transform2d.hpp"
#include "worksheet/mistakes.hpp"

namespace tl::ws {

Result<double> eval_param_number(const NumExpr& n, const Params& params) {
    auto v = evaluate(n, params);
    if (!v) return Result<double>::fail(v.code(), "\"" + print(n) + "\": " + v.error());
    return v;
}

Result<Mat3> eval_param_transform(const Expr& e, const Params& params, Expr* substituted) {
    auto s = substitute(e, params);
    if (!s) return Result<Mat3>(s.err());
    if (substituted) *substituted = *s;
    auto m = evaluate(*s);
    if (!m) return Result<Mat3>::fail(m.code(), "\"" + print(*s) + "\": " + m.error());
    return m;
}

namespace {

using R = Result<Reference>;

// The factors of the reference (explicit ones when the step lists them), substituted and evaluated.
Result<void> set_factors(Reference& ref, const std::vector<Expr>& fs, const Params& p, const char* what = "factors") {
    ref.factors.clear();
    ref.factor_matrices.clear();
    for (const auto& f : fs) {
        Expr sub;
        auto m = eval_param_transform(f, p, &sub);
        if (!m) return Result<void>::fail(m.code(), std::string(what) + ": " + m.error());
        ref.factors.push_back(std::move(sub));
        ref.factor_matrices.push_back(*m);
    }
    return {};
}

Result<std::vector<Vec2>> points(const std::vector<NumExpr>& c, const Params& p, const char* what) {
    std::vector<Vec2> out;
    for (std::size_t k = 0; k + 1 < c.size(); k += 2) {
        auto x = eval_param_number(c[k], p), y = eval_param_number(c[k + 1], p);
        if (!x) return Result<std::vector<Vec2>>::fail(x.code(), std::string(what) + ": " + x.error());
        if (!y) return Result<std::vector<Vec2>>::fail(y.code(), std::string(what) + ": " + y.error());
        out.emplace_back(*x, *y);
    }
    return out;
}

R transform_ref(const Step& step, const Expr& e, const Params& p, Reference::How how) {
    Reference ref;
    ref.how = how;
    Expr sub;
    auto m = eval_param_transform(e, p, &sub);
    if (!m) return R(m.err());
    ref.matrix = *m;
    ref.expr = sub;
    auto f = set_factors(ref, step.factors.empty() ? factors(e) : step.factors, p);
    if (!f) return R(f.err());
    return ref;
}

}  // namespace

Result<Reference> reference_answer(const Step& step, const Params& params) {
    return std::visit(
        [&](const auto& a) -> R {
            using A = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<A, TransformAnswer>) {
                return transform_ref(step, a.expr, params, Reference::Transform);
            } else if constexpr (std::is_same_v<A, InverseAnswer>) {
                Reference ref;
                ref.how = Reference::Inverse;
                Expr sub;
                auto m = eval_param_transform(a.of, params, &sub);
                if (!m) return R(m.err());
                auto inv = inverse(*m);
                if (!inv) return R::fail(Errc::Singular, "the inverse of " + print(sub) + " does not exist: " + inv.error());
                ref.matrix = *inv;
                // (A B)^-1 = B^-1 A^-1: the factors of the inverse are the inverted factors, reversed
                // (written with primitives, so the reference obeys the step's policy: no inv, no ^-1)
                std::vector<Expr> fs = step.factors;
                if (fs.empty())
                    for (const auto& f : factors(sub)) fs.insert(fs.begin(), inverse_primitive(f));
                auto f = set_factors(ref, fs, params);
                if (!f) return R(f.err());
                ref.expr = product_of(ref.factors);
                return ref;
            } else if constexpr (std::is_same_v<A, SolveAnswer>) {
                Reference ref;
                ref.how = Reference::Solve;
                auto from = points(a.from, params, "solve.from");
                if (!from) return R(from.err());
                auto to = points(a.to, params, "solve.to");
                if (!to) return R(to.err());
                ref.solve_from = *from;
                ref.solve_to = *to;
                if (from->size() == 3) {
                    std::array<PointPair, 3> pp;
                    for (std::size_t k = 0; k < 3; ++k) pp[k] = {(*from)[k], (*to)[k]};
                    auto m = solve_affine(pp);
                    if (!m) return R::fail(m.code(), "solve: " + m.error());
                    ref.matrix = *m;
                } else if (from->size() == 4) {
                    std::array<PointPair, 4> pp;
                    for (std::size_t k = 0; k < 4; ++k) pp[k] = {(*from)[k], (*to)[k]};
                    auto m = solve_projective(pp);
                    if (!m) return R::fail(m.code(), "solve: " + m.error());
                    ref.matrix = *m;
                } else {
                    return R::fail("solve needs 3 or 4 point pairs");
                }
                if (!step.factors.empty()) {
                    auto f = set_factors(ref, step.factors, params);
                    if (!f) return R(f.err());
                    ref.expr = product_of(ref.factors);
                }
                return ref;
            } else if constexpr (std::is_same_v<A, ImageAnswer>) {
                auto r = transform_ref(step, a.by, params, Reference::Image);
                if (!r) return r;
                Reference ref = *r;
                std::vector<double> c;
                for (const auto& s : a.to) {
                    auto v = eval_param_number(s, params);
                    if (!v) return R::fail(v.code(), "\"to\": " + v.error());
                    c.push_back(*v);
                }
                ref.from = Vec3(c[0], c[1], c.size() > 2 ? c[2] : 1.0);
                ref.point = ref.matrix * ref.from;
                return ref;
            } else if constexpr (std::is_same_v<A, ClassAnswer>) {
                Reference ref;
                Expr sub;
                auto m = eval_param_transform(a.of, params, &sub);
                if (!m) return R(m.err());
                ref.matrix = *m;
                ref.expr = sub;
                if (a.what == ClassAnswer::Class) {
                    ref.how = Reference::Classify;
                    ref.choice = {kind_name(classify(*m).kind)};
                } else if (a.what == ClassAnswer::Preserves) {
                    ref.how = Reference::Preserves;
                    for (const auto& prop : classify(*m).preserves)
                        for (const auto& op : step.options)
                            if (op.id == prop) ref.choice.push_back(prop);
                } else {
                    ref.how = Reference::Invertible;
                    ref.choice = {inverse(*m).ok() ? "yes" : "no"};
                }
                std::sort(ref.choice.begin(), ref.choice.end());
                return ref;
            } else if constexpr (std::is_same_v<A, ChoiceAnswer>) {
                Reference ref;
                ref.how = Reference::Correct;
                ref.choice = a.correct;
                std::sort(ref.choice.begin(), ref.choice.end());
                return ref;
            } else if constexpr (std::is_same_v<A, IfsAnswer>) {
                Reference ref;
                ref.how = Reference::Maps;
                auto f = set_factors(ref, a.maps, params, "maps");
                if (!f) return R(f.err());
                ref.ifs_maps = ref.factor_matrices;
                return ref;
            } else {
                return R::fail("this step has no answer");
            }
        },
        step.answer);
}

}  // namespace tl::ws
