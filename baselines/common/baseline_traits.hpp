#pragma once
// The traits shared by the baselines of one formulation, whatever backend solves it: the paper's
// relaxed QP posed to a generic solver (a cross-check), and the spline-ZMP problem.
#include <string>

#include "core/planning/planner_traits.hpp"

namespace pedilab {

// The paper's relaxed QP (16)-(20) posed to a generic solver: must reproduce bcr to `agreement`.
PlannerTraits cross_check_traits(double agreement, bool allocation_free, std::string iterations);

// The spline-ZMP problem of baselines/spline, one trait set for every solver of it.
PlannerTraits spline_nlp_traits(std::string solver, std::string iterations);

// The one-line description shared by the spline-ZMP planners, ending with the solver's name.
std::string spline_nlp_description(const std::string& solver);

}  // namespace pedilab
