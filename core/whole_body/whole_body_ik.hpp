#pragma once
// Inverse kinematics including the COM (paper Sec. IV, eq. (29)-(34)) in the floating-base form:
// the COM, both foot poses (the support foot held: the pivot; the swing foot guided) and the trunk
// orientation are stacked into one task, solved by the singularity-robust (damped least-squares)
// inverse, iterated per time sample and warm-started from the previous sample.
//
// The damping is Sugihara's (T-RO 27(5), 2011): lambda = e^T e + bias, large far from the goal or
// at an unreachable target (robust), vanishing as the residual does (Newton-fast near the goal).
// Joint limits are enforced by clamping after every step; a target that needs a joint beyond its
// limit therefore stays unreached and is reported, never silently approximated.
//
// The one exception is the robot's stated trunk yield (robot.yaml `trunk_yield_deg`, 0 unless
// given): where the solve above fails, it is redone with the trunk's orientation weighted down
// (weighted least squares: what cannot be met goes to the trunk, 1e-4 of it to the legs) and the
// joints at a limit taken out of the Jacobian, so that the legs meet the COM and feet and the
// trunk turns as little as they leave it, at most the yield. MuJoCo's humanoid needs it: its hips
// adduct 5 deg, too little to carry the COM over the stance sole with an upright pelvis. Such a
// solve says so (IkResult::trunk_yielded, its residual the trunk's deviation), and the pipelines
// report the largest deviation.

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

struct IkSettings {
  // A solve succeeds when every task is within its tolerance.
  double position_tolerance = 1e-4;     // every position task [m]
  double orientation_tolerance = 1e-4;  // every orientation task [rad]
  // It goes on until every residual is below this [m, rad] or stops shrinking: finite
  // differences of the joint trajectory amplify the residual's sample-to-sample jitter by 1/dt^2,
  // so the inverse-dynamics check needs the exact solution. Warm-started at 1 kHz this costs no
  // extra step (one Newton step from the predicted start lands near 1e-11).
  double polish_tolerance = 1e-9;
  int max_iterations = 100;             // a cold start from the nominal posture takes ~10
  double damping_bias = 1e-8;           // lower bound of the damping [m^2]
};

enum class IkTask { Com, LeftFootPosition, LeftFootOrientation, RightFootPosition, RightFootOrientation, TrunkOrientation };
inline constexpr int kIkTaskCount = 6;
inline constexpr int kIkRows = 3 * kIkTaskCount;

struct IkResult {
  bool converged = false;
  int iterations = 0;                           // steps taken
  std::array<double, kIkTaskCount> residuals{};  // per task (IkTask order) [m] or [rad]
  IkTask worst = IkTask::Com;                   // the task furthest beyond (or nearest to) its tolerance
  double largest_residual = 0.0;                // max over tasks [m or rad]
  bool trunk_yielded = false;                   // solved with the trunk yielding (see the top of this file)
  double worst_residual() const { return residuals[static_cast<std::size_t>(worst)]; }
};

class IkWorkspace {
 public:
  explicit IkWorkspace(std::shared_ptr<const RobotModel> model);
  // The last solution (qpos): base position, base quaternion (w, x, y, z), joints in MJCF order.
  const Eigen::VectorXd& configuration() const { return q_; }
  // The robot data at the last solution, kinematics up to date.
  const RobotData& data() const { return data_; }
  // Since the last reset(): the largest trunk deviation a converged trunk-yielding solve left
  // [rad] and how many solves yielded.
  double trunk_yield_max() const { return trunk_yield_max_; }
  long trunk_yielded_solves() const { return trunk_yielded_solves_; }

