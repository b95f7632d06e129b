#include "experiments/output/plan_tables.hpp"

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/timing.hpp"
#include "experiments/output/csv_writer.hpp"
#include "experiments/output/margin_json.hpp"

namespace pedilab {

namespace {

const char* support_name(StepFoot support) {
  switch (support) {
    case StepFoot::Left: return "left";
    case StepFoot::Right: return "right";
    case StepFoot::Stay: return "double";
  }
  return "?";
}

}  // namespace

void write_trajectory_csv(const std::filesystem::path& path, std::span<const TimedSample> samples) {
  CsvWriter csv(path, {"t", "interval", "com_x", "com_y", "com_z", "com_vx", "com_vy", "zmp_x",
                       "zmp_y", "lfoot_x", "lfoot_y", "lfoot_z", "rfoot_x", "rfoot_y", "rfoot_z",
                       "com_vz", "com_ax", "com_ay", "support", "zmp_margin", "lfoot_yaw", "rfoot_yaw"});
  for (const TimedSample& s : samples) {
    const PlanSample& p = s.plan;
    csv << s.t << s.interval << p.com.x() << p.com.y() << p.com.z() << p.com_velocity.x()
        << p.com_velocity.y() << p.zmp.x() << p.zmp.y() << p.feet.left.x() << p.feet.left.y()
        << p.feet.left.z() << p.feet.right.x() << p.feet.right.y() << p.feet.right.z()
        << p.com_velocity.z() << p.com_acceleration.x() << p.com_acceleration.y() << support_name(p.support)
        << s.zmp_margin << p.feet.left_yaw << p.feet.right_yaw;
    csv.end_row();
  }
  csv.close();
}

Table intervals_table(const PlanRun& run) {
  Table table;
  std::vector<std::string>& header = table.header;
  header = {"k", "t0", "T", "foot", "omega", "beta", "Ts"};
  for (const char* a : {"x", "y"}) {
    for (const char* key : {"xG0", "vG0", "dxZ0", "dxZT", "dxGT", "dvT", "xZ0", "xZT", "xGT", "vT", "q1", "q2", "q3", "q4"}) {
      header.push_back(std::string(a) + "." + key);
    }
  }
  for (const char* key : {"status", "iterations", "constraint_violation", "zmp_entered_support",
                          "detail", "plan_us"}) {
    header.emplace_back(key);
  }
  const std::vector<double> t0 = interval_start_times(run.plans);
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    // beta and the weights as planned (a planner may choose its own: bcr-adaptive, a tuned variant).
    std::vector<TableCell> row{static_cast<int>(k), t0[k], plan.T, to_string(plan.command.foot), plan.omega,
                               plan.axes[0].problem.beta, plan.lift_off_time};
    for (const AxisPlan& axis : plan.axes) {
      const IntervalProblem& p = axis.problem;
      for (double value : {p.initial.position, p.initial.velocity, p.desired.zmp_start, p.desired.zmp_end,
                           p.desired.com_end, p.desired.velocity_end, axis.planned.zmp_start, axis.planned.zmp_end,
                           axis.planned.com_end, axis.planned.velocity_end, p.weights.q1, p.weights.q2,
                           p.weights.q3, p.weights.q4}) {
        row.emplace_back(value);
      }
    }
    const PlanDiagnostics& d = plan.diagnostics;
    std::string detail = outcome_detail(d);
    for (char& c : detail) c = c == ',' ? ';' : c;
    row.insert(row.end(), {to_string(d.status), d.iterations, d.constraint_violation,
                           d.zmp_entered_support ? "true" : "false", detail, run.plan_seconds[k] * 1e6});
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_intervals_csv(const std::filesystem::path& path, const PlanRun& run) {
  write_table_csv(path, intervals_table(run));
}

nlohmann::json plan_metrics_json(const PlanMetrics& m, const PlanRun& run) {
  nlohmann::json j;
  const auto by_kind = [](const GapByKind& g) { return nlohmann::json{{"step", g.step}, {"stay", g.stay}}; };
  const char* axes[2] = {"x", "y"};
  for (std::size_t a = 0; a < 2; ++a) {
    const AxisPlanMetrics& am = m.axes[a];
    j[axes[a]] = {
        {"com_goal_gap_max", am.com_goal_gap_max},
        {"velocity_goal_gap_max", am.velocity_goal_gap_max},
        {"dcm_goal_gap_max", am.dcm_goal_gap_max},
        {"zmp_start_gap_max", by_kind(am.zmp_start_gap_max)},
        {"zmp_end_gap_max", by_kind(am.zmp_end_gap_max)},
        {"relaxed_zmp_start_gap_max", by_kind(am.relaxed_zmp_start_gap_max)},
        {"relaxed_zmp_end_gap_max", by_kind(am.relaxed_zmp_end_gap_max)},
        {"zmp_seam_jump_max", am.zmp_seam_jump_max},
        {"com_acceleration_seam_jump_max", am.com_acceleration_seam_jump_max},
        {"com_jerk_rms", am.com_jerk_rms},
    };
  }
  j["com_goal_gap_max"] = m.com_goal_gap_max;
  j["intervals"] = run.plans.size();
  j["duration"] = m.duration;
  put_margin_json(j, m.zmp_margin, "lipm_");
  j["swing_touchdown_speed_max"] = m.swing_touchdown_speed_max;
  j["lift_off_fallbacks"] = m.lift_off_fallbacks;
  j["unsolved_intervals"] = m.unsolved_intervals;
  j["all_solved"] = m.unsolved_intervals.empty();
  j["solver_iterations"] = m.solver_iterations;
  const TimingSummary t = summarize_times(run.plan_seconds);
  j["plan_time_us"] = {{"median", t.median * 1e6}, {"p99", t.p99 * 1e6}, {"max", t.max * 1e6}};
  return j;
}

}  // namespace pedilab
