#pragma once
// The two registrations a solver backend makes, with the traits of its formulation: the paper's
// relaxed QP on it (an interval solver cross-checking bcr, and through the stepwise planners a
// planner of the same name) and the spline-ZMP planner on it.

#include <string>
#include <utility>

#include "baselines/common/baseline_traits.hpp"
#include "baselines/common/relaxed_qp_solver.hpp"
#include "baselines/spline/spline_zmp_options.hpp"
#include "baselines/spline/spline_zmp_planner.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

struct CrossCheckEntry {
  std::string name;
  std::string description;
  std::string iterations;      // what the backend's iteration count counts
  double agreement = 1e-6;     // [m, m/s] the largest difference from bcr it must keep
  bool allocation_free = false;
};

template <class Backend>
void add_cross_check(Registries& registries, CrossCheckEntry entry) {
  registries.solvers.add({std::move(entry.name), std::move(entry.description),
                          cross_check_traits(entry.agreement, entry.allocation_free, std::move(entry.iterations)),
                          {}, plain_factory<RelaxedQpSolver<Backend>>()});
}

struct SplinePlannerEntry {
  std::string name;
  std::string solver;          // in the description: "spline ZMP ..., <solver>"
  std::string method;          // in the reference: how the solver works
  std::string iterations;
  bool allocation_free = false;
};

template <class Backend>
void add_spline_planner(Registries& registries, SplinePlannerEntry entry) {
  PlannerTraits traits = spline_nlp_traits(std::move(entry.method), std::move(entry.iterations));
  traits.allocation_free_when_warm = entry.allocation_free;
  registries.planners.add({std::move(entry.name), spline_nlp_description(entry.solver), std::move(traits),
                           spline_zmp_options_schema().descriptors(),
                           typed_factory<SplineZmpPlanner<Backend>>(spline_zmp_options_schema())});
}

}  // namespace pedilab
