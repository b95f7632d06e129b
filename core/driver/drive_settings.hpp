#pragma once
// Settings of one drive (a planned motion run on a RobotDriver): settling before the motion,
// holding after it, pushes, the fall criteria, and what online replanning is given of the robot's
// state (the estimator, the noise of its COM), the contact detection from the foot sensors.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/driver/attitude_estimator.hpp"
#include "core/driver/contact_detector.hpp"
#include "core/driver/fall_detector.hpp"
#include "core/driver/replan_blend.hpp"

namespace pedilab {

// An external force on the trunk (at its COM), horizontal, world frame. A push of impulse J [N s]
// in direction theta over `duration` is {start, duration, J / duration * (cos theta, sin theta)}:
// the drive applies each control period the push's mean over that period, so the impulse given
// is force x duration exactly, however the push aligns with the periods.
struct Push {
  double start = 0.0;                             // [s] from the motion's start
  double duration = 0.0;                          // [s]
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // [N]
};

// Where the COM state given to online replanning comes from.
enum class ComEstimatorKind {
  Simulator,  // the simulation's truth: the multibody COM and its velocity, the sole centres
  Kinematic,  // joint encoders and the trunk's orientation (IMU): KinematicComEstimator
};
const char* to_string(ComEstimatorKind kind);  // "simulator", "kinematic"
std::optional<ComEstimatorKind> parse_com_estimator(std::string_view name);

struct ComEstimatorSettings {
  ComEstimatorKind kind = ComEstimatorKind::Simulator;
  // Cutoff of the kinematic estimator's first-order low-pass on the COM velocity [Hz]; see
  // kinematic_com_estimator.hpp for the choice.
  double velocity_cutoff = 20.0;
  // The kinematic estimator's trunk attitude from the IMU (attitude_estimator.hpp).
  AttitudeFilterSettings attitude;
};

// Gaussian noise on the COM position given to online replanning at each plan (boundary or replan):
// sd per axis (x, y, z), drawn from `seed` in a fixed order (plan by plan, x, y, z), the same on
// every platform: one trial, one seed, one noise.
struct ComNoise {
  double sd = 0.0;  // [m]
  std::uint64_t seed = 0;
};

// Online mode: plan each next interval ahead of time in a second thread (PlanAhead), `lead` before
// its boundary, from the predicted state there (the current plan's end state) instead of at the
// boundary from the measured state: what a planner slower than the control period needs. The
// first interval is planned before the motion starts (the robot standing). A plan not ready at
// its boundary is waited for: that boundary tick misses its deadline (plan_ahead_late).
struct PlanAheadSettings {
  double lead = 0.05;  // [s] before the boundary; at least one control period
};

class Stabiliser;
class SteppingLayer;

struct DriveSettings {
  // The robot stands in the IK posture of the first sample, holding it, this long before the
  // motion starts (t = 0): the contacts load and the servos take the weight.
  double settle_time = 0.5;  // [s]
  // After the last interval it holds the last posture this long: a robot that has not come to
  // rest falls here.
  double hold_time = 0.5;    // [s]
  std::vector<Push> pushes;
  FallSettings fall;
  ComEstimatorSettings estimator;
  // The feet's contact state from their sensors, every control step (ComEstimate::contact).
  ContactDetectorSettings contact;
  ComNoise com_noise;
  std::optional<PlanAheadSettings> plan_ahead;  // online mode only; none: plan at the boundary
  // The balance stabiliser between the plan and the whole-body IK, every control tick of the
  // motion and the hold (core/stabiliser/stabiliser.hpp). Used, not owned; nullptr or an open-loop
  // one (`none`): the joint servos track the plan's references alone, the paper's experiment.
  const Stabiliser* stabiliser = nullptr;
  // Online mode: the stepping layer that may move each interval's foot placement from the measured
  // state before the planner plans it (core/stepping/stepping_layer.hpp). Used, not owned; nullptr
  // or `none`: the commanded footsteps. Inactive in playback (the plans were made beforehand) and
  // with plan_ahead (planned from the predicted state, where the capture point's offset is 0).
  const SteppingLayer* stepping = nullptr;
  // Online mode: replan the rest of the current interval from the estimated state every this
  // many seconds (0: every control tick), besides the boundary; empty: at the boundaries only.
  // Not with plan_ahead (a planner too slow for the boundary is too slow for this), never in an
  // interval's last kReplanGuard seconds, applied at the tick that asked (see drive.hpp).
  std::optional<double> replan_every = std::nullopt;
  // Online mode with a feedback stabiliser: bumpless replans. A replan starts the plan at the
  // estimated state, so the IK's COM target would step by the tracking error (on a 1.6 deg floor
  // by the robot's lean on its feet, 5-13 mm: the robot hops and its feet slide). With a time
  // constant > 0 the target keeps its COM relative to the stance sole across the replan and passes
  // to the new plan's as exp(-t / replan_blend) (drive.hpp); 0: at once, as before. [s], [0, 2].
  double replan_blend = 0.0;
};

// No replan in an interval's last 20 ms: as T - t goes to 0 the rest's boundary map loses its
// hold on the goal (a ZMP offset moves x(T) by about omega^2 (T - t)^2 / 2 of itself, so a goal
// gap asks for a ZMP excursion growing as 1 / (T - t)^2), and a replan there could not act before
// the next boundary's plan anyway.
inline constexpr double kReplanGuard = 0.02;  // [s]
// A stepping layer that retargets the step in flight stops this long before its touchdown: the
// swing's last 50 ms bring the foot within 3 mm of the floor (a 2 cm lift over a 0.4 s swing),
// where a landing moved would scuff it, and a quintic over a shorter time asks for large
// accelerations.
inline constexpr double kSwingRetargetGuard = 0.05;  // [s]

// Throws std::invalid_argument naming the setting (e.g. "pushes[1].duration: must be > 0").
void check_drive_settings(const DriveSettings& settings);

}  // namespace pedilab
