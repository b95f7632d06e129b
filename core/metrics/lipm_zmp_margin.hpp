#pragma once
// The planned (LIPM) ZMP's signed margin to the support region over a plan, on the closed-form
// trajectories rather than on samples.
//
// Each interval splits into smooth stretches: at lift-off Ts (the region switches from the hull of
// both soles to the support sole) and at every piece boundary of either axis (spline and
// preview ZMPs are piecewise). On each stretch, with its own region and pieces (its ends are
// one-sided limits), the margin m(t) is sampled on a grid of at most `grid` seconds; every strict
// local minimum (maximum) of the samples is refined by golden-section search and, if the refined
// extremum crosses zero where the samples did not, added to the grid; every sign change between
// neighbouring grid points is then refined by bisection to rounding. So an excursion shorter than
// the grid is found as long as the margin has one extremum per grid cell around it.
//   violation time:     the summed length of {t : m(t) < 0}, exact to rounding;
//   violation integral: the integral of max(0, -m) over those stretches, by 5-point Gauss-Legendre
//                       on each grid cell (m is smooth there but where the nearest edge changes);
//   least margin:       the least sample or refined local minimum (exact to the search's 1e-12);
//   5th percentile:     time-weighted, of the margin taken as linear between the grid points.

#include <span>

#include "core/geometry/support_region.hpp"
#include "core/metrics/margin_figures.hpp"
#include "core/planning/interval_plan.hpp"

namespace pedilab {

inline constexpr double kLipmMarginGrid = 1e-3;  // [s]

// Throws std::domain_error if the planned ZMP is not finite somewhere on the grid.
MarginFigures measure_lipm_margin(std::span<const IntervalPlan> plans, const SoleGeometry& sole,
                                      double grid = kLipmMarginGrid);

}  // namespace pedilab
