#include "experiments/run/stages/whole_body_stage.hpp"

#include <chrono>

#include "core/metrics/margin_profile.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "core/whole_body/whole_body_target.hpp"
#include "experiments/run/stages/margin_columns.hpp"

namespace pedilab {

struct WholeBodyStage::Measurement {
  const WholeBodyResult* result = nullptr;
  double check_seconds = 0.0;
  const WholeBodyMetrics& metrics() const { return result->metrics; }
};

namespace {

using Measurement = WholeBodyStage::Measurement;

struct WholeBodyStageWorkspace final : StageWorkspace {
  explicit WholeBodyStageWorkspace(const std::shared_ptr<const RobotModel>& model) : check(model) {}
  WholeBodyWorkspace check;
  std::vector<WholeBodyTarget> targets;
  WholeBodyResult result;
};

Cell count(std::size_t n) { return static_cast<double>(n); }

ColumnTable<Measurement> whole_body_columns(const RobotModel& robot) {
  ColumnTable<Measurement> t("wb.");
  t.add("status", "", "ok, or the first IK failure (ik failed: ...)", [](const Measurement& m) -> Cell {
    return m.result->ik_ok() ? std::string("ok") : "ik failed: " + m.metrics().ik_failures.front().message;
  });
  t.add("ik_failures", "count", "samples the IK did not reach",
        [](const Measurement& m) -> Cell { return count(m.metrics().ik_failures.size()); });
  t.add("samples", "count", "whole-body samples", [](const Measurement& m) -> Cell { return count(m.metrics().samples); });
  t.add("zmp_error_max", "m", "largest distance of the inverse-dynamics ZMP from the planned ZMP",
        [](const Measurement& m) -> Cell { return m.metrics().zmp_error_max; });
  t.add("zmp_error_rms", "m", "time-weighted RMS of that distance",
        [](const Measurement& m) -> Cell { return m.metrics().zmp_error_rms; });
  add_margin_columns(t, "the inverse-dynamics ZMP", [](const Measurement& m) -> const MarginFigures& {
    return m.metrics().zmp_margin;
  });
  t.add("zmp_seam_jump_max", "m", "the inverse-dynamics ZMP's largest jump at an interval seam",
        [](const Measurement& m) -> Cell { return m.metrics().zmp_seam_jump_max; });
  t.add("fz_min", "N", "least vertical ground force", [](const Measurement& m) -> Cell { return m.metrics().fz_min; });
  t.add("fz_nonpositive_samples", "count", "samples with fz <= 0 (no ZMP)",
        [](const Measurement& m) -> Cell { return count(m.metrics().fz_nonpositive_samples); });
  t.add("torque_ratio_max", "1", "largest |tau| / the joint's own limit over the joints and samples",
        [](const Measurement& m) -> Cell { return m.metrics().torque_ratio_max; });
  t.add("torque_ratio_max_joint", "", "the joint where it is largest",
        [](const Measurement& m) -> Cell { return m.metrics().torque_ratio_max_joint; });
  t.add("joints_over_rating", "count", "joints above their limit",
        [](const Measurement& m) -> Cell { return count(m.metrics().joints_over_rating); });
  t.add("ik_iterations_max", "count", "most IK iterations of a warm-started sample",
        [](const Measurement& m) -> Cell { return static_cast<double>(m.metrics().ik_iterations_max); });
  for (std::size_t j = 0; j < robot.joints().size(); ++j) {
    t.add("tau_peak." + robot.joints()[j].name, "N m", "peak |tau| of the joint " + robot.joints()[j].name,
          [j](const Measurement& m) -> Cell {
            const auto& peaks = m.metrics().torque_peaks;
            return j < peaks.size() ? Cell(peaks[j].peak) : Cell();
          });
  }
  t.add("check_time_us", "us", "wall time of the stage (IK and inverse dynamics of every sample)",
        [](const Measurement& m) -> Cell { return m.check_seconds * 1e6; });
  return t;
}

}  // namespace

WholeBodyStage::WholeBodyStage(const StageSettings& settings) : settings_(settings) {
  if (!settings_.robot) throw std::invalid_argument("the whole-body stage needs a robot model");
  table_ = std::make_unique<const ColumnTable<Measurement>>(whole_body_columns(*settings_.robot));
  declare_columns(table_->specs());
}

WholeBodyStage::~WholeBodyStage() = default;

std::unique_ptr<StageWorkspace> WholeBodyStage::new_workspace() const {
  return std::make_unique<WholeBodyStageWorkspace>(settings_.robot);
}

void WholeBodyStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  const auto start = std::chrono::steady_clock::now();
  auto& ws = own<WholeBodyStageWorkspace>(workspace);
  sample_plan_targets(point.run.plans, kWholeBodySamplePeriod, ws.targets);
  run_whole_body(settings_.robot, ws.targets, {{}, settings_.planner.ground_height}, ws.check, ws.result);
  const Measurement m{&ws.result, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  table_->fill(m, cells);
}

}  // namespace pedilab
