// policy.hpp — what a student may use in an answer, decided by the core (answer.hpp: AnswerPolicy).
//
// A step that asks to invert, multiply out or write the single matrix must not accept what would do
// the work: inv(T(3,1)) for "write the inverse of T(3,1)", T(3,1) S(2,2) for "write the single 3x3
// matrix", R(90,1,1) for "multiply it out". Such an answer is refused with the reason — it is not a
// wrong answer and does not count as an attempt.
//
// Defaults by the step's verb (a file may state "answer_policy" instead):
//   matrix step, answer "expr"     numbers       (multiply out / write the matrix)
//   answer "inverse"               forbid inv, negative_power   (compute the inverse)
//   matrix step, answer "solve"    expression    (composing primitives is the second technique)
//   expression step                expression
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

struct Reference;

struct Refusal {
    std::string rule;                // "numbers", "forbid", "allow"
    std::string item;                // the forbidden (or not allowed) item: "inv", "centre", "R", …
    std::string message;             // for the student: why, and what to write instead
    int column = -1;                 // where in the expression (1-based), -1 for the whole answer
};

AnswerPolicy default_policy(const Step& step);
nlohmann::json policy_json(const AnswerPolicy& p);    // "numbers" | {"mode": "expression", "forbid": […]}

// An answer given as an expression, checked against the step's policy. nullopt: allowed.
std::optional<Refusal> refuse_expression(const Step& step, const Expr& answer);

// The shortcuts a step's policy must refuse, for the validator: the step's own "shortcuts" and those
// made from its answer (its expression where numbers are asked, inv(X) and X^-1 for an inverse),
// parameters substituted.
std::vector<Expr> shortcut_answers(const Step& step, const Params& params);

}  // namespace tl::ws
