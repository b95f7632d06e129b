#include "core/driver/task_metrics.hpp"

#include <algorithm>

namespace pedilab {

namespace {

const Eigen::Vector3d& sole_of(const DriveSample& s, StepFoot foot) {
  return foot == StepFoot::Right ? s.right_sole : s.left_sole;
}

// The first sample at or after `t`, the last one if the run ended before.
const DriveSample& sample_at(const DriveResult& result, double t) {
  const auto it = std::lower_bound(result.samples.begin(), result.samples.end(), t,
                                   [](const DriveSample& s, double time) { return s.planned.t < time; });
  return it == result.samples.end() ? result.samples.back() : *it;
}

void measure_touchdowns(const DriveResult& result, const LandingMetrics& landings, TaskMetrics& m) {
  double sum = 0.0, worst = 0.0;
  for (const Touchdown& t : landings.touchdowns) {
    if (!t.landed() || t.interval < 0 || t.interval >= static_cast<int>(result.intervals.size())) continue;
    const Eigen::Vector3d& sole = sole_of(sample_at(result, t.measured_time + kImpactWindow), t.foot);
    const double error = (sole.head<2>() - result.intervals[static_cast<std::size_t>(t.interval)].commanded_target.head<2>()).norm();
    sum += error;
    worst = std::max(worst, error);
    ++m.touchdowns;
  }
  if (m.touchdowns > 0) {
    m.touchdown_error_max = worst;
    m.touchdown_error_mean = sum / m.touchdowns;
  }
}

void measure_rest(const RobotModel& model, const DriveResult& result, TaskMetrics& m) {
  const bool driven = result.end == DriveEnd::Completed &&
                      std::all_of(result.intervals.begin(), result.intervals.end(), [](const IntervalRecord& r) { return r.finished; });
  const auto hold = std::find_if(result.samples.begin(), result.samples.end(), [](const DriveSample& s) { return s.holding; });
  if (!driven || hold == result.samples.end()) return;
  Eigen::Vector2d left = result.samples.front().left_sole.head<2>(), right = result.samples.front().right_sole.head<2>();
  for (const IntervalRecord& r : result.intervals) {
    if (r.foot == StepFoot::Left) left = r.commanded_target.head<2>();
    if (r.foot == StepFoot::Right) right = r.commanded_target.head<2>();
  }
  const DriveSample& last = result.samples.back();
  const double height = std::max(last.com.position.z() - result.ground_height, 1e-3);
  const Eigen::Vector2d dcm = last.com.position.head<2>() + last.com.velocity.head<2>() / std::sqrt(model.gravity() / height);
  m.rest_error = (dcm - 0.5 * (left + right)).norm();
  // The last sample still moving; at rest from the next one on.
  auto moving = std::find_if(result.samples.rbegin(), result.samples.rend(),
                             [](const DriveSample& s) { return s.com.velocity.head<2>().norm() >= kRestSpeed; });
  if (moving == result.samples.rbegin()) return;  // still moving at the end of the hold
  const double rest_from = moving == result.samples.rend() ? result.samples.front().planned.t : (moving - 1)->planned.t;
  m.time_to_rest = std::max(0.0, rest_from - hold->planned.t);
}

}  // namespace

TaskMetrics measure_task(const RobotModel& model, const DriveResult& result, const LandingMetrics& landings) {
  TaskMetrics m;
  if (result.samples.empty()) return m;
  measure_touchdowns(result, landings, m);
  measure_rest(model, result, m);
  return m;
}

}  // namespace pedilab
