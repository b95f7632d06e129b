// Checks of drive settings; names of drive ends and estimators.
#include "core/driver/drive_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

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
  if (!(s.estimator.velocity_cutoff > 0.0) || !std::isfinite(s.estimator.velocity_cutoff)) {
    throw std::invalid_argument(
        fmt::format("estimator.velocity_cutoff: must be a positive number [Hz], got {}", s.estimator.velocity_cutoff));
  }
  check_attitude_filter_settings(s.estimator.attitude);
  check_contact_detector_settings(s.contact);
  if (!(s.com_noise.sd >= 0.0) || !std::isfinite(s.com_noise.sd)) {
    throw std::invalid_argument(fmt::format("com_noise.sd: must be >= 0 [m], got {}", s.com_noise.sd));
  }
  if (s.plan_ahead && (!(s.plan_ahead->lead > 0.0) || !std::isfinite(s.plan_ahead->lead))) {
    throw std::invalid_argument(fmt::format("plan_ahead.lead: must be > 0 [s], got {}", s.plan_ahead->lead));
  }
  try {
    checked_replan_blend(s.replan_blend);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("replan_blend: ") + e.what());
  }
  if (s.replan_every) {
    if (!(*s.replan_every >= 0.0) || !std::isfinite(*s.replan_every)) {
      throw std::invalid_argument(
          fmt::format("replan_every: must be >= 0 [s] (0: every control tick), got {}", *s.replan_every));
    }
    if (s.plan_ahead) {
      throw std::invalid_argument("replan_every: not with plan_ahead (plans made ahead cannot replan within an interval)");
    }
  }
}

const char* to_string(ComEstimatorKind kind) {
  switch (kind) {
    case ComEstimatorKind::Simulator: return "simulator";
    case ComEstimatorKind::Kinematic: return "kinematic";
  }
  return "?";
}

std::optional<ComEstimatorKind> parse_com_estimator(std::string_view name) {
  for (ComEstimatorKind k : {ComEstimatorKind::Simulator, ComEstimatorKind::Kinematic}) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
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
