// Checks of drive settings; names of drive ends.
#include "core/driver/drive_settings.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/driver/drive_result.hpp"

namespace pedilab {

void check_drive_settings(const DriveSettings& s) {
  if (!(s.settle_time >= 0.0) || !std::isfinite(s.settle_time)) {
    throw std::invalid_argument(fmt::format("settle_time: must be >= 0, got {}", s.settle_time));
  }
  if (!(s.hold_time >= 0.0) || !std::isfinite(s.hold_time)) {
    throw std::invalid_argument(fmt::format("hold_time: must be >= 0, got {}", s.hold_time));
  }
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const Push& p = s.pushes[i];
    if (!(p.start >= 0.0) || !std::isfinite(p.start)) {
      throw std::invalid_argument(fmt::format("pushes[{}].start: must be >= 0, got {}", i, p.start));
    }
    if (!(p.duration > 0.0) || !std::isfinite(p.duration)) {
      throw std::invalid_argument(fmt::format("pushes[{}].duration: must be > 0, got {}", i, p.duration));
    }
    if (!p.force.allFinite()) throw std::invalid_argument(fmt::format("pushes[{}].force: must be finite", i));
  }
}

const char* to_string(DriveEnd end) {
  switch (end) {
    case DriveEnd::Completed: return "completed";
    case DriveEnd::Fell: return "fell";
    case DriveEnd::IkFailed: return "ik_failed";
    case DriveEnd::PlanFailed: return "plan_failed";
  }
  return "?";
}

}  // namespace pedilab
