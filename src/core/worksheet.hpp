// worksheet.hpp — the worksheet model: load + validate a worksheet JSON file (with line numbers),
// and instantiate one variant (texts substituted, answers evaluated by the core) as JSON for the player.
//
// Pure C++ (no exceptions: json::parse(text, nullptr, false)); the same code runs natively and in wasm.
// The schema is documented with a complete example in worksheets/README.md.
//
// Section index
//   1. Model (Worksheet, Step, Mistake, Tolerance)
//   2. Loading and schema validation (errors as line + message)
//   3. Instantiation of a variant (JSON for the player)
//   4. String-in / string-out API for the wasm bindings (ws_* functions, see also checker.hpp)
//
// ---- The binding surface (all JSON strings; step indices are 0-based; variant >= 1) ----------
//   ws_load(text)                         -> {"ok":true,"id":"composition","title":"…","section":"…","steps":7}
//                                            or {"ok":false,"errors":[{"line":12,"message":"…"}]}
//   ws_instantiate(text, variant)         -> the variant below, or {"ok":false,"errors":[…]}
//   ws_check(text, variant, step, answer) -> see checker.hpp
//   ws_hints(text, variant, step)         -> {"ok":true,"hints":["…","…"]}
//   ws_solution(text, variant, step)      -> see checker.hpp
//
// ws_instantiate sample (composition worksheet, variant 1), abridged:
// {
//   "ok": true, "id": "composition", "title": "Composition: order matters", "section": "Lecture 1, §4",
//   "variant": 1, "params": {"sx": 2, "sy": 2, "tx": 3, "ty": 1},
//   "intro": [{"text": "…"}],
//   "hint_after": 2, "solution_after": 3,          // offer hints after 2 wrong attempts, solution after 3
//   "steps": [
//     {"index": 0, "id": "ts", "kind": "matrix", "title": "Scale, then translate",
//      "prompt": [{"text": "Let S = "},
//                 {"matrix": [[2,0,0],[0,2,0],[0,0,1]], "label": "S", "mathml": "<math>…</math>"},
//                 {"text": " … Write the single 3×3 matrix that first scales by (2, 2), then translates by (3, 1)."}],
//      "prompt_text": "Let S = [2 0 0; 0 2 0; 0 0 1] …",      // plain fallback (printing, screen readers)
//      "size": 3,                       // matrix steps: rows = cols = size (3; 4 later)
//      "accept": ["matrix", "expression"],   // answer forms the player may offer ("solve it another way")
//      "projective": false,             // true: answers equal up to a non-zero scale are accepted
//      "hints": 3,                      // number of hints available (texts via ws_hints)
//      "figure": {"figure": "compose", "first": "S(2,2)", "then": "T(3,1)"},   // optional, params substituted
//      "tries": ["…"]},                 // explore steps: "try this" prompts
//     {"index": 3, "kind": "point", "dims": 2, "homogeneous": false, "from": [1,1], …},
//     {"index": 4, "kind": "choice", "multiple": false,
//      "options": [{"id": "rigid", "label": [{"text": "rigid"}], "label_text": "rigid"}, …]},
//     {"index": 5, "kind": "manipulate", "figure": {"figure": "manipulate", "start": "I"},
//      "target_matrix": [[…]]},         // manipulate: the target to draw as a ghost
//     {"index": 6, "kind": "ifs", "figure": {"figure": "ifs-target", "target": "sierpinski"},
//      "target_maps": [[[…]]], "min_maps": 3, "max_maps": 3, "threshold": 0.85}
//   ]
// }
// The reference answers are NOT in the instantiate output (ws_solution gives them on request).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "result.hpp"
#include "transform2d.hpp"
#include "variant.hpp"

