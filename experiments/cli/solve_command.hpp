#pragma once
// `pedilab solve [--planner NAME]`: one interval problem as a JSON object on stdin, the solved
// boundary values and coefficients as one JSON object on stdout. The parts are shared with the
// Python module's pedilab.solve, so both read the same keys and answer with the same ones.

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/lipm/interval_solution.hpp"

namespace pedilab {

// The problem from a JSON object with exactly the keys omega, T, beta, x0, v0, dxZ0, dxZT, dxGT,
// dvT and q (four numbers). Throws ConfigError "key: reason" (unknown, missing, not a number,
// out of range, non-finite).
IntervalProblem interval_problem_from_json(const nlohmann::json& object);

// What solve answers, in its output order.
struct SolveReport {
  std::vector<std::pair<const char*, double>> values;  // xZ0, xZT, xGT, vT, C1, C2
  const char* form = "general";                        // general | beta1
  std::string solver;
  const char* status = "solved";
  const char* detail = "";
  int iterations = 0;
  double constraint_violation = 0.0;
  bool solved = true;
};

// Solves with the named interval solver. Throws UnknownName for an unknown solver, NumericalError
// if a value is not finite (never reported as if it were a result).
SolveReport solve_interval(const std::string& solver_name, const IntervalProblem& problem);

int run_solve(const std::string& solver_name, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace pedilab
