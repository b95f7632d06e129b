#pragma once
// `pedilab solve [--planner NAME]`: one interval problem as a JSON object on stdin, the solved
// boundary values and coefficients as one JSON object on stdout.

#include <iosfwd>
#include <string>

namespace pedilab {

int run_solve(const std::string& solver_name, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace pedilab