namespace tl::ws {

// ---- 1. Model --------------------------------------------------------------------------------
enum class StepKind { Explore, Matrix, Expression, Point, Choice, Manipulate, Ifs };
std::string kind_name(StepKind k);                    // "explore", "matrix", …
bool parse_kind(const std::string& s, StepKind& out);  // false when unknown

// Tolerance of a numeric comparison: |given - expected| <= abs + rel * |expected| (per cell).
struct Tolerance {
    double abs = 1e-3;
    double rel = 1e-3;
};
Tolerance default_tolerance(StepKind k);              // manipulate is looser (0.05 / 0.02)

// A common mistake the author expects. Built-in ids (see checker.hpp: mistake_ids()) are generated
// from the reference answer when "answer" is empty; any other id needs "answer" and "message".
struct Mistake {
    std::string id;                  // e.g. "reversed_order", or a custom id such as "forgot_center"
    std::string answer;              // optional: the wrong answer as an expression (params allowed)
    std::string message;             // optional: message shown (built-in ids have their own)
    int line = 0;                    // line in the file
};

// How a step states its answer (never as typed numbers).
struct AnswerSpec {
    std::string expr;                // "T(tx,ty) S(sx,sy)": a transform (matrix/expression/manipulate)
    std::string inverse_of;          // "inverse": "T(tx,ty)": the inverse of a transform
    std::vector<std::string> solve_from, solve_to;  // "solve": {"from": [[x,y],…], "to": […]} (3 affine / 4 projective), each coordinate an arithmetic string or number
    std::string apply;               // point steps: "apply": EXPR, with "to": [x, y] or [x, y, w]
    std::vector<std::string> apply_to;
    std::string classify;            // choice: "classify": EXPR -> option id = class name
    std::string preserves;           // choice (multiple): "preserves": EXPR -> option ids = preserved properties
    std::string invertible;          // choice: "invertible": EXPR -> "yes" / "no"
    std::vector<std::string> correct;  // choice about a concept: the ids of the right options
    std::vector<std::string> factors;  // optional explicit factors of a product, leftmost first
    std::vector<std::string> ifs_maps;  // ifs: the target maps, each an expression
    int line = 0;                    // line of "answer"
};

struct ChoiceOption {
    std::string id;                  // stable id ("rigid", "yes", "a")
    std::string label;               // text with {{params}} / {{matrix: …}}
    std::string feedback;            // optional message when this wrong option is chosen
};

struct Step {
    std::string id;                  // optional stable id (defaults to "step-N")
    StepKind kind = StepKind::Explore;
    std::string title;               // short title for the step list
    std::string prompt;              // text with {{params}}, {{= arithmetic}}, {{matrix: EXPR}}, {{expr: EXPR}}
    std::vector<std::string> hints;  // progressive hints, same text syntax
    std::vector<std::string> tries;  // explore: "try this" prompts
    std::string explanation;         // shown after the step is solved (optional)
    nlohmann::json figure;           // optional figure setup: {"figure": "compose", …}; strings substituted
    AnswerSpec answer;               // absent for explore
    std::vector<std::string> accept; // answer forms: "matrix", "expression" (matrix/expression/manipulate steps)
    bool projective = false;         // up-to-scale equality
    bool multiple = false;           // choice: several options may be right
    bool homogeneous = false;        // point: the student gives (x, y, w)
    int size = 3;                    // matrix size (3; 4 reserved)
    Tolerance tol;                   // per step (defaults by kind)
    std::vector<ChoiceOption> options;
    std::vector<Mistake> mistakes;   // expected mistakes (validated: each must be diagnosed as itself)
    std::string other_way;           // text shown after solving: the other technique
    double threshold = 0.85;         // ifs: coverage overlap (IoU) needed
    int min_maps = 1, max_maps = 8;  // ifs: how many maps the student may give
    int line = 0;                    // line of the step's '{'
};

struct Worksheet {
    std::string id;                  // file id: [a-z0-9-]+, e.g. "composition"
    std::string title;
    std::string section;             // lecture section it follows
    std::string intro;               // text shown above the steps
    int hint_after = 2;              // offer hints after this many wrong attempts
    int solution_after = 3;          // offer the worked solution after this many
    std::vector<ParamSpec> params;
    std::vector<Constraint> constraints;
    std::vector<Step> steps;
    std::string file;                // file name, for messages (set by the caller)
};

// ---- 2. Loading ------------------------------------------------------------------------------
struct Problem {
    int line = 0;                    // 1-based line in the file (0 when unknown)
    std::string message;             // what is wrong and where ("steps[2].answer: …")
};

struct Loaded {
    bool ok() const { return problems.empty(); }
    Worksheet ws;                    // valid only when ok()
    std::vector<Problem> problems;   // every schema problem found (not only the first)
};

// Parse and check the schema (types, required fields, kinds, param specs, known mistake ids).
// Does not evaluate answers: see validate_worksheet (checker.hpp) for the deep checks.
Loaded load_worksheet(const std::string& json_text);

// The line of a JSON pointer ("/steps/2/answer") in the text: a light scan that tracks the
// structure (strings, objects, arrays) without a second parser. 0 when not found.
int line_of(const std::string& json_text, const std::string& pointer);

// ---- 3. Instantiation ------------------------------------------------------------------------
// A rendered text: segments of plain text and matrices.
nlohmann::json render_text(const std::string& text, const Params& params, std::string* error = nullptr);
std::string mathml_matrix(const std::vector<std::vector<double>>& rows);  // <math><mrow><mo>[</mo><mtable>…
std::vector<std::vector<double>> matrix_rows(const Mat3& m);               // rows as printed
// "T((-3),1)" -> "T(-3, 1)": a substituted expression tidied for display (a parenthesized negative
// number after '(', ',' or ' ' is shown bare; a space after every comma). Used by render_text and the checker.
std::string tidy_expr(const std::string& e);

// Every param of variant `variant` (1 = lecture numbers).
Result<Params> variant_params(const Worksheet& ws, std::uint32_t variant);

// The variant as JSON for the player (sample in the header comment). {"ok":false,"errors":[…]} on failure.
nlohmann::json instantiate(const Worksheet& ws, std::uint32_t variant);

// Hints of one step with params substituted: {"ok":true,"hints":[…]} (each hint rendered as a
// plain string in "hints" and as segments in "hint_segments").
nlohmann::json hints(const Worksheet& ws, std::uint32_t variant, int step);

// ---- 4. String API for bindings (parse the worksheet text on every call; files are small) ----
std::string ws_load(const std::string& json_text);
std::string ws_instantiate(const std::string& json_text, std::uint32_t variant);
std::string ws_hints(const std::string& json_text, std::uint32_t variant, int step);

}  // namespace tl::ws
