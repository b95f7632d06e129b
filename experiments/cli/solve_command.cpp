#include "experiments/cli/solve_command.hpp"

#include <array>
#include <cmath>
#include <iostream>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/lipm/interval_problem_check.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/registry/default_registries.hpp"

namespace pedilab {

namespace {

const std::array<const char*, 10> kKeys = {"omega", "T", "beta", "x0", "v0", "dxZ0", "dxZT",
                                           "dxGT", "dvT", "q"};

double number_at(const nlohmann::json& object, const char* key) {
  const auto& value = object.at(key);
  if (!value.is_number()) {
    throw ConfigError(fmt::format("{}: must be a number, got {}", key, value.dump()));
  }
  return value.get<double>();
}

}  // namespace

IntervalProblem interval_problem_from_json(const nlohmann::json& object) {
  if (!object.is_object()) throw ConfigError("input: must be one JSON object");
  const std::set<std::string> known(kKeys.begin(), kKeys.end());
  for (const auto& item : object.items()) {
    if (!known.count(item.key())) {
      throw ConfigError(fmt::format("{}: unknown key (expected: {})", item.key(), fmt::join(kKeys, ", ")));
    }
  }
  for (const char* key : kKeys) {
    if (!object.contains(key)) throw ConfigError(fmt::format("{}: missing key", key));
  }
  const auto& q = object.at("q");
  if (!q.is_array() || q.size() != 4) {
    throw ConfigError(fmt::format("q: must be an array of four numbers, got {}", q.dump()));
  }
  for (const auto& qi : q) {
    if (!qi.is_number()) throw ConfigError(fmt::format("q: must hold numbers only, got {}", q.dump()));
  }
  IntervalProblem p;
  p.omega = number_at(object, "omega");
  p.T = number_at(object, "T");
  p.beta = number_at(object, "beta");
  p.initial = {number_at(object, "x0"), number_at(object, "v0")};
  p.desired = {number_at(object, "dxZ0"), number_at(object, "dxZT"), number_at(object, "dxGT"),
               number_at(object, "dvT")};
  p.weights = {q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()};
  if (auto error = check_interval_problem(p)) {
    throw ConfigError(fmt::format("{}: {}", error->key, error->reason));
  }
  return p;
}

SolveReport solve_interval(const std::string& solver_name, const IntervalProblem& problem) {
  const auto solver = default_registries().solvers.at(solver_name).create(SolverSettings{});
  auto workspace = solver->make_workspace();
  IntervalSolution s;
  solver->solve(problem, *workspace, s);
  SolveReport r;
  r.values = {{"xZ0", s.boundary.zmp_start}, {"xZT", s.boundary.zmp_end}, {"xGT", s.boundary.com_end},
              {"vT", s.boundary.velocity_end}, {"C1", s.C1}, {"C2", s.C2}};
  for (const auto& [key, value] : r.values) {
    if (!std::isfinite(value)) {
      throw NumericalError(fmt::format("{} solver produced a non-finite {} ({})", solver_name, key,
                                       to_string(s.diagnostics.status)));
    }
  }
  r.form = s.form == SolutionForm::General ? "general" : "beta1";
  r.solver = solver_name;
  r.status = to_string(s.diagnostics.status);
  r.detail = s.diagnostics.detail;
  r.iterations = s.diagnostics.iterations;
  r.constraint_violation = s.diagnostics.constraint_violation;
  r.solved = s.diagnostics.status == SolveStatus::Solved;
  return r;
}

int run_solve(const std::string& solver_name, std::istream& in, std::ostream& out, std::ostream& err) {
  if (!default_registries().solvers.find(solver_name)) {
    err << fmt::format("pedilab solve: --planner: unknown interval solver '{}' (known: {})\n", solver_name,
                       fmt::join(default_registries().solvers.names(), ", "));
    return kExitBadInput;
  }
  IntervalProblem problem;
  try {
    const std::string text(std::istreambuf_iterator<char>(in), {});
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
      throw ConfigError(fmt::format("input: unparsable JSON: {}", e.what()));
    }
    problem = interval_problem_from_json(object);
  } catch (const ConfigError& e) {
    err << "pedilab solve: " << e.what() << '\n';
    return kExitBadInput;
  }
  SolveReport r;
  try {
    r = solve_interval(solver_name, problem);
  } catch (const NumericalError& e) {
    err << "pedilab solve: " << e.what() << '\n';
    return kExitFailure;
  }
  std::string json = "{";  // every double with 17 significant digits
  for (const auto& [key, value] : r.values) json += fmt::format("\"{}\": {:.16e}, ", key, value);
  json += fmt::format(
      "\"form\": \"{}\", \"solver\": \"{}\", \"status\": \"{}\", \"detail\": {}, "
      "\"iterations\": {}, \"constraint_violation\": {:.16e}}}",
      r.form, r.solver, r.status, nlohmann::json(r.detail).dump(), r.iterations, r.constraint_violation);
  out << json << '\n';
  if (!r.solved) {
    err << fmt::format("pedilab solve: {} did not solve the problem: {} ({})\n", solver_name, r.status, r.detail);
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace pedilab
