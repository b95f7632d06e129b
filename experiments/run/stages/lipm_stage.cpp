#include "experiments/run/stages/lipm_stage.hpp"

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/plan_metrics.hpp"
#include "core/metrics/timing.hpp"
#include "experiments/run/stages/margin_columns.hpp"

namespace pedilab {

struct LipmStage::Measurement {
  std::string status;
  std::size_t intervals = 0;
  PlanMetrics metrics;
  TimingSummary plan_time;
};

namespace {

using Measurement = LipmStage::Measurement;

struct AxisColumn {
  const char* name;
  const char* unit;
  const char* meaning;
  double (*get)(const AxisPlanMetrics&);
};

// Per axis, the largest over the intervals; "step" are the L/R intervals, "stay" the S ones.
constexpr AxisColumn kAxisColumns[] = {
    {"com_goal_gap_max", "m", "|x(T-) - dxGT|: the COM's distance from the interval's goal",
     [](const AxisPlanMetrics& a) { return a.com_goal_gap_max; }},
    {"velocity_goal_gap_max", "m/s", "|v(T-) - dvT|: the COM velocity's gap to the goal's",
     [](const AxisPlanMetrics& a) { return a.velocity_goal_gap_max; }},
    {"dcm_goal_gap_max", "m", "the capture point x + v/omega at T- against the goal's dxGT + dvT/omega",
     [](const AxisPlanMetrics& a) { return a.dcm_goal_gap_max; }},
    {"zmp_start_gap_step", "m", "|zmp(0+) - dxZ0| on the trajectory, stepping intervals",
     [](const AxisPlanMetrics& a) { return a.zmp_start_gap_max.step; }},
    {"zmp_start_gap_stay", "m", "|zmp(0+) - dxZ0| on the trajectory, stay intervals",
     [](const AxisPlanMetrics& a) { return a.zmp_start_gap_max.stay; }},
    {"zmp_end_gap_step", "m", "|zmp(T-) - dxZT| on the trajectory, stepping intervals",
     [](const AxisPlanMetrics& a) { return a.zmp_end_gap_max.step; }},
    {"zmp_end_gap_stay", "m", "|zmp(T-) - dxZT| on the trajectory, stay intervals",
     [](const AxisPlanMetrics& a) { return a.zmp_end_gap_max.stay; }},
    {"relaxed_zmp_start_gap_step", "m", "the planner's relaxed ZMP start against dxZ0, stepping intervals",
     [](const AxisPlanMetrics& a) { return a.relaxed_zmp_start_gap_max.step; }},
    {"relaxed_zmp_start_gap_stay", "m", "the planner's relaxed ZMP start against dxZ0, stay intervals",
     [](const AxisPlanMetrics& a) { return a.relaxed_zmp_start_gap_max.stay; }},
    {"relaxed_zmp_end_gap_step", "m", "the planner's relaxed ZMP end against dxZT, stepping intervals",
     [](const AxisPlanMetrics& a) { return a.relaxed_zmp_end_gap_max.step; }},
    {"relaxed_zmp_end_gap_stay", "m", "the planner's relaxed ZMP end against dxZT, stay intervals",
     [](const AxisPlanMetrics& a) { return a.relaxed_zmp_end_gap_max.stay; }},
    {"zmp_seam_jump_max", "m", "|zmp_{k+1}(0+) - zmp_k(T-)|: the ZMP's jump at a seam",
     [](const AxisPlanMetrics& a) { return a.zmp_seam_jump_max; }},
    {"com_acceleration_seam_jump_max", "m/s^2", "the COM acceleration's jump at a seam",
     [](const AxisPlanMetrics& a) { return a.com_acceleration_seam_jump_max; }},
    {"com_jerk_rms", "m/s^3", "RMS of the COM jerk over the intervals' interiors",
     [](const AxisPlanMetrics& a) { return a.com_jerk_rms; }},
};

ColumnTable<Measurement> lipm_columns() {
  ColumnTable<Measurement> t("lipm.");
  t.add("status", "", "ok, or why the point was not planned (failed: ..., unsolved: interval k (...))",
        [](const Measurement& m) -> Cell { return m.status; });
  t.add("intervals", "count", "intervals planned",
        [](const Measurement& m) -> Cell { return static_cast<double>(m.intervals); });
  t.add("duration", "s", "the motion's duration", [](const Measurement& m) -> Cell { return m.metrics.duration; });
  for (std::size_t a = 0; a < 2; ++a) {
    const std::string axis = a == 0 ? "x" : "y";
    for (const AxisColumn& c : kAxisColumns) {
      t.add(axis + "." + c.name, c.unit, std::string(c.meaning) + ", largest over the intervals, " + axis + " axis",
            [a, get = c.get](const Measurement& m) -> Cell { return get(m.metrics.axes[a]); });
    }
  }
  t.add("com_goal_gap_max", "m", "horizontal distance of the COM at T- from the interval's goal, largest",
        [](const Measurement& m) -> Cell { return m.metrics.com_goal_gap_max; });
  add_margin_columns(t, "the planned (LIPM) ZMP", [](const Measurement& m) -> const MarginFigures& {
    return m.metrics.zmp_margin;
  });
  t.add("swing_touchdown_speed_max", "m/s", "the swing foot's speed at landing (zero by construction: a check)",
        [](const Measurement& m) -> Cell { return m.metrics.swing_touchdown_speed_max; });
  t.add("lift_off_fallbacks", "count", "intervals whose ZMP never entered the support sole (lift-off at T/2)",
        [](const Measurement& m) -> Cell { return static_cast<double>(m.metrics.lift_off_fallbacks.size()); });
  t.add("unsolved_intervals", "count", "intervals the solver did not solve",
        [](const Measurement& m) -> Cell { return static_cast<double>(m.metrics.unsolved_intervals.size()); });
  t.add("solver_iterations", "count", "solver iterations summed over the intervals",
        [](const Measurement& m) -> Cell { return static_cast<double>(m.metrics.solver_iterations); });
  t.add("plan_time_median_us", "us", "median wall time of an interval's plan() call",
        [](const Measurement& m) -> Cell { return m.plan_time.median * 1e6; });
  t.add("plan_time_p99_us", "us", "99th percentile of that wall time",
        [](const Measurement& m) -> Cell { return m.plan_time.p99 * 1e6; });
  return t;
}

}  // namespace

LipmStage::LipmStage(const StageSettings& settings)
    : settings_(settings), table_(std::make_unique<const ColumnTable<Measurement>>(lipm_columns())) {
  declare_columns(table_->specs());
}

LipmStage::~LipmStage() = default;

void LipmStage::run(PointState& point, StageWorkspace&, std::span<Cell> cells) const {
  try {
    point.run = run_plan(point.planner_name, *point.planner, *point.planner_workspace, point.scenario);
  } catch (const std::exception& e) {  // InvalidCommand, NumericalError: the point's result
    point.failure = e.what();
    cells[table_->index("status")] = std::string("failed: ") + e.what();
    return;
  }
  point.planned = true;
  Measurement m;
  m.metrics = compute_plan_metrics(point.run.plans, settings_.planner.sole);
  const std::vector<int> unsolved = point.run.unsolved();
  if (!unsolved.empty()) {
    // Its metrics are reported, but no later stage checks or drives it as if it were valid.
    const PlanDiagnostics& d = point.run.plans[static_cast<std::size_t>(unsolved.front())].diagnostics;
    point.planned = false;
    point.failure = fmt::format("unsolved: interval {} ({})", unsolved.front(), describe_outcome(d));
  }
  m.status = unsolved.empty() ? std::string("ok") : point.failure;
  m.intervals = point.run.plans.size();
  m.plan_time = summarize_times(point.run.plan_seconds);
  table_->fill(m, cells);
}

}  // namespace pedilab
