// model.hpp — the worksheet model, and loading a worksheet file with its schema checked (every
// problem with its line). Every expression in the file is parsed here, once, into a syntax tree with
// parameter slots (answer.hpp); a file whose expressions do not parse does not load.
//
// Pure C++ (no exceptions: json::parse(text, nullptr, false)); the same code runs natively and in wasm.
// The schema is documented with a complete example in worksheets/README.md.
//
// Section index
//   1. Model (Worksheet, Step, Mistake, Tolerance)
//   2. Loading and schema validation (problems as line + message)
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "answer.hpp"
#include "expr.hpp"
#include "result.hpp"
#include "transform2d.hpp"
#include "variant.hpp"

namespace tl::ws {

// ---- 1. Model --------------------------------------------------------------------------------
enum class StepKind { Explore, Matrix, Expression, Point, Choice, Manipulate, Ifs,
                      Quaternion, Euler, AxisAngle, Number };   // the last four: 3D sheets only
std::string kind_name(StepKind k);                    // "explore", "matrix", …
bool parse_kind(const std::string& s, StepKind& out);  // false when unknown

// Tolerance of a numeric comparison: |given - expected| <= abs + rel * |expected| (per cell).
struct Tolerance {
    double abs = 1e-3;
    double rel = 1e-3;
};
Tolerance default_tolerance(StepKind k);              // manipulate is looser (0.05 / 0.02)

// A common mistake the author expects. Built-in ids (mistakes.hpp: mistake_ids()) are generated
// from the reference answer when "answer" is absent; any other id needs "answer" and "message".
struct Mistake {
    std::string id;                  // e.g. "reversed_order", or a custom id such as "forgot_center"
    std::optional<Expr> answer;      // the wrong answer as an expression (parameter slots allowed)
    std::string message;             // message shown (built-in ids have their own)
    int line = 0;                    // line in the file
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
    nlohmann::json figure;           // optional figure setup: {"figure": "compose", …}; expressions substituted
    Answer answer;                   // how the core computes the answer (monostate for explore)
    int answer_line = 0;             // line of "answer"
    std::vector<Expr> factors;       // optional explicit factors of a product, leftmost first
    AnswerPolicy policy;             // what a student may use (policy.hpp: defaults by the step's verb)
    std::vector<Expr> shortcuts;     // answers that do the work for the student: validate checks they are refused
    std::vector<std::string> accept; // answer forms: "matrix", "expression" (matrix/expression/manipulate steps)
    bool projective = false;         // up-to-scale equality
    bool multiple = false;           // choice: several options may be right
    bool homogeneous = false;        // point: the student gives (x, y, w) (3D: x, y, z, w)
    int size = 3;                    // matrix size: 3 (2D; in 3D the linear part) or 4 (3D, the default there)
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
    bool lecture_numbers = false;    // variant 1 really is the slides' own numbers (the player says so)
    bool space3d = false;            // "space": "3d": every expression is 3D (checked by the 3D engine, space3d.hpp)
    std::vector<ParamSpec> params;
    std::vector<Constraint> constraints;
    std::vector<Step> steps;
    std::string file;                // file name, for messages (set by the caller)
};

// The parameter names of a worksheet (the slots its expressions may use).
ParseOptions param_slots(const Worksheet& ws);

// ---- 2. Loading ------------------------------------------------------------------------------
struct Problem {
    int line = 0;                    // 1-based line in the file (0 when unknown)
    std::string message;             // what is wrong ("steps[2].answer: …", "the factors commute")
    std::vector<int> variants;       // the variants it happens in (empty: not about a variant)
    std::string where;               // the step it is about, e.g. "step 2 (\"ts\"), " (may be empty)
};
// where + "variant 2: " / "variants 2, 5: " + message: how the CLI and the page print a problem.
std::string problem_text(const Problem& p);

struct Loaded {
    bool ok() const { return problems.empty(); }
    Worksheet ws;                    // valid only when ok()
    std::vector<Problem> problems;   // every schema problem found (not only the first)
};

// Parse and check the schema (types, required fields, kinds, param specs, known mistake ids, every
// expression parses). Does not evaluate answers: see validate_worksheet (validate.hpp) for that.
Loaded load_worksheet(const std::string& json_text);

// The line of a JSON pointer ("/steps/2/answer") in the text: a light scan that tracks the
// structure (strings, objects, arrays) without a second parser. 0 when not found.
int line_of(const std::string& json_text, const std::string& pointer);

// The lines of every JSON pointer of one text, from a single scan: line_of() for many pointers of the same
// text (the schema reader and the validator ask one per step, answer and mistake; asking line_of() each
// time rescans the text and makes a worksheet of n steps cost n^2). Same answers as line_of().
class LineIndex {
public:
    explicit LineIndex(const std::string& json_text);
    int line(const std::string& pointer) const;   // 0 when not found
private:
    std::unordered_map<std::string, int> lines_;
};

}  // namespace tl::ws
