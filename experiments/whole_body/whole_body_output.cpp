// Writers of joints.csv, dynamics.csv and the whole-body metrics; the one-call check of a run.
#include "experiments/whole_body/whole_body_output.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/planning/trajectory_sampling.hpp"
#include "experiments/output/csv_writer.hpp"
#include "experiments/output/margin_json.hpp"
#include "experiments/output/torque_peak_json.hpp"
#include "reports/whole_body/whole_body_plots.hpp"

namespace pedilab {

void write_joints_csv(const std::filesystem::path& path, const RobotModel& model, const JointTrajectory& joints) {
  std::vector<std::string> header{"t",       "stretch", "base_x",  "base_y", "base_z",
                                  "base_qw", "base_qx", "base_qy", "base_qz"};
  for (const RobotJoint& j : model.joints()) header.push_back(j.name);
  CsvWriter csv(path, header);
  const int base = model.base_qpos();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const auto q = joints.qpos.col(static_cast<Eigen::Index>(k));
    csv << joints.t[k] << (joints.stretch.empty() ? 0 : joints.stretch[k]);
    for (int i = 0; i < 7; ++i) csv << q(base + i);
    for (const RobotJoint& j : model.joints()) csv << q(j.qpos);
    csv.end_row();
  }
  csv.close();
}

void write_dynamics_csv(const std::filesystem::path& path, const RobotModel& model, const WholeBodyResult& result) {
  std::vector<std::string> header{"t", "stretch", "zmp_x", "zmp_y", "fz"};
  for (const RobotJoint& j : model.joints()) header.push_back("tau_" + j.name);
  CsvWriter csv(path, header);
  const DynamicsSeries& d = result.dynamics;
  const JointTrajectory& joints = result.joints;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    csv << joints.t[k] << (joints.stretch.empty() ? 0 : joints.stretch[k]);
    if (d.zmp_defined[k]) {
      csv << d.zmp(0, c) << d.zmp(1, c);
    } else {
      csv << "nan" << "nan";
    }
    csv << d.fz(c);
    for (Eigen::Index j = 0; j < d.torques.rows(); ++j) csv << d.torques(j, c);
    csv.end_row();
  }
  csv.close();
}

nlohmann::json whole_body_metrics_json(const RobotModel& model, const WholeBodyResult& result) {
  const WholeBodyMetrics& m = result.metrics;
  nlohmann::json peaks = nlohmann::json::object();
  for (const JointTorquePeak& p : m.torque_peaks) peaks[p.joint] = torque_peak_json(p);
  nlohmann::json failures = nlohmann::json::array();
  for (std::size_t i = 0; i < m.ik_failures.size() && i < 10; ++i) failures.push_back(m.ik_failures[i].message);
  nlohmann::json j = {
      {"robot", model.settings().file.string()},
      {"samples", m.samples},
      {"duration", m.duration},
      {"zmp_error_max", m.zmp_error_max},
      {"zmp_error_max_time", m.zmp_error_max_time},
      {"zmp_error_rms", m.zmp_error_rms},
      {"zmp_seam_jump_max", m.zmp_seam_jump_max},
      {"sample_period", kWholeBodySamplePeriod},
      {"fz_min", m.fz_min},
      {"fz_min_time", m.fz_min_time},
      {"fz_nonpositive_samples", m.fz_nonpositive_samples},
      {"fz_negative", m.fz_negative()},
      {"torque_peaks", peaks},
      {"torque_ratio_max", m.torque_ratio_max},
      {"torque_ratio_max_joint", m.torque_ratio_max_joint},
      {"torque_ratio_max_limit", m.torque_ratio_max_limit},
      {"torque_ratio_max_limit_source", m.torque_ratio_max_limit_source},
      {"joints_over_rating", m.joints_over_rating},
      {"wrench_sharing_residual_max", m.base_residual_max},
      {"ik", {{"ok", result.ik_ok()}, {"failures", m.ik_failures.size()}, {"first_failures", failures},
              {"iterations_max", m.ik_iterations_max},
              {"trunk_yield_max_deg", m.ik_trunk_yield_max * 180.0 / std::numbers::pi},
              {"trunk_yielded_samples", m.ik_trunk_yielded_samples}}},
  };
  put_margin_json(j, m.zmp_margin);  // a run without a single defined ZMP has no margin: null
  return j;
}

WholeBodyCheck check_whole_body(std::shared_ptr<const RobotModel> model, std::span<const IntervalPlan> plans,
                                const WholeBodyOptions& options) {
  WholeBodyCheck check;
  sample_plan_targets(plans, kWholeBodySamplePeriod, check.targets);
  check.result = run_whole_body(model, check.targets, options);
  check.metrics = whole_body_metrics_json(*model, check.result);
  return check;
}

WholeBodyCheck run_whole_body_check(const std::filesystem::path& folder, std::shared_ptr<const RobotModel> model,
                                    std::span<const IntervalPlan> plans, bool plots, const std::string& title,
                                    const WholeBodyOptions& options) {
  WholeBodyCheck check = check_whole_body(model, plans, options);
  write_joints_csv(folder / "joints.csv", *model, check.result.joints);
  write_dynamics_csv(folder / "dynamics.csv", *model, check.result);
  if (plots) {
    plot_zmp_check(folder / "plots", check.targets, check.result, model->sole_geometry(), title);
    const std::vector<double> seams = interval_start_times(plans);
    plot_leg_torques(folder / "plots", *model, check.result, StepFoot::Left, seams, title);
  }
  return check;
}

}  // namespace pedilab
