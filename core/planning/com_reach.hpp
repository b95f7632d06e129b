#pragma once
// The divergence check every plan passes (finish_interval runs it for every planner, plugins and
// Python planners included): a COM farther, horizontally, from the interval's support region than
// the support leg reaches is a plan that diverged, whatever its solver reported. The ZMP alone
// says nothing about it: a ZMP held inside the support region still lets the COM run away with
// the LIPM's unstable mode e^{wt} (qp-box's 10 mm margin did, its ZMP margin 0.0 mm throughout).
//
// Exact where it decides, cheap where it does not:
//  1. A certificate: per axis a range holding the COM over the whole interval, piece by piece,
//     (a) from the terms bounded apart: C1 e^{w tau} and C2 e^{-w tau} are monotone, the ZMP's
//     exponential contributes a psi(tau) in [0, 1/(beta (beta + 1))] (core/lipm/boundary_map.hpp),
//     the polynomial's extremes are its ends and the roots of its derivative (one exp() per
//     distinct piece shape: bcr's both axes share one); where that is loose (large C1, C2
//     cancelling the polynomial's p''/w^2, as in the spline and DCM planners' pieces), (b)
//     intersected with the range the piece's start state and its ZMP's range allow, from the
//     divergent and convergent components x +- x'/w. The farthest corner of that box from the
//     interval's smallest support region (the support sole of an L/R step; for an S interval
//     either sole) bounds every time's distance: the distance to a convex region is convex, so
//     over a box it peaks at a corner. Within the reach: done.
//  2. Otherwise the COM is sampled at both ends and at 63 points between (T/64 apart), each against
//     the region of its time (the hull of both soles until lift-off, then the support sole); the
//     farthest sample beyond the reach is the result. Between two samples the COM moves at most
//     |v| T/64 (8 mm at 1 m/s and T = 0.5 s), all an excursion can hide; a diverging COM grows
//     toward the interval's end, which is a sample.
// Allocation-free.

#include <optional>

#include "core/geometry/support_region.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

// The bound a plan's COM is checked against [m]: PlannerSettings::leg_reach, or where that is 0
// (no robot model loaded) the COM's height above the ground, the larger of the interval's start and
// end.
double com_reach_bound(const PlannerSettings& settings, const IntervalPlan& plan);

// The farthest sample of the COM beyond `reach` from the support region of its time, if the COM
// leaves the reach; nullopt if it stays within. Fills distance and time (reach left to the caller).
std::optional<ComExcursion> com_beyond_reach(const IntervalPlan& plan, const SoleGeometry& sole, double reach);

}  // namespace pedilab
