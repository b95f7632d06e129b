#pragma once
// The bound of DriveSettings::replan_blend (bumpless replans) and its check, apart from the driver
// so that the experiment readers, the CLI and Python check it without the robot layer.

#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

// The longest replan blend accepted [s]: beyond, the target would keep an old plan for a step or more.
inline constexpr double kMaxReplanBlend = 2.0;

// `seconds` if within [0, kMaxReplanBlend] (0: the replanned target at once); else
// std::invalid_argument "must be within [0, 2] s, got ..." (the caller names the key).
inline double checked_replan_blend(double seconds) {
  if (!(seconds >= 0.0 && seconds <= kMaxReplanBlend)) {
    throw std::invalid_argument(fmt::format("must be within [0, {}] s, got {}", kMaxReplanBlend, seconds));
  }
  return seconds;
}

}  // namespace pedilab