 private:
  friend class WholeBodyIk;
  RobotData data_;
  Eigen::VectorXd q_;              // the iterate; after a solve, its solution at t_
  double t_ = 0.0;
  bool warm_ = false;
  bool converged_ = false;         // whether q_ converged
  double trunk_yield_max_ = 0.0;
  long trunk_yielded_solves_ = 0;
  Eigen::VectorXd q_last_;         // the last solution while q_ iterates
  Eigen::VectorXd q_previous_;     // the converged solution before, at t_previous_
  double t_previous_ = 0.0;
  bool has_previous_ = false;
  Eigen::VectorXd q_before_;       // and the one before that, at t_before_
  double t_before_ = 0.0;
  bool has_before_ = false;
  RobotData::Jacobian3 com_jacobian_;
  RobotData::Jacobian3 linear_;
  RobotData::Jacobian3 angular_;
  Eigen::Matrix<double, kIkRows, Eigen::Dynamic> jacobian_;  // active dofs only
  Eigen::Matrix<double, kIkRows, 1> error_;
  Eigen::Matrix<double, kIkRows, kIkRows> normal_;
  Eigen::LLT<Eigen::Matrix<double, kIkRows, kIkRows>> llt_;
  Eigen::Matrix<double, kIkRows, 1> multiplier_;
  Eigen::VectorXd step_;  // nv
  Eigen::VectorXd rate_;  // nv: the predictor's divided difference
  // The trunk-yielding solve's (sized once: active dofs n).
  Eigen::VectorXd q_start_;                                  // the iteration's start, for the retry
  Eigen::Matrix<double, kIkRows, Eigen::Dynamic> free_jacobian_;  // the trunk's rows weighted, joints at a limit zeroed
  Eigen::VectorXd active_step_;                                   // n
  std::vector<unsigned char> column_free_;                        // n
};

class WholeBodyIk {
 public:
  explicit WholeBodyIk(std::shared_ptr<const RobotModel> model, IkSettings settings = {});

  // Solves for `target` from the workspace's last solution (the nominal posture moved under the
  // target COM on the first call or after reset()), extrapolated in time by the quadratic through
  // the last three converged solutions (linearly from two) when the targets advance in time: at
  // 400 Hz it leaves one Newton step to do. A target at the instant of the last one (the other
  // limit at a seam) leaves that history as it is. The workspace keeps the final posture whether or not it
  // converged. Throws std::invalid_argument naming the field if the target is not finite.
  IkResult solve(const WholeBodyTarget& target, IkWorkspace& workspace) const;
  void reset(IkWorkspace& workspace) const;

  // One line for a failed solve: time, task (in support/swing terms), residual, tolerance.
  std::string describe_failure(const IkResult& result, const WholeBodyTarget& target) const;
  // The task's name for messages, e.g. "swing foot (left_foot) position".
  std::string task_name(IkTask task, const WholeBodyTarget& target) const;

  const RobotModel& model() const { return *model_; }
  const std::shared_ptr<const RobotModel>& model_ptr() const { return model_; }
  const IkSettings& settings() const { return settings_; }
  double tolerance(IkTask task) const;
  // The tolerance a result was judged by: the trunk's is the yield in a trunk-yielding solve.
  double tolerance(IkTask task, bool trunk_yielded) const;

 private:
  void evaluate_residuals(const WholeBodyTarget& target, IkWorkspace& ws, IkResult& result) const;
  void build_jacobian(IkWorkspace& ws) const;
  void clamp_to_limits(Eigen::VectorXd& q) const;
  void predict(double t, IkWorkspace& ws) const;
  IkResult iterate(const WholeBodyTarget& target, IkWorkspace& ws) const;
  IkResult iterate_trunk_yielding(const WholeBodyTarget& target, IkWorkspace& ws) const;
  void trunk_yielding_step(IkWorkspace& ws) const;

  std::shared_ptr<const RobotModel> model_;
  IkSettings settings_;
  std::vector<int> active_dofs_;       // the base's six and every joint not held
  std::vector<int> limited_joints_;    // indices into model().joints(), active and limited
  std::vector<int> limited_columns_;   // their columns in the active Jacobian
  double trunk_yield_ = 0.0;           // [rad], RobotSettings::trunk_yield
};

}  // namespace pedilab
