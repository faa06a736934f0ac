// diagnose.hpp — naming the mistake in a wrong answer: every built-in mistake (mistakes.hpp) and every
// mistake the step's author listed is applied to the reference, and those that give the student's
// answer are reported, most specific first.
#pragma once
#include <string>
#include <vector>

#include "result.hpp"
#include "transform2d.hpp"
#include "worksheet/model.hpp"
#include "worksheet/reference.hpp"

namespace tl::ws {

// A diagnosed mistake. Its message for the student is headline + joiner + detail ("The order is
// reversed" ": " "your matrix translates …"); an author's own mistake has the whole message as headline.
struct Diagnosis {
    std::string id;                  // mistake id (built-in or the step's custom id)
    std::string headline;            // what is wrong, in a few words
    std::string detail;              // why, and how to put it right (may be empty)
    std::string joiner = ": ";       // between headline and detail
    int factor = -1;                 // the factor of the answer it is about (missing_factor), -1 when none
    std::string message() const { return detail.empty() ? headline : headline + joiner + detail; }
};

// All mistakes that match `given` for a matrix-like step, most specific first (the first is shown).
std::vector<Diagnosis> diagnose_matrix(const Mat3& given, const Reference& ref, const Step& step, const Params& params);
// Same for a point step (given = the student's point, w = 1 unless homogeneous).
std::vector<Diagnosis> diagnose_point(const Vec3& given, const Reference& ref, const Step& step, const Params& params);

// The wrong answer that a built-in mistake produces from the reference (for the validator and tests).
// Error when the mistake does not apply to this answer (e.g. reversed_order with one factor).
Result<Mat3> mistaken_matrix(const std::string& id, const Reference& ref);
Result<Vec3> mistaken_point(const std::string& id, const Reference& ref);

}  // namespace tl::ws
