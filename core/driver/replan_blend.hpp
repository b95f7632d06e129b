#pragma once
// The bound of DriveSettings::replan_blend (bumpless replans), apart from the driver so that the
// experiment readers check it without the robot layer.

namespace pedilab {

// The longest replan blend accepted [s]: beyond, the target would keep an old plan for a step or more.
inline constexpr double kMaxReplanBlend = 2.0;

}  // namespace pedilab
