#pragma once
// The report's table of the cross-check solvers (family "cross-check": bcr's relaxed problem by a
// generic solver): each variant plans every scenario of the experiment at its defaults, as bcr
// does, and the table shows the largest difference per boundary value (xZ0, xZT, xGT, vT over
// every interval and both axes) and the ratio of the relaxed costs.

#include <array>

#include "experiments/plan/plan_runner.hpp"
#include "experiments/run/figures/figure_registry.hpp"

namespace pedilab {

struct BoundaryAgreement {
  // Largest |other - bcr| of xZ0, xZT, xGT [m] and vT [m/s]; relative where |bcr's value| > 1,
  // as the planners' declared agreement_with_bcr is.
  std::array<double, 4> max_difference{};
  double cost_bcr = 0.0;    // the relaxed cost (eq. (16)) summed over intervals and axes
  double cost_other = 0.0;
  std::size_t intervals = 0;
  bool same_intervals = true;  // both plans have the same number of intervals
};

// Adds the comparison of one scenario's plans to `into`.
void accumulate_agreement(const PlanRun& bcr, const PlanRun& other, BoundaryAgreement& into);

// The section body; empty if the experiment has no cross-check variant.
Document cross_check_agreement(const FigureContext& context);

}  // namespace pedilab
