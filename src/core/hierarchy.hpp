// hierarchy.hpp — hierarchical modelling with a matrix stack: CS184 lecture 4 ("Hierarchical Transforms":
// pushmatrix / translate / rotate / draw / popmatrix, the skeleton) and RPI's scene graph
// (Transform { Translate 1 0.5 0  Scale 2 2 2  Sphere }).
//
// The program language, one statement per line ('#' starts a comment; blank lines and indentation are free):
//   push                      push a copy of the current matrix onto the stack
//   pop                       the current matrix becomes the top of the stack, which is removed
//   translate x y z           current = current * T(x, y, z)       (every transform right-multiplies)
//   rotate deg ax ay az       current = current * R(deg, (ax, ay, az) made unit)   (Rodrigues)
//   rotx deg | roty deg | rotz deg
//   scale s | scale sx sy sz
//   load m00 m01 ... m23      current = [3 rows of 4; 0 0 0 1] (the flattened form: one transform per part)
//   draw PART                 draw a part (part_names()) with the current matrix
// A number is a decimal literal ("45", "-2.5", ".5", "1e-3"; always '.') or the name of a joint parameter,
// optionally negated, looked up at run time: "rotz shoulder_l", "rotz -elbow_r".
// Errors (Error.column is the column in the line; the message starts "line L, column C: "):
//   parse: an unknown statement (Errc::Syntax), the wrong count of numbers (Syntax), a bad number (Syntax),
//          an unknown part (Errc::NotFound), the limits below (Errc::Range)
//   run:   pop with an empty stack (Errc::Invalid), a push beyond kMaxStackDepth (Range), a joint parameter
//          with no value (NotFound) or not finite (Invalid), an axis (0, 0, 0) (Invalid), a matrix that
//          overflows double precision (Range)
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "transform3d.hpp"

namespace tl::hierarchy {

// ---- Limits (hostile inputs) ---------------------------------------------------------------------
constexpr int kMaxStackDepth = 32;             // pushes in effect at once; one more push is a run-time error
constexpr int kMaxStatements = 500;            // statements in a program (comments, blank lines not counted)
constexpr std::size_t kMaxProgramBytes = 50000;  // a longer program text is refused unread

enum class Op { Push, Pop, Translate, Rotate, RotX, RotY, RotZ, Scale, Load, Draw };
std::string op_name(Op op);                    // "push", "rotx", ... as written in a program

struct Arg {
    double value = 0;                          // a number (when param is empty)
    std::string param;                         // else a joint parameter's name, looked up at run time
    bool negate = false;                       // "-shoulder_l"
    int column = 1;                            // where the number starts in its line (1-based)
};
struct Statement {
    Op op = Op::Push;
    std::vector<Arg> args;
    std::string part;                          // Draw: the part's name
    int line = 1, column = 1;                  // where the statement starts (1-based)
    std::string text;                          // the statement as written, without comment and indentation
};
struct Program {
    std::vector<Statement> statements;
};

// The parts `draw` knows: torso, head, upper_arm, lower_arm, hand, upper_leg, lower_leg, leg, foot,
// sphere, box, cube, cylinder, cone.
const std::vector<std::string>& part_names();

Result<Program> parse(const std::string& text);
// The program as text, one statement per line, numbers in their round-trip spelling (parse(print(p))
// runs to the same matrices).
std::string print(const Program& p);

struct Step {
    int line = 1;
    std::string text;                          // the statement
    Mat4 current{1.0};                         // the current matrix after the statement
    std::vector<Mat4> stack;                   // a copy of the stack after it, bottom first
    int depth() const { return static_cast<int>(stack.size()); }
};
struct Draw {
    std::string part;
    Mat4 matrix{1.0};                          // part coordinates -> world
    int line = 1;
};
struct Trace {
    std::vector<Step> steps;                   // one per statement, in order
    std::vector<Draw> draws;
};
Result<Trace> run(const Program& p, const Params& params = {});

// The same scene flattened ("linear representation": one transform per part): for each draw of the trace,
// `load <its matrix>` then `draw <part>`. Editing one part's load moves that part alone: no children.
// Errc::Budget when the flattened program would exceed kMaxStatements.
Result<Program> flatten(const Trace& t);

// CS184's skeleton in 3D (y up, the figure facing +z): torso, head, both arms (upper arm, lower arm,
// hand) and both legs (upper leg, lower leg, foot), with the joints as parameters.
std::string skeleton_program();
Params skeleton_params();                      // every joint of skeleton_program() at 0: head, shoulder_l,
                                               // elbow_l, wrist_l, shoulder_r, ..., hip_l, knee_l, ankle_l, ...
// RPI's scene graph example: translate 1 0.5 0 / scale 2 2 2 / draw sphere (the sphere's matrix T(1,0.5,0) S(2)).
std::string rpi_program();

// The trace for the page: {"steps": [{"line", "statement", "matrix": 4 rows, "depth", "stack": [4 rows, ...]}],
//                          "draws": [{"part", "matrix": 4 rows, "line"}]}
nlohmann::json hierarchy_json(const Trace& t);

}  // namespace tl::hierarchy
