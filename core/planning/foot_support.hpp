#pragma once
// The support regions of a pair of feet, each sole turned by its foot's yaw: one place that reads
// the feet's headings for every planner, metric and stage.

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

// The sole of `foot`.
SupportRegion sole_region(const Feet& feet, StepFoot foot, const SoleGeometry& sole);
// The convex hull of both soles.
SupportRegion double_support_region(const Feet& feet, const SoleGeometry& sole);
// The per-axis extent of `foot`'s sole (sole_range: the world-aligned box inside a turned sole).
Range sole_range_of(const Feet& feet, StepFoot foot, const SoleGeometry& sole, int axis);

}  // namespace pedilab
