// validate.hpp — deep checks of a worksheet over variants 1..n (`transformlab validate`): every text
// renders, every answer evaluates, the reference answer passes the checker in each accepted form and
// obeys the step's own policy, the shortcuts the policy forbids are refused, every listed mistake is
// diagnosed as itself, figure expressions evaluate. Problems carry the line of the step / answer /
// mistake, and the variants they happen in (one problem for all the variants it happens in).
#pragma once
#include <string>
#include <vector>

#include "worksheet/model.hpp"

namespace tl::ws {

std::vector<Problem> validate_worksheet(const Worksheet& ws, const std::string& json_text, int variants = 6);

// Load + validate one file's text (schema problems first). Empty = valid.
std::vector<Problem> validate_text(const std::string& json_text, int variants = 6);

}  // namespace tl::ws
