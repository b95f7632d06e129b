#pragma once
// When a cubic polynomial first lies inside a closed range: the lift-off rule's ZMP entry for the
// polynomial ZMP pieces of spline-ZMP, cart-table and DCM planners, found exactly (to a few ulps)
// rather than by sampling, so that it is cheap enough for closed-form planners and cannot miss a
// brief entry between samples.

#include <array>
#include <optional>

#include "core/geometry/support_region.hpp"

namespace pedilab {

// The least tau in [0, length] with p(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3 in `range` (the
// returned tau's p, evaluated in double, is inside), if there is one.
std::optional<double> polynomial_first_entry(const std::array<double, 4>& c, double length, const Range& range);

}  // namespace pedilab
