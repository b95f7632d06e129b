#pragma once
// The planned motion of one interval, whichever planner made it: horizontal COM/ZMP per axis, the
// vertical COM (eq. (9)), both feet (eq. (27)-(28)) and the support region, evaluable at any t in
// [0, T] (local time; every interval starts at t = 0).

#include <array>
#include <string>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/lipm/axis_trajectory.hpp"
#include "core/lipm/axis_types.hpp"
#include "core/lipm/interval_solution.hpp"
#include "core/planning/foot_support.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

// One horizontal axis: the relaxed problem as posed (initial state, desired values, weights) and
// the boundary values the planned trajectory actually reaches.
struct AxisPlan {
  IntervalProblem problem;
  // The boundary values the planner reached, as it defines them: xGT = x(T), vT = v(T) always;
  // xZ0 = zmp(0); xZT is the ZMP's end value: zmp(T) for most planners, but for the paper's ZMP
  // function (10) the parameter xZT it decays toward (zmp(T) = xZT + (xZ0 - xZT) e^{-beta w T}),
  // which is what the paper's relaxation and its reported ZMP gaps refer to.
  BoundaryValues planned;
  AxisTrajectory trajectory;
  double zmp_entry_time = -1.0;    // first time the ZMP lies in the support sole on this axis; < 0: never
};

// Eq. (9): zG(t) = zG0 + (zGT - zG0) (t/T - sin(2 pi t/T) / (2 pi)); zero velocity at both ends.
struct VerticalProfile {
  double start = 0.0;
  double end = 0.0;
  double duration = 0.0;
  Eigen::Vector3d evaluate(double t) const;  // z, z', z''
};

// Eq. (27)-(28): the kicking foot rests until lift-off Ts, then swings to its target.
struct SwingMotion {
  bool active = false;              // false for S intervals
  StepFoot foot = StepFoot::Stay;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double lift_off = 0.0;            // Ts
  double duration = 0.0;            // T
  double height = 0.0;              // hK
  // The foot's heading at lift-off and landing [rad]; it turns on the profile of eq. (27), the
  // shorter way round.
  double start_yaw = 0.0;
  double target_yaw = 0.0;
  // Set by retarget(): from `retarget_time` on, the horizontal path is the quintic
  // `retarget_path` (rows: coefficients of (t - retarget_time)^0..5, columns x, y); before it the
  // planned profile, to the target it had at the first retarget in the air (`profile_target`).
  bool retargeted = false;
  double retarget_time = 0.0;
  Eigen::Matrix<double, 6, 2> retarget_path = Eigen::Matrix<double, 6, 2>::Zero();
  Eigen::Vector2d profile_target = Eigen::Vector2d::Zero();
  // Set by retarget() with a new touchdown time (a timing layer in flight): the foot lands at
  // `touchdown` instead of T, and from `retime_time` on its height and yaw are the quintics
  // `retime_path` (rows: coefficients of (t - retime_time)^0..5, columns z, yaw) to the landing at
  // rest; the horizontal path is then always a quintic to the landing at `touchdown`.
  bool retimed = false;
  double retime_time = 0.0;
  double touchdown = 0.0;
  Eigen::Matrix<double, 6, 2> retime_path = Eigen::Matrix<double, 6, 2>::Zero();

