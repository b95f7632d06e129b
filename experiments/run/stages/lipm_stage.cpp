#include "experiments/run/stages/lipm_stage.hpp"

#include "core/metrics/plan_metrics.hpp"
#include "core/metrics/timing.hpp"

namespace pedilab {

LipmStage::LipmStage(const StageSettings& settings) : settings_(settings) {
  columns_ = {"lipm.status", "lipm.intervals", "lipm.duration"};
  for (const char* a : {"x", "y"}) {
    for (const char* m : {"com_goal_gap_max", "velocity_goal_gap_max", "zmp_start_gap_step",
                          "zmp_start_gap_stay", "zmp_end_gap_step", "zmp_end_gap_stay",
                          "zmp_seam_jump_max"}) {
      columns_.push_back(std::string("lipm.") + a + "." + m);
    }
  }
  for (const char* m : {"lipm.zmp_margin_min", "lipm.time_outside_support", "lipm.lift_off_fallbacks",
                        "lipm.unsolved_intervals", "lipm.solver_iterations", "lipm.plan_time_median_us",
                        "lipm.plan_time_p99_us"}) {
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
  sample_plans(point.run.plans, point.dt, settings_.planner.sole, point.samples);
  point.planned = true;
  const PlanMetrics m = compute_plan_metrics(point.run.plans, point.samples);
  put(std::string(m.unsolved_intervals.empty() ? "ok" : "unsolved"));
  put(static_cast<double>(point.run.plans.size()));
  put(m.duration);
  for (const AxisPlanMetrics& a : m.axes) {
    put(a.com_goal_gap_max);
    put(a.velocity_goal_gap_max);
    put(a.zmp_start_gap_max.step);
    put(a.zmp_start_gap_max.stay);
    put(a.zmp_end_gap_max.step);
    put(a.zmp_end_gap_max.stay);
    put(a.zmp_seam_jump_max);
  }
  put(m.zmp_margin_min);
  put(m.time_outside_support);
  put(static_cast<double>(m.lift_off_fallbacks.size()));
  put(static_cast<double>(m.unsolved_intervals.size()));
  put(static_cast<double>(m.solver_iterations));
  const TimingSummary t = summarize_times(point.run.plan_seconds);
  put(t.median * 1e6);
  put(t.p99 * 1e6);
}

}  // namespace pedilab
