#include "experiments/run/stages/whole_body_stage.hpp"

#include <chrono>

#include "core/metrics/margin_profile.hpp"
#include "core/wholebody/whole_body_pipeline.hpp"
#include "core/wholebody/whole_body_target.hpp"
#include "experiments/run/stages/margin_columns.hpp"

namespace pedilab {

namespace {

struct WholeBodyStageWorkspace final : StageWorkspace {
  explicit WholeBodyStageWorkspace(const std::shared_ptr<const RobotModel>& model) : check(model) {}
  WholeBodyWorkspace check;
  std::vector<WholeBodyTarget> targets;
  WholeBodyResult result;
};

}  // namespace

WholeBodyStage::WholeBodyStage(const StageSettings& settings) : settings_(settings) {
  if (!settings_.robot) throw std::invalid_argument("the whole-body stage needs a robot model");
  columns_ = {"wb.status", "wb.ik_failures", "wb.samples", "wb.zmp_error_max", "wb.zmp_error_rms"};
  append_margin_columns(columns_, "wb.");
  for (const char* c : {"wb.zmp_seam_jump_max", "wb.fz_min", "wb.fz_nonpositive_samples", "wb.torque_ratio_max",
                        "wb.torque_ratio_max_joint", "wb.joints_over_rating", "wb.ik_iterations_max"}) {
    columns_.emplace_back(c);
  }
  for (const RobotJoint& j : settings_.robot->joints()) columns_.push_back("wb.tau_peak." + j.name);
  columns_.emplace_back("wb.check_time_us");
}

std::unique_ptr<StageWorkspace> WholeBodyStage::new_workspace() const {
  return std::make_unique<WholeBodyStageWorkspace>(settings_.robot);
}

void WholeBodyStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  const auto start = std::chrono::steady_clock::now();
  auto& ws = own<WholeBodyStageWorkspace>(workspace);
  sample_plan_targets(point.run.plans, kWholeBodySamplePeriod, ws.targets);
  run_whole_body(settings_.robot, ws.targets, {{}, settings_.planner.ground_height}, ws.check, ws.result);
  const WholeBodyResult& r = ws.result;
  const WholeBodyMetrics& m = r.metrics;
  std::size_t i = 0;
  auto put = [&](Cell c) { cells[i++] = std::move(c); };
  put(r.ik_ok() ? std::string("ok") : "ik failed: " + m.ik_failures.front().message);
  put(static_cast<double>(m.ik_failures.size()));
  put(static_cast<double>(m.samples));
  put(m.zmp_error_max);
  put(m.zmp_error_rms);
  for (double v : margin_cells(m.zmp_margin)) put(v);
  put(m.zmp_seam_jump_max);
  put(m.fz_min);
  put(static_cast<double>(m.fz_nonpositive_samples));
  put(m.torque_ratio_max);
  put(m.torque_ratio_max_joint);
  put(static_cast<double>(m.joints_over_rating));
  put(static_cast<double>(m.ik_iterations_max));
  for (const JointTorquePeak& peak : m.torque_peaks) put(peak.peak);
  put(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace pedilab
