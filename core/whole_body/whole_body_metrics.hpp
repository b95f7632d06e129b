#pragma once
// Per-run figures of the whole-body check: the inverse-dynamics ZMP against the planned ZMP and
// the support region, the vertical force, peak joint torques against each joint's limit, IK failures.

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/metrics/margin_figures.hpp"
#include "core/robot/robot_model.hpp"
#include "core/robot/torque_peak.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

// The inverse-dynamics results of a run, one column per sample.
struct DynamicsSeries {
  Eigen::Matrix2Xd zmp;              // [m]; NaN where zmp_defined is 0
  Eigen::VectorXd fz;                // vertical external force [N]
  Eigen::Matrix3Xd force;            // total external force [N]
  Eigen::Matrix3Xd moment;           // its moment about the world origin [N m]
  Eigen::MatrixXd torques;           // joints (model().joints() order) x samples [N m]
  std::vector<unsigned char> zmp_defined;
  Eigen::VectorXd base_residual;     // see InverseDynamicsSample
};

struct IkFailure {
  double t = 0.0;
  IkTask task = IkTask::Com;
  double residual = 0.0;   // [m] or [rad]
  double tolerance = 0.0;
  int iterations = 0;
  std::string message;     // WholeBodyIk::describe_failure
};

using JointTorquePeak = TorquePeak;

struct WholeBodyMetrics {
  std::size_t samples = 0;
  double duration = 0.0;                  // [s]
  // Each sample stands for half the time to each neighbour (time-weighted RMS).
  // Inverse-dynamics ZMP minus planned ZMP, Euclidean, over samples with fz > 0 [m].
  double zmp_error_max = 0.0;
  double zmp_error_max_time = 0.0;
  double zmp_error_rms = 0.0;
  // Signed distance of the inverse-dynamics ZMP to the support region (positive inside), linear
  // between consecutive samples of a stretch (core/metrics/margin_profile.hpp): a seam's or a
  // lift-off's jump takes no time; a stretch next to a sample with fz <= 0 counts as outside.
  // Its least over the samples (+inf without any ZMP).
  MarginFigures zmp_margin;
  // The ZMP's jump between the two samples of an interval seam (its left and right limits) [m].
  double zmp_seam_jump_max = 0.0;
  // The ground can only push: fz <= 0 anywhere is flagged.
  double fz_min = 0.0;                    // [N]
  double fz_min_time = 0.0;
  std::size_t fz_nonpositive_samples = 0;
  bool fz_negative() const { return fz_nonpositive_samples > 0; }
  std::vector<JointTorquePeak> torque_peaks;  // every joint, model order, against its own limit
  double torque_ratio_max = 0.0;          // max over joints of |tau| / the joint's limit
  std::string torque_ratio_max_joint;
  double torque_ratio_max_limit = 0.0;    // that joint's limit [N m]
  std::string torque_ratio_max_limit_source;  // TorqueLimit::source
  std::size_t joints_over_rating = 0;     // joints above their limit
  double base_residual_max = 0.0;         // wrench-sharing consistency [N, N m]
  // IK
  std::vector<IkFailure> ik_failures;
  int ik_iterations_max = 0;              // over warm-started samples (all but the first)
  double ik_trunk_yield_max = 0.0;        // the trunk's deviation where it yielded [rad] (IkWorkspace)
  long ik_trunk_yielded_samples = 0;
};

// Fills everything but the IK figures from the targets and their dynamics. Targets of one stretch
// (WholeBodyTarget::stretch) are consecutive; a stretch ends where the next begins, at the same time.
void measure_dynamics(const RobotModel& model, std::span<const WholeBodyTarget> targets,
                      const DynamicsSeries& dynamics, WholeBodyMetrics& metrics);

}  // namespace pedilab