  Eigen::Vector3d position(double t) const;
  double yaw(double t) const;
  // d/dt position on the swing [Ts, T] (its ends as one-sided limits: the landing speed is
  // velocity(T)); zero before lift-off, after landing and for S intervals.
  Eigen::Vector3d velocity(double t) const;
  // When the foot lands: T, or the touchdown a timing layer moved it to in flight.
  double lands_at() const { return retimed ? touchdown : duration; }
  bool airborne(double t) const { return active && t > lift_off && t < lands_at(); }
  // Moves the landing to `landing` (x, y; its height kept) from local time t in [0, T): before
  // lift-off only the target changes; in the air the horizontal path becomes a quintic from the
  // path's position, velocity and acceleration at t to the landing at rest at lands_at() (continuous to the
  // acceleration: the joints see no jump), the vertical path and the yaw as they were. Only the
  // latest quintic is kept (fixed size): evaluated before the latest retarget the path is the
  // planned profile, what was driven there only up to the first retarget.
  void retarget(double t, const Eigen::Vector2d& landing);
  // The same, landing at `new_touchdown` in (t, T] instead (a step shortened in flight; it may be
  // lengthened back up to T): in the air the height and the yaw become quintics from their
  // position, velocity and acceleration at t to the landing at rest then (the height never
  // below the lower of the start's and the target's); before lift-off the timing is kept and only
  // the target changes. A touchdown equal to the current one is retarget(t, landing).
  void retarget(double t, const Eigen::Vector2d& landing, double new_touchdown);

 private:
  // The horizontal position, velocity and acceleration at t (columns).
  Eigen::Matrix<double, 2, 3> horizontal(double t) const;
  // The height and the yaw (rows), their position, velocity and acceleration at t (columns), in
  // the air.
  Eigen::Matrix<double, 2, 3> height_and_yaw(double t) const;
};

// Where a diverged plan's COM was farthest from the support region (SolveStatus::Diverged).
struct ComExcursion {
  double distance = 0.0;  // [m] horizontal distance of the COM from the support region of its time
  double time = 0.0;      // [s] local time of that sample
  double reach = 0.0;     // [m] the bound it exceeds (com_reach_bound)
};

struct PlanDiagnostics {
  SolveStatus status = SolveStatus::Solved;
  int iterations = 0;               // summed over both axes where a solver iterates
  double constraint_violation = 0.0;
  const char* detail = "";
  bool zmp_entered_support = true;  // false: the ZMP never entered the support sole before T and
                                    // the foot lifted at the fallback time
  ComExcursion com_excursion;       // set with SolveStatus::Diverged (core/planning/com_reach.hpp)

  // Adds one solve's diagnostics (an axis, or one of an interval's QPs): iterations summed, the
  // largest violation (a NaN sticks), and the first failure's status and detail kept (while all
  // are solved, the detail is the latest solve's).
  void merge(const SolveDiagnostics& part);
};

// Why an interval ended as it did: the solver's detail, or for a diverged plan where and how far
// its COM went ("the COM 0.412 m from the support region at t = 0.500 s, beyond the reach 0.210 m").
std::string outcome_detail(const PlanDiagnostics& diagnostics);
// "<status>: <outcome_detail>", for messages ("diverged: the COM 0.412 m ...").
std::string describe_outcome(const PlanDiagnostics& diagnostics);

struct PlanSample {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  Feet feet;
  bool single_support = false;
  StepFoot support = StepFoot::Stay;  // the supporting foot in single support; Stay in double
};

// Boundary values read off a trajectory: zmp(0), zmp(T), x(T), v(T).
BoundaryValues trajectory_boundary(const AxisTrajectory& trajectory);

struct IntervalPlan {
  StepCommand command;
  double T = 0.0;
  double omega = 0.0;
  PlannerState start;               // COM state and feet at t = 0
  Feet feet_end;                    // feet at t = T (the kicking foot landed)
  std::array<AxisPlan, 2> axes;     // x, y
  VerticalProfile vertical;
  SwingMotion swing;
  double lift_off_time = 0.0;       // Ts (0 for S intervals)
  PlanDiagnostics diagnostics;

  PlanSample sample(double t) const;
  // Where the interval ends: T, or the touchdown a timing layer moved its swing to in flight.
  double ends_at() const { return swing.active ? swing.lands_at() : T; }
  // Double support (hull of both soles) until lift-off, the support sole while the foot swings.
  SupportRegion support_region(double t, const SoleGeometry& sole) const;
  // The COM state and feet the next interval starts from: the planned goal state (xGT, vT per
  // axis, the vertical COM at rest at its end height) and the landed feet.
  PlannerState end_state() const;
};

}  // namespace pedilab
