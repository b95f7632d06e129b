#pragma once
// The whole-body files of a run folder (`pedilab plan ... --whole-body`, the experiment runner):
// joints.csv, dynamics.csv, the metrics as JSON (merged by the caller under "whole_body") and the
// Fig. 7 / Fig. 14 plots.
//
//   joints.csv:   t, stretch, base_x, base_y, base_z, base_qw, base_qx, base_qy, base_qz, then one
//                 column per joint named as the MJCF joint [rad], MJCF order
//   dynamics.csv: t, stretch, zmp_x, zmp_y, fz, then tau_<joint> for every joint [m, N, N m];
//                 zmp_x and zmp_y are "nan" where fz <= 0 (no ZMP exists; flagged in the metrics)
// One row per whole-body sample (sample_plan_targets): each smooth stretch sampled on its own, so
// a seam or a lift-off has two rows at the same t, the last of one stretch and the first of the
// next (the left and the right limit).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/planning/interval_plan.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "experiments/robot/default_robot.hpp"  // default_robot_settings_path(), for the Python module's includers

namespace pedilab {

void write_joints_csv(const std::filesystem::path& path, const RobotModel& model, const JointTrajectory& joints);
void write_dynamics_csv(const std::filesystem::path& path, const RobotModel& model, const WholeBodyResult& result);

// The run's metrics (SI units, the violation integral in mm s): ZMP error, support margin and
// violation of the inverse-dynamics ZMP, its seam jumps, fz, peak |tau| per joint against its
// own limit, IK failures (count and the first messages), the sampling period.
nlohmann::json whole_body_metrics_json(const RobotModel& model, const WholeBodyResult& result);

struct WholeBodyCheck {
  std::vector<WholeBodyTarget> targets;
  WholeBodyResult result;
  nlohmann::json metrics;  // whole_body_metrics_json
};

// The check of a planned run without files (the Python module's): targets every
// kWholeBodySamplePeriod stretch by stretch (sample_plan_targets), the pipeline, the metrics.
WholeBodyCheck check_whole_body(std::shared_ptr<const RobotModel> model, std::span<const IntervalPlan> plans,
                                const WholeBodyOptions& options = {});

// The whole check of a planned run, for `pedilab plan --whole-body`: targets every
// kWholeBodySamplePeriod stretch by stretch (sample_plan_targets), the pipeline, joints.csv and
// dynamics.csv in `folder`, the plots in `folder`/plots unless `plots` is false;
// options.ground_height should be the planner's. Throws std::runtime_error for I/O, PlotError for
// plots. IK failures are not thrown: they are in the metrics ("ik.failures" > 0, "ik.ok" false)
// and the caller should fail the run on them.
WholeBodyCheck run_whole_body_check(const std::filesystem::path& folder, std::shared_ptr<const RobotModel> model,
                                    std::span<const IntervalPlan> plans, bool plots, const std::string& title,
                                    const WholeBodyOptions& options = {});

}  // namespace pedilab
