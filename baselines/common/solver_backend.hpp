#pragma once
// The adapter between a formulation and a solver library, so that a new backend is only its
// formulation in the library's terms. A backend is a class
//   Backend(const SolverSettings& settings, const Problem& problem)
//       made once per workspace; `problem` is the workspace's, posed anew before every solve
//   BackendReport solve(Variables& x)
//       x: the formulation's start on entry, the library's point on exit (NaN if it gave none)
// and the formulation's template (RelaxedQpSolver<Backend>, SplineZmpPlanner<Backend>) poses the
// problem, starts the backend and ends every solve the same way: classify_outcome on the point
// returned, whatever the library claimed.

#include <memory>

#include "core/lipm/interval_solution.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

// What a library said of one solve.
struct BackendReport {
  SolveStatus status = SolveStatus::Solved;  // as the library reported it
  int iterations = 0;                        // what it counts: the registration's `iterations` trait
  const char* detail = "";                   // the library's name for the outcome (static storage)
};

// A workspace holding a formulation's problem and the backend that reads it (Base: the planner's
// or the interval solver's workspace type).
template <class Base, class Problem, class Backend>
struct BackendWorkspace final : Base {
  explicit BackendWorkspace(const SolverSettings& settings) : backend(settings, problem) {}
  BackendWorkspace(const BackendWorkspace&) = delete;  // the backend keeps a reference to `problem`
  BackendWorkspace& operator=(const BackendWorkspace&) = delete;

  Problem problem;
  Backend backend;  // declared after the problem it reads
};

}  // namespace pedilab
