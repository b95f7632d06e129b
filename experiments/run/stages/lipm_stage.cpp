#include "experiments/run/stages/lipm_stage.hpp"

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "core/metrics/timing.hpp"
#include "experiments/run/stages/margin_columns.hpp"

namespace pedilab {

LipmStage::LipmStage(const StageSettings& settings) : settings_(settings) {
  columns_ = {"lipm.status", "lipm.intervals", "lipm.duration"};
  for (const char* a : {"x", "y"}) {
    for (const char* m : {"com_goal_gap_max", "velocity_goal_gap_max", "dcm_goal_gap_max", "zmp_start_gap_step",
                          "zmp_start_gap_stay", "zmp_end_gap_step", "zmp_end_gap_stay", "relaxed_zmp_start_gap_step",
                          "relaxed_zmp_start_gap_stay", "relaxed_zmp_end_gap_step", "relaxed_zmp_end_gap_stay",
                          "zmp_seam_jump_max", "com_acceleration_seam_jump_max", "com_jerk_rms"}) {
      columns_.push_back(std::string("lipm.") + a + "." + m);
    }
  }
  columns_.emplace_back("lipm.com_goal_gap_max");
  append_margin_columns(columns_, "lipm.");
  for (const char* m : {"lipm.swing_touchdown_speed_max", "lipm.lift_off_fallbacks", "lipm.unsolved_intervals", "lipm.solver_iterations",
                        "lipm.plan_time_median_us", "lipm.plan_time_p99_us"}) {
    columns_.emplace_back(m);
  }
}

void LipmStage::run(PointState& point, StageWorkspace&, std::span<Cell> cells) const {
  std::size_t i = 0;
  auto put = [&](Cell c) { cells[i++] = std::move(c); };
  try {
    point.run = run_plan(point.planner_name, *point.planner, *point.planner_workspace, point.scenario);
  } catch (const std::exception& e) {  // InvalidCommand, NumericalError: the point's result
    point.failure = e.what();
    cells[0] = std::string("failed: ") + e.what();
    return;
  }
  point.planned = true;
  const PlanMetrics m = compute_plan_metrics(point.run.plans, settings_.planner.sole);
  const std::vector<int> unsolved = point.run.unsolved();
  if (!unsolved.empty()) {
    // Its metrics are reported, but no later stage checks or drives it as if it were valid.
    const PlanDiagnostics& d = point.run.plans[static_cast<std::size_t>(unsolved.front())].diagnostics;
    point.planned = false;
    point.failure = fmt::format("unsolved: interval {} ({})", unsolved.front(), describe_outcome(d));
  }
  put(unsolved.empty() ? std::string("ok") : point.failure);
  put(static_cast<double>(point.run.plans.size()));
  put(m.duration);
  for (const AxisPlanMetrics& a : m.axes) {
    for (double v : {a.com_goal_gap_max, a.velocity_goal_gap_max, a.dcm_goal_gap_max, a.zmp_start_gap_max.step,
                     a.zmp_start_gap_max.stay, a.zmp_end_gap_max.step, a.zmp_end_gap_max.stay,
                     a.relaxed_zmp_start_gap_max.step, a.relaxed_zmp_start_gap_max.stay,
                     a.relaxed_zmp_end_gap_max.step, a.relaxed_zmp_end_gap_max.stay, a.zmp_seam_jump_max,
                     a.com_acceleration_seam_jump_max, a.com_jerk_rms}) {
      put(v);
    }
  }
  put(m.com_goal_gap_max);
  for (double v : margin_cells(m.zmp_margin)) put(v);
  put(m.swing_touchdown_speed_max);
  put(static_cast<double>(m.lift_off_fallbacks.size()));
  put(static_cast<double>(m.unsolved_intervals.size()));
  put(static_cast<double>(m.solver_iterations));
  const TimingSummary t = summarize_times(point.run.plan_seconds);
  put(t.median * 1e6);
  put(t.p99 * 1e6);
}

}  // namespace pedilab
