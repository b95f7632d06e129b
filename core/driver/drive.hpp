#pragma once
// A drive: a planned motion run on a RobotDriver by joint servo tracking of the whole-body IK's
// joint references, with nothing fed back but (online) the measured COM state at the interval
// boundaries.
//
//   playback  the whole motion planned beforehand (each interval from the previous one's planned
//             end state), then tracked: the paper's experiment.
//   online    at each interval boundary the planner plans the next interval from the measured
//             COM position and velocity and the measured sole centres (their heights from the
//             plan: the feet stand on the floor), with a fresh time origin: the stepwise property.
//             Before it plans, the settings' stepping layer may move the interval's foot
//             placement from the measured state (core/stepping/stepping_layer.hpp). With
//             settings.replan_every the planner also replans the rest of the interval from the
//             estimated state at that rate (0: every tick; never in the last kReplanGuard), the
//             replan applied at the tick that asked for it (its time in that tick's), so drives
//             stay deterministic: the rest's horizontal COM/ZMP is spliced into the interval's
//             plan, its swing, vertical COM and lift-off kept (OnlineSource::replan_rest).
//             A stepping layer that retargets in the swing (retargets_in_swing) is also asked
//             at every tick of an L/R interval until kSwingRetargetGuard before its end, before
//             any replan of that tick: a moved landing retargets the plan's swing in place
//             (SwingMotion::retarget) and its landed feet, and a replan plans the rest to it.
//             A timing layer's duration, once the foot is in the air, moves the touchdown (not
//             past the plan's T) and the interval ends there.
//             With such a layer a step also ends where its foot touches down (detected in the
//             second half of its swing), early or not: the next interval starts there, from the
//             measured state, the stepping layer's nominal state the plan's at that time.
//
// "Measured" is the settings' estimator: the simulator's truth, or KinematicComEstimator (joint
// encoders and IMU, from the stance sole: the interval's pivot), run every control step; online,
// the COM position given to the planner carries the settings' COM noise. Every sample records the
// estimate beside the truth. The feet's contact state comes from their force sensors
// (ContactDetector, every control step, either estimator) into ComEstimate::contact.
//
// Before t = 0 the robot stands for settle_time in the IK posture of the first sample (a fall
// there has a negative time); after the last interval it holds the last posture for hold_time.
// Each interval runs for round(T / control period) control periods (exact for the shipped
// scenarios). Every control step: the pushes' mean force over it, the references of the plan at
// its start, one driver step, the estimate, the recorded sample against the plan at its end, the
// fall check. A
// fall, an IK failure and (online) a refused plan end the run as a result; a diverging
// simulation throws SimulationDiverged.
//
// Every control period of the motion is timed (DriveResult::tick_seconds): the controller's part
// of it, what the robot's computer would do, without the driver's step. Online with
// settings.plan_ahead, each next interval is planned in a second thread (PlanAhead) and the
// boundary tick only picks it up.
//
// A Drive belongs to one thread (plan-ahead starts its own worker on first use); after the first
// run of a motion of a given length it runs the same length again without allocating (planners
// permitting: online mode calls plan()).

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/driver/drive_result.hpp"
#include "core/driver/contact_detector.hpp"
#include "core/driver/drive_settings.hpp"
#include "core/driver/gaussian_noise.hpp"
#include "core/driver/joint_references.hpp"
#include "core/driver/kinematic_com_estimator.hpp"
#include "core/driver/plan_ahead.hpp"
#include "core/driver/robot_driver.hpp"
#include "core/driver/stabilised_references.hpp"
#include "core/driver/tick_clock.hpp"
#include "core/planning/planner.hpp"
#include "core/stabiliser/stabiliser.hpp"
#include "core/stepping/stepping_layer.hpp"

namespace pedilab {

class Drive {
 public:
  // `driver` is used, not owned, and must outlive the Drive; `model` is the driver's model; `ik`
  // turns the plan into joint references.
  Drive(std::shared_ptr<const RobotModel> model, RobotDriver& driver, const IkSettings& ik = {});

  // Throws std::invalid_argument for bad settings or an empty plan, SimulationDiverged.
  const DriveResult& playback(std::span<const IntervalPlan> plans, const DriveSettings& settings);
  const DriveResult& online(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                            std::span<const StepCommand> commands, const DriveSettings& settings);

  const DriveResult& result() const { return result_; }
  RobotDriver& driver() { return driver_; }

  struct Source;  // where each interval's plan comes from (playback: the given plans; online: the planner)

