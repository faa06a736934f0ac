// variant.hpp — seeded parameter generator for randomized worksheet variants.
//
// A worksheet declares parameters ("params" in the JSON, see worksheets/README.md):
//   {"name": "tx", "lecture": 3, "min": -4, "max": 4, "step": 1, "nonzero": true}   range with a step
//   {"name": "a",  "lecture": 45, "choices": [30, 45, 60, 90, 120]}                   choice list
//   {"name": "mx", "expr": "-tx"}                                                   derived (evaluated)
// plus worksheet-level constraints ("constraints": ["sx != sy", "tx + ty > 0"]).
//
// Variant numbers: variant 1 is the lecture's own numbers (each param's "lecture" value; a param
// without one takes its first allowed value). Variant N >= 2 draws every param from a splitmix64
// stream seeded by (worksheet id, N), integer arithmetic only, so native and wasm give the same
// numbers. A draw that breaks a constraint (or equals variant 1 exactly) is redrawn, up to 200 times.
//
// Section index
//   1. Parameter specs
//   2. Generation
//   3. Substitution of parameters into texts and expressions
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "expr.hpp"
#include "result.hpp"

namespace tl::ws {

// ---- 1. Parameter specs ---------------------------------------------------------------------
struct ParamSpec {
    std::string name;                 // identifier: [a-z][a-z0-9_]*, not a reserved word of the expression language
    bool has_lecture = false;         // a "lecture" value is given (variant 1)
    double lecture = 0;               // the lecture's number
    bool is_range = false;            // min/max/step given
    double min = 0, max = 0, step = 1;  // range: values min, min+step, ..., <= max
    std::vector<double> choices;      // choice list (when not a range and not derived)
    std::string expr;                 // derived parameter: arithmetic over earlier params (eval_number)
    bool nonzero = false;             // reject 0
    bool positive = false;            // reject <= 0
    std::vector<double> exclude;      // values to reject
    int line = 0;                     // line in the worksheet file (for messages)
};

// A constraint "LHS op RHS" with op one of == != < <= > >= ; both sides arithmetic over params.
struct Constraint {
    std::string text;                 // e.g. "sx != sy"
    int line = 0;                     // line in the worksheet file
};

using Params = tl::Params;  // name -> value, one variant (expr.hpp)

// ---- 2. Generation --------------------------------------------------------------------------
// The values of one variant (variant >= 1; 1 = the lecture's numbers). `salt` is the worksheet id
// so two worksheets with the same variant number differ. Error when the constraints cannot be met.
Result<Params> generate_params(const std::vector<ParamSpec>& specs, const std::vector<Constraint>& constraints,
                               std::uint32_t variant, const std::string& salt = "",
                               int* failed_constraint = nullptr);   // the index of the last constraint that failed

// Number of distinct values a free (non-derived) parameter can take (1 for a fixed value).
std::size_t value_count(const ParamSpec& spec);

// Evaluate one constraint under the given values: ok(true/false), or an error naming what is wrong.
Result<bool> eval_constraint(const std::string& text, const Params& params);

// Check a spec list without generating (names, ranges, duplicates, reserved words): "" or a message.
std::string check_spec(const ParamSpec& spec, const Params& earlier);

// splitmix64 step: the generator used for variants (exposed for tests).
std::uint64_t splitmix64(std::uint64_t& state);

// ---- 3. Substitution --------------------------------------------------------------------------
// Texts: "{{tx}}" -> "3"; "{{= 2*tx}}" -> evaluated number. Matrices "{{matrix: EXPR}}" are left to
// the worksheet layer (they become MathML segments). Unknown names are reported as errors.
Result<std::string> substitute_text(const std::string& text, const Params& params);

// Arithmetic over the params ("2*tx + 1"): parsed with the params as slots, evaluated on the tree.
Result<double> eval_over(const std::string& text, const Params& values);

// Words reserved by the expression language (T, R, S, pi, sqrt, cos, rad, inv, ...).
bool is_reserved_name(const std::string& name);

}  // namespace tl::ws