 private:
  void run(Source& source, const DriveSettings& settings);
  void begin_result(const Source& source, const DriveSettings& settings);
  // Each returns false when the run ends there (a fall, an IK failure, a refused plan).
  bool settle(const DriveSettings& settings, const WholeBodyTarget& first);
  bool run_interval(Source& source, std::size_t k, const DriveSettings& settings, StepFoot& pivot);
  // The estimate a plan is made from: online, with the settings' COM noise (one draw per plan).
  ComEstimate observed_for_planning(const Source& source, const DriveSettings& settings);
  // Whether the interval's tick `tick` replans its rest (DriveSettings::replan_every), and the replan.
  bool replan_due(const Source& source, const DriveSettings& settings, const IntervalPlan& plan, int tick) const;
  void replan(Source& source, std::size_t k, int tick, int steps, const DriveSettings& settings);
  // The stepping layer's move of the step in flight at the interval's tick (retargets_in_swing);
  // true if the swing was retargeted. False with result_ ended (PlanFailed) if the layer refused.
  bool retarget_due(const Source& source, const IntervalPlan& plan, int tick) const;
  bool retarget_swing(Source& source, std::size_t k, int tick, const DriveSettings& settings, bool& moved);
  // With a layer that retargets in the swing: the swing foot touched down (ContactDetector) at the
  // interval's tick, in the second half of its swing, or a swing a timing layer shortened reached
  // its touchdown (SwingMotion::lands_at); the interval then ends there.
  bool touched_down_early(const Source& source, const IntervalPlan& plan, int tick) const;
  // Ends interval k at its tick (the touchdown): the record's T and realised landing, the source told.
  void end_early(Source& source, const IntervalPlan& plan, std::size_t k, int tick, IntervalRecord& record);
  void hold(const DriveSettings& settings, int last_interval);
  // Keeps the target's COM relative to the stance sole continuous across a replan (replan_blend).
  void blend_replan(WholeBodyTarget& target, StepFoot pivot);
  // Closed loop (a feedback stabiliser): the tick's stabilised references for the plan at local
  // time `local_end` of `plan` (the end of the coming tick); false on an IK failure.
  bool stabilise(const DriveSettings& settings, const IntervalPlan& plan, double local_end, StepFoot pivot,
                 bool at_rest);
  void start_stabiliser(const DriveSettings& settings);
  bool closed_loop(const DriveSettings& settings) const;
  bool run_closed_loop_interval(Source& source, const IntervalPlan& plan, std::size_t k, const DriveSettings& settings,
                                StepFoot pivot, int steps, int look_ahead_tick, IntervalRecord& record_k);
  // One driver step with the pushes of its start, recorded against last_target_.
  bool control_step(const DriveSettings& settings, int interval, bool holding);
  void record(const WholeBodyTarget& planned, int interval, bool holding, const Eigen::Vector2d& push);
  Eigen::Vector2d push_at(const DriveSettings& settings, double t) const;
  // `orientation`: the trunk's in the posture the robot was set down in.
  void start_estimate(const DriveSettings& settings, StepFoot stance, const Eigen::Vector3d& sole,
                      const Eigen::Quaterniond& orientation);
  void update_estimate(const DriveSettings& settings);  // after each driver step
  void simulator_estimate(const RobotMeasurement& m);  // the simulation's truth
  bool check_fall();

  RobotDriver& driver_;
  std::shared_ptr<const RobotModel> model_;
  WholeBodyIk ik_;
  IkWorkspace ik_workspace_;
  JointReferences references_;
  std::vector<IntervalPlan> online_plans_;
  std::vector<StepCommand> online_steps_;  // online: the commands as planned (the stepping layer's)
  std::unique_ptr<PlanAhead> plan_ahead_;  // started on the first plan-ahead drive
  TickClock tick_;
  std::optional<FallDetector> fall_detector_;
  KinematicComEstimator kinematic_estimator_;
  ContactDetector contact_detector_;  // every control step, whatever the estimator
  ComEstimate estimate_;  // this control step's, from the settings' estimator
  GaussianNoise com_noise_;
  DriveResult result_;
  Eigen::VectorXd hold_;  // joint references while settling and holding
  Eigen::VectorXd zero_;
  double time_ = 0.0;     // from the motion's start
  int steps_done_ = 0;    // control steps since the motion's start
  int last_replan_tick_ = 0;   // the current interval's tick of its last plan (0: the boundary)
  std::string replan_error_;   // a refused replan's reason (kept: its storage is reused)
  WholeBodyTarget last_target_;  // the plan at the end of the current step
  // Bumpless replans (DriveSettings::replan_blend): the IK target's COM offset from the replanned
  // one, decaying per tick, and the last target it is kept continuous with.
  struct ReplanBlend {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double decay = 0.0;  // exp(-dt / replan_blend)
    bool pending = false;
    bool has_last = false;
    Eigen::Vector3d last_com = Eigen::Vector3d::Zero();
    Feet last_feet;
  } blend_;
  // Closed loop: the stabiliser's workspace (made again only for another stabiliser), its
  // references and this tick's signals.
  std::unique_ptr<StabiliserWorkspace> stabiliser_workspace_;
  const Stabiliser* workspace_stabiliser_ = nullptr;
  StabilisedReferences stabilised_;
  BalanceReference balance_reference_;
  BalanceMeasurement balance_measurement_;
  BalanceCommand balance_command_;
  const IntervalPlan* last_plan_ = nullptr;  // closed loop: the interval being run, held about at the end
  StepFoot last_pivot_ = StepFoot::Left;
  bool stabiliser_started_ = false;
};

}  // namespace pedilab
