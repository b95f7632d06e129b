// The drive loop shared by playback and online mode; they differ only in where each interval's
// plan comes from.
#include "core/driver/drive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

int steps_of(double duration, double dt) { return std::max(1, static_cast<int>(std::lround(duration / dt))); }

// The interval's tracking figures, after each of its control steps (open or closed loop alike).
void track_interval(const DriveSample& s, IntervalRecord& record) {
  if (s.zmp_defined) record.zmp_error_max = std::max(record.zmp_error_max, (s.zmp - s.planned.zmp).norm());
  record.com_error_max = std::max(record.com_error_max, (s.com.position - s.planned.com).norm());
  record.measured_end = s.com;
}

struct PlanCall {
  double seconds = 0.0;  // the planner's wall time
  bool ahead = false;    // planned ahead in the second thread
  bool late = false;     // ... and not ready at the boundary: the tick waited for it
  bool moved = false;    // the stepping layer moved the interval's foot placement
  SteppingSignals stepping;
};

// One replan inside an interval.
struct ReplanCall {
  double seconds = 0.0;    // the planner's wall time
  bool refused = false;    // the planner refused the rest (the interval's plan is kept)
  double zmp_jump = 0.0;   // |reference ZMP after - before| at the replan's time [m]
};

}  // namespace

struct Drive::Source {
  virtual ~Source() = default;
  virtual std::size_t size() const = 0;
  virtual double duration(std::size_t k) const = 0;
  virtual StepFoot first_pivot() const = 0;
  virtual WholeBodyTarget first_target(StepFoot pivot) const = 0;
  // True if plan() plans from the robot's state (then it is given the COM noise).
  virtual bool replans() const = 0;
  // The plan of interval k, started at time t from the estimated state `observed` (or picked up
  // from the plan-ahead thread); nullptr (with `error` set) if the planner refuses it.
  virtual const IntervalPlan* plan(std::size_t k, double t, const ComEstimate& observed, std::string& error,
                                   PlanCall& call) = 0;
  // Interval k's command as given (before any stepping layer).
  virtual const StepCommand& commanded(std::size_t k) const = 0;
  // A stepping layer other than `none` moves the foot placements.
  virtual bool steps_adjusted() const { return false; }
  virtual std::span<const IntervalPlan> plans() const = 0;
  // Online: replans the rest of interval k from its local time tau and the estimated state into
  // the interval's plan (AxisTrajectory::splice); on a refusal keeps the plan, `error` set.
  virtual void replan_rest(std::size_t, double, int, const ComEstimate&, std::string&, ReplanCall& call) { call = {}; }
  // Online with a stepping layer that retargets in the swing: the layer's landing for interval k
  // at its local time tau (absolute time t) from the estimated state; a moved one retargets the
  // plan's swing and landed feet. True if it moved; throws SteppingError if the layer refused.
  virtual bool retargets_swing() const { return false; }
  virtual bool retarget_swing(std::size_t, double, double, const ComEstimate&, SteppingSignals&) { return false; }
  // Interval k ended at its local time tau < T, at the swing foot's touchdown: the next boundary's
  // nominal state and handed-on acceleration are the plan's at tau, not its end state.
  virtual void ended_early(std::size_t, double) {}
  // Plan-ahead mode: starts planning interval k + 1 from interval k's predicted end (no-op else).
  virtual void look_ahead(std::size_t) {}
  virtual bool plans_ahead() const { return false; }
};

namespace {

struct PlaybackSource final : Drive::Source {
  explicit PlaybackSource(std::span<const IntervalPlan> p) : plans_(p) {}
  std::size_t size() const override { return plans_.size(); }
  double duration(std::size_t k) const override { return plans_[k].T; }
  StepFoot first_pivot() const override { return interval_pivot(plans_[0], StepFoot::Left); }
  WholeBodyTarget first_target(StepFoot pivot) const override { return plan_target(plans_[0], 0.0, 0.0, pivot); }
  bool replans() const override { return false; }
  const IntervalPlan* plan(std::size_t k, double, const ComEstimate&, std::string&, PlanCall& call) override {
    call = {};
    return &plans_[k];
  }
  const StepCommand& commanded(std::size_t k) const override { return plans_[k].command; }
  std::span<const IntervalPlan> plans() const override { return plans_; }
  std::span<const IntervalPlan> plans_;
};

struct OnlineSource final : Drive::Source {
  // `ahead`: plan each next interval ahead in that thread (nullptr: at the boundary). `steps`: the
  // commands as the planner gets them (the stepping layer's), kept by the Drive across runs.
  OnlineSource(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
               std::span<const StepCommand> commands, std::vector<IntervalPlan>& plans, PlanAhead* ahead,
               const SteppingLayer* stepping, std::vector<StepCommand>& steps)
      : planner_(planner),
        workspace_(workspace),
        initial_(initial),
        commands_(commands),
        plans_(plans),
        ahead_(ahead),
        // Planned ahead, the state is the prediction, where the capture point's offset is 0.
        stepping_(ahead || !stepping || stepping->identity() ? nullptr : stepping),
        steps_(steps) {
    plans_.resize(commands.size());
    steps_.assign(commands.begin(), commands.end());
  }
  const StepCommand& commanded(std::size_t k) const override { return commands_[k]; }
  bool steps_adjusted() const override { return stepping_ != nullptr; }
  std::size_t size() const override { return commands_.size(); }
  // The longest the interval may last: a timing stepping layer may lengthen it.
  double duration(std::size_t k) const override {
    return stepping_ ? stepping_->longest_duration(commands_[k]) : commands_[k].T;
  }
  StepFoot first_pivot() const override {
    return commands_[0].foot == StepFoot::Stay ? StepFoot::Left : other_foot(commands_[0].foot);
  }
  WholeBodyTarget first_target(StepFoot pivot) const override {
    WholeBodyTarget t;
    t.com = initial_.com.position;
    t.feet = initial_.feet;
    t.zmp = initial_.com.position.head<2>();
    t.phase = SupportPhase::Double;
    t.support = pivot;
    return t;
  }
  bool replans() const override { return true; }
  bool plans_ahead() const override { return ahead_ != nullptr; }
  void look_ahead(std::size_t k) override {
    // The predicted state at the boundary is what the boundary would be given if the robot
    // tracked the plan exactly: the plan's end state (COM, landed feet, acceleration).
    if (ahead_ && k + 1 < commands_.size()) {
      ahead_->submit(planner_, workspace_, plans_[k].end_state(), std::span<const StepCommand>(steps_).subspan(k + 1),
                     plans_[k + 1]);
    }
  }
  const IntervalPlan* plan(std::size_t k, double t, const ComEstimate& observed, std::string& error,
                           PlanCall& call) override {
    call = {};
    if (ahead_ && k > 0) return pick_up(k, error, call);
    PlannerState state;
    state.com = observed.com;
    // Measured sole centres on the floor: their heights and headings are the plan's (the feet stand
    // on it, turned as the IK was asked to).
    const Feet& planned = k == 0 ? initial_.feet : plans_[k - 1].feet_end;
    state.feet = planned;
    state.feet.left << observed.soles.left.head<2>(), planned.left.z();
    state.feet.right << observed.soles.right.head<2>(), planned.right.z();
    // The acceleration is the controller's own state, as a real robot's planner keeps it: the
    // previous plan's at its end (the measured one is a second difference of noisy positions), or
    // where it ended early.
    const PlannerState previous_end = k == 0 ? initial_ : previous_end_state(k - 1);
    if (k > 0) state.com_acceleration = previous_end.com_acceleration;
    const auto start = Clock::now();
    if (stepping_) {
      // Before the planner: the foot placement from the measured state against the one the plan
      // expected here (the previous plan's end, or its state where it ended early at a touchdown;
      // the initial state at the first boundary).
      const ComState nominal = previous_end.com;
      try {
        call.moved = stepping_->adjust({t, commands_[k], observed.com, nominal, state.feet}, steps_[k], call.stepping);
      } catch (const SteppingError& e) {  // a non-finite state: the run's result, as a refused plan
        call.seconds = seconds_since(start);
        error = fmt::format("steps[{}]: the stepping layer refused the measured state: {}", k, e.what());
        return nullptr;
      }
    }
    try {
      planner_.plan({state, std::span<const StepCommand>(steps_).subspan(k)}, workspace_, plans_[k]);
    } catch (const std::exception& e) {  // InvalidCommand, NumericalError: the run's result
      call.seconds = seconds_since(start);
      error = fmt::format("steps[{}]: the planner refused the measured state: {}", k, e.what());
      return nullptr;
    }
    call.seconds = seconds_since(start);
    return checked(k, error);
  }
  bool retargets_swing() const override { return stepping_ && stepping_->retargets_in_swing(); }
  void ended_early(std::size_t k, double tau) override {
    early_interval_ = k;
    early_end_ = tau;
  }
  // Interval k's plan where it ended: its end state, or its state at an early touchdown.
  PlannerState previous_end_state(std::size_t k) const {
    const IntervalPlan& plan = plans_[k];
    if (k != early_interval_) return plan.end_state();
    const PlanSample s = plan.sample(early_end_);
    PlannerState state;
    state.com = {s.com, s.com_velocity};
    state.feet = plan.feet_end;
    state.com_acceleration = s.com_acceleration.head<2>();
    return state;
  }
  bool retarget_swing(std::size_t k, double tau, double t, const ComEstimate& observed,
                      SteppingSignals& signals) override {
    IntervalPlan& current = plans_[k];
    const StepCommand& boundary = steps_[k];  // the interval's command as the layer left it
    if (!current.swing.active || boundary.foot == StepFoot::Stay) return false;
    const PlanSample planned = current.sample(tau);
    Feet feet = planned.feet;  // the kicking foot where the plan has it now
    const StepFoot stance = other_foot(boundary.foot);
    feet.of(stance).head<2>() = observed.soles.of(stance).head<2>();
    StepCommand moved;
    stepping_->adjust({t, boundary, observed.com, {planned.com, planned.com_velocity}, feet, tau}, moved, signals);
    const Eigen::Vector2d landing = moved.target.head<2>();
    // A timing layer's duration moves the touchdown once the foot is in the air: never past the
    // plan's T (the interval's COM ends there), nor sooner than kSwingRetargetGuard after this tick
    // (which ends the retargets: a touchdown is not chased from tick to tick); before lift-off the
    // timing stands.
    const double touchdown = tau > current.swing.lift_off
                                 ? std::clamp(moved.T, std::min(tau + kSwingRetargetGuard, current.T), current.T)
                                 : current.swing.lands_at();
    if (landing == current.swing.target.head<2>() && touchdown == current.swing.lands_at()) return false;
    current.swing.retarget(tau, landing, touchdown);
    current.feet_end.of(boundary.foot).head<2>() = landing;
    return true;
  }
  // The rest of the interval as a new interval of T - tau from the estimated COM: its own feet
  // (the support where it stands, the swing's start), its COM height (so omega is the
  // interval's: the pieces splice), the reference's ZMP and acceleration at tau (the ZMP start
  // weighed with q1 = kReplanZmpStartWeight, PlanRequest::zmp_start). Only the horizontal COM/ZMP
  // is replaced (intervals.csv's planned end stays the boundary plan's): the swing, the
  // vertical COM and the lift-off stay the interval's (the foot is where it is), the landing the
  // plan's (a layer that retargets in the swing has moved it before).
  void replan_rest(std::size_t k, double tau, int ticks_left, const ComEstimate& observed, std::string& error,
                   ReplanCall& call) override {
    call = {};
    IntervalPlan& current = plans_[k];
    const PlanSample before = current.sample(tau);
    PlanRequest request;
    request.state.com = observed.com;
    request.state.com.position.z() = current.start.com.position.z();
    request.state.feet = current.start.feet;
    // Once the foot has lifted the rest is single support: the kicking foot is given where the
    // support foot stands, so the "double support" a planner starts its interval with is the
    // support sole alone (planners with support constraints, mpc and mpc-herdt, hold the ZMP in
    // it; the relaxed QP's desired ZMP end and COM goal do not depend on the kicking foot).
    if (current.command.foot != StepFoot::Stay && tau > current.lift_off_time) {
      request.state.feet.of(current.command.foot) = current.start.feet.of(other_foot(current.command.foot));
      request.state.feet.yaw_of(current.command.foot) = current.start.feet.yaw_of(other_foot(current.command.foot));
    }
    request.state.com_acceleration = before.com_acceleration.head<2>();
    request.zmp_start = before.zmp;
    request.commands = std::span<const StepCommand>(steps_).subspan(k);
    StepCommand& command = steps_[k];
    const StepCommand kept = command;
    command.T = current.ends_at() - tau;
    if (command.foot != StepFoot::Stay) command.target = current.feet_end.of(command.foot);
    const auto start = Clock::now();
    try {
      planner_.plan(request, workspace_, rest_);
    } catch (const std::exception& e) {  // InvalidCommand, NumericalError
      command = kept;
      call.seconds = seconds_since(start);
      call.refused = true;
      error = fmt::format("steps[{}] at t = {:.3f} s: {}", k, tau, e.what());
      return;
    }
    command = kept;
    call.seconds = seconds_since(start);
    if (rest_.diagnostics.status != SolveStatus::Solved) {
      call.refused = true;
      error = fmt::format("steps[{}] at t = {:.3f} s: the rest is unsolved ({})", k, tau,
                          describe_outcome(rest_.diagnostics));
      return;
    }
    for (std::size_t a = 0; a < 2; ++a) {
      AxisPlan& axis = current.axes[a];
      // Room for a replan at every tick left at once (each keeps at most two pieces before its
      // time that the next one keeps too): the interval's first replan allocates, the others
      // splice in place.
      const std::size_t rest_pieces = rest_.axes[a].trajectory.pieces().size();
      axis.trajectory.reserve(axis.trajectory.pieces().size() + rest_pieces +
                              2 * static_cast<std::size_t>(ticks_left) + 2);
      axis.trajectory.splice(tau, rest_.axes[a].trajectory);
      axis.planned.zmp_end = rest_.axes[a].planned.zmp_end;
      axis.planned.com_end = rest_.axes[a].planned.com_end;
      axis.planned.velocity_end = rest_.axes[a].planned.velocity_end;
    }
    current.diagnostics.iterations += rest_.diagnostics.iterations;
    call.zmp_jump = (current.sample(tau).zmp - before.zmp).norm();
  }
  // The plan-ahead result: waited for if it is not ready (the late boundary tick's time has it).
  const IntervalPlan* pick_up(std::size_t k, std::string& error, PlanCall& call) {
    call.ahead = true;
    call.late = !ahead_->ready();
    const bool planned = ahead_->pick_up();
    call.seconds = ahead_->seconds();
    if (!planned) {
      error = fmt::format("steps[{}]: the planner refused the predicted state: {}", k, ahead_->error());
      return nullptr;
    }
    return checked(k, error);
  }
  const IntervalPlan* checked(std::size_t k, std::string& error) const {
    const PlanDiagnostics& d = plans_[k].diagnostics;
    if (d.status != SolveStatus::Solved) {  // never tracked as if it were a valid plan
      error = fmt::format("steps[{}]: the plan is unsolved ({})", k, describe_outcome(d));
      return nullptr;
    }
    return &plans_[k];
  }
  std::span<const IntervalPlan> plans() const override { return plans_; }

  const Planner& planner_;
  PlannerWorkspace& workspace_;
  PlannerState initial_;
  std::span<const StepCommand> commands_;
  std::vector<IntervalPlan>& plans_;
  PlanAhead* ahead_;
  const SteppingLayer* stepping_;  // nullptr: the commanded footsteps
  std::vector<StepCommand>& steps_;
  IntervalPlan rest_;  // a replan's rest of the interval, reused
  std::size_t early_interval_ = static_cast<std::size_t>(-1);  // the last interval that ended early
  double early_end_ = 0.0;                                    // ... at this local time
};

}  // namespace

Drive::Drive(std::shared_ptr<const RobotModel> model, RobotDriver& driver, const IkSettings& ik)
    : driver_(driver),
      model_(std::move(model)),
      ik_(model_, ik),
      ik_workspace_(model_),
      references_(ik_, ik_workspace_, driver.control_period()),
      kinematic_estimator_(model_, driver.control_period()),
      contact_detector_(model_->total_mass() * model_->gravity()),
      stabilised_(ik_, ik_workspace_, driver.control_period()) {
  if (&driver_.model() != model_.get()) throw std::invalid_argument("Drive: the driver runs another robot model");
  const auto n = static_cast<Eigen::Index>(model_->joints().size());
  hold_.setZero(n);
  zero_.setZero(n);
}

const DriveResult& Drive::playback(std::span<const IntervalPlan> plans, const DriveSettings& settings) {
  if (plans.empty()) throw std::invalid_argument("playback: no interval to drive");
  PlaybackSource source(plans);
  run(source, settings);
  return result_;
}

const DriveResult& Drive::online(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& initial,
                                 std::span<const StepCommand> commands, const DriveSettings& settings) {
  if (commands.empty()) throw std::invalid_argument("online: no command to drive");
  if (settings.plan_ahead && !plan_ahead_) plan_ahead_ = std::make_unique<PlanAhead>();
  OnlineSource source(planner, workspace, initial, commands, online_plans_,
                      settings.plan_ahead ? plan_ahead_.get() : nullptr, settings.stepping, online_steps_);
  try {
    run(source, settings);
  } catch (...) {  // SimulationDiverged: no plan may stay in flight on the caller's planner
    if (plan_ahead_ && plan_ahead_->busy()) plan_ahead_->pick_up();
    throw;
  }
  return result_;
}

Eigen::Vector2d Drive::push_at(const DriveSettings& settings, double t) const {
  // The pushes' mean over the control period [t, t + dt): a push covering part of it counts for
  // that share, so the impulse applied is each push's force x duration. Shares within 1e-9 of 0
  // or 1 are rounding of the period grid against the push's ends: a push aligned with the periods
  // applies exactly its force.
  const double dt = driver_.control_period();
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (const Push& p : settings.pushes) {
    const double overlap = std::min(t + dt, p.start + p.duration) - std::max(t, p.start);
    double share = overlap / dt;
    if (share < 1e-9) continue;
    if (share > 1.0 - 1e-9) share = 1.0;
    force += share * p.force;
  }
  return force;
}

void Drive::start_estimate(const DriveSettings& settings, StepFoot stance, const Eigen::Vector3d& sole,
                           const Eigen::Quaterniond& orientation) {
  const RobotMeasurement& m = driver_.measurement();
  contact_detector_ = ContactDetector(model_->total_mass() * model_->gravity(), settings.contact);
  contact_detector_.start(m);
  if (settings.estimator.kind == ComEstimatorKind::Kinematic) {
    kinematic_estimator_.start(m, stance, sole, settings.estimator.velocity_cutoff, settings.estimator.attitude,
                               orientation);
    kinematic_estimator_.set_standing(true);  // until the motion starts
    estimate_ = kinematic_estimator_.estimate();
  } else {
    simulator_estimate(m);
  }
  estimate_.contact = contact_detector_.contact();
}

void Drive::simulator_estimate(const RobotMeasurement& m) {
  estimate_.com = m.com;
  estimate_.soles.left = m.left.sole_centre;
  estimate_.soles.right = m.right.sole_centre;
  estimate_.trunk_orientation = m.base_orientation;
  set_dcm(estimate_, model_->gravity(), driver_.ground_height());
}

void Drive::update_estimate(const DriveSettings& settings) {
  const RobotMeasurement& m = driver_.measurement();
  if (settings.estimator.kind == ComEstimatorKind::Kinematic) {
    kinematic_estimator_.update(m);
    estimate_ = kinematic_estimator_.estimate();
  } else {
    simulator_estimate(m);
  }
  contact_detector_.update(m);
  estimate_.contact = contact_detector_.contact();
}

void Drive::record(const WholeBodyTarget& planned, int interval, bool holding, const Eigen::Vector2d& push) {
  const RobotMeasurement& m = driver_.measurement();
  DriveSample& s = result_.samples.emplace_back();
  s.planned = planned;
  s.planned.t = time_;
  s.interval = interval;
  s.holding = holding;
  s.com = m.com;
  s.estimated_com = estimate_.com;
  s.base_position = m.base_position;
  s.base_orientation = m.base_orientation;
  s.zmp = m.zmp;
  s.zmp_defined = m.zmp_defined;
  s.left_force = m.left.normal_force;
  s.right_force = m.right.normal_force;
  s.zmp_sensed = m.zmp_sensed;
  s.zmp_sensed_defined = m.zmp_sensed_defined;
  s.left_sensed_force = m.left.wrench.force.z();
  s.right_sensed_force = m.right.wrench.force.z();
  s.contact = estimate_.contact;
  // The detector's clock is the driver's; the record's the motion's.
  const double offset = time_ - m.time;
  for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
    s.contact_since[f == StepFoot::Left ? 0 : 1] = contact_detector_.since(f) + offset;
  }
  s.estimated_orientation = estimate_.trunk_orientation;
  s.estimated_dcm = estimate_.dcm;
  s.left_sole = m.left.sole_centre;
  s.right_sole = m.right.sole_centre;
  s.left_sole_yaw = m.left.yaw;
  s.right_sole_yaw = m.right.yaw;
  s.push = push;
  s.self_contact = m.self_contact;
  if (result_.closed_loop) {
    const BalanceCommand& c = balance_command_;
    s.stabiliser = {c.desired_zmp, c.dcm_error, c.com_offset.head<2>(), c.foot_tilt, c.foot_height_difference,
                    c.zmp_saturated};
  } else {
    s.stabiliser = {};
  }
  const auto column = static_cast<Eigen::Index>(result_.samples.size() - 1);
  result_.torques.col(column) = m.joint_torques;
  result_.joint_positions.col(column) = m.joint_positions;
}

bool Drive::check_fall() {
  if (auto fall = fall_detector_->check(driver_.measurement(), time_)) {
    result_.end = DriveEnd::Fell;
    result_.fall = std::move(fall);
    return true;
  }
  return false;
}

bool Drive::settle(const DriveSettings& settings, const WholeBodyTarget& first) {
  ik_.reset(ik_workspace_);
  const IkResult r = ik_.solve(first, ik_workspace_);
  if (!r.converged) {
    result_.end = DriveEnd::IkFailed;
    result_.failure = "the first posture: " + ik_.describe_failure(r, first);
    return false;
  }
  driver_.reset(ik_workspace_.configuration());
  const auto joints = model_->joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    hold_(static_cast<Eigen::Index>(j)) = ik_workspace_.configuration()(joints[j].qpos);
  }
  driver_.command(hold_, zero_);
  const auto base = ik_workspace_.configuration().segment<4>(model_->base_qpos() + 3);
  start_estimate(settings, first.support, first.feet.of(first.support),
                 Eigen::Quaterniond(base(0), base(1), base(2), base(3)));
  const double dt = driver_.control_period();
  const int steps = static_cast<int>(std::lround(settings.settle_time / dt));
  fall_detector_->start(driver_.measurement().com.position.z(), driver_.ground_height());
  for (int k = 0; k < steps; ++k) {
    driver_.step();
    update_estimate(settings);
    time_ = (k + 1 - steps) * dt;
    if (check_fall()) return false;
  }
  time_ = 0.0;
  fall_detector_->start(driver_.measurement().com.position.z(), driver_.ground_height());
  kinematic_estimator_.set_standing(false);
  return true;
}

void Drive::begin_result(const Source& source, const DriveSettings& settings) {
  const double dt = driver_.control_period();
  result_.end = DriveEnd::Completed;
  result_.fall.reset();
  result_.failure.clear();
  result_.control_period = dt;
  result_.ground_height = driver_.ground_height();
  result_.estimator = settings.estimator.kind;
  result_.contact = settings.contact;
  result_.timing = {};
  result_.samples.clear();
  result_.intervals.resize(source.size());
  for (IntervalRecord& r : result_.intervals) r = {};
  // Sized once for the whole run: the steps never allocate.
  int total = static_cast<int>(std::lround(settings.hold_time / dt));
  for (std::size_t k = 0; k < source.size(); ++k) total += steps_of(source.duration(k), dt);
  result_.samples.reserve(static_cast<std::size_t>(total));
  result_.tick_seconds.clear();
  result_.tick_seconds.reserve(static_cast<std::size_t>(total));
  result_.plan_ahead_late = 0;
  result_.closed_loop = closed_loop(settings);
  result_.stepping_active = source.steps_adjusted();
  result_.replans = 0;
  result_.replans_refused = 0;
  result_.replan_refusal.clear();
  result_.replan_zmp_jump_max = 0.0;
  for (Eigen::MatrixXd* per_joint : {&result_.torques, &result_.joint_positions}) {
    if (per_joint->cols() < total || per_joint->rows() != hold_.size()) per_joint->resize(hold_.size(), total);
  }
}

bool Drive::control_step(const DriveSettings& settings, int interval, bool holding) {
  const Eigen::Vector2d push = push_at(settings, time_);
  driver_.set_external_force({push.x(), push.y(), 0.0});
  const auto start = Clock::now();
  driver_.step();
  result_.timing.simulation += seconds_since(start);
  tick_.resume();  // the controller's part of the next tick starts with the measurement just taken
  update_estimate(settings);
  tick_.pause();
  time_ = (++steps_done_) * driver_.control_period();
  record(last_target_, interval, holding, push);
  return !check_fall();
}

bool Drive::run_interval(Source& source, std::size_t k, const DriveSettings& settings, StepFoot& pivot) {
  // The boundary tick: the estimate (timed in the last control step), the plan (or the plan-ahead
  // result), the first postures' IK and the first joint references.
  tick_.resume();
  IntervalRecord& record_k = result_.intervals[k];
  const RobotMeasurement& m = driver_.measurement();
  const ComEstimate observed = observed_for_planning(source, settings);
  record_k.estimated_start = observed.com;
  PlanCall call;
  const IntervalPlan* plan = source.plan(k, time_, observed, result_.failure, call);
  result_.timing.plan += call.seconds;
  if (!plan) {
    result_.end = DriveEnd::PlanFailed;
    return false;
  }
  // Planning ahead, the first interval is planned before the motion starts (the robot standing).
  if (k == 0 && source.plans_ahead()) {
    tick_.reset();
    tick_.resume();
  }
  if (call.late) ++result_.plan_ahead_late;
  if (k > 0) pivot = interval_pivot(*plan, pivot);
  if (settings.estimator.kind == ComEstimatorKind::Kinematic) {
    kinematic_estimator_.set_stance(pivot);
    estimate_ = kinematic_estimator_.estimate();
  }
  const double dt = driver_.control_period();
  const int steps = steps_of(plan->T, dt);
  // Plan-ahead: the tick that starts the next interval's plan (the interval's first if it is
  // shorter than the lead).
  const int look_ahead_tick =
      settings.plan_ahead ? std::max(0, steps - std::max(1, static_cast<int>(std::lround(settings.plan_ahead->lead / dt))))
                          : -1;
  last_replan_tick_ = 0;
  record_k.index = static_cast<int>(k);
  record_k.start_time = time_;
  record_k.T = steps * dt;
  record_k.planned_T = record_k.T;
  record_k.foot = plan->command.foot;
  record_k.planned_start = plan->start.com;
  record_k.measured_start = m.com;
  record_k.planned_end = plan->end_state().com;
  record_k.plan_seconds = call.seconds;
  record_k.planned_ahead = call.ahead;
  record_k.plan_ahead_late = call.late;
  record_k.commanded_target = source.commanded(k).target;
  // Where the plan puts the foot: the command after the stepping layer, or the planner's own
  // landing if it chooses footsteps (mpc-herdt).
  record_k.realised_target =
      plan->command.foot == StepFoot::Stay ? plan->command.target : plan->feet_end.of(plan->command.foot);
  record_k.stepping_moved = call.moved;
  record_k.stepping = call.stepping;
  const auto ik_failed = [&] {
    result_.end = DriveEnd::IkFailed;
    result_.failure = ik_.describe_failure(references_.failure(), references_.failed_target());
    return false;
  };
  if (closed_loop(settings)) {
    return run_closed_loop_interval(source, *plan, k, settings, pivot, steps, look_ahead_tick, record_k);
  }
  auto ik_start = Clock::now();
  const bool started = references_.begin(*plan, time_, pivot, steps);
  result_.timing.ik += seconds_since(ik_start);
  if (!started) return ik_failed();
  for (int i = 0; i < steps; ++i) {
    driver_.command(references_.position(), references_.velocity());
    last_target_ = references_.step_end_target();
    if (i == look_ahead_tick) source.look_ahead(k);
    result_.tick_seconds.push_back(tick_.finish());  // reserved for the whole run
    const bool standing = control_step(settings, static_cast<int>(k), false);
    track_interval(result_.samples.back(), record_k);
    if (!standing) return false;
    if (i + 1 < steps && touched_down_early(source, *plan, i + 1)) {
      end_early(source, *plan, k, i + 1, record_k);
      break;
    }
    if (i + 1 < steps) {
      tick_.resume();  // the next tick: the IK step ahead, then (loop top) its joint references
      ik_start = Clock::now();
      bool ok = references_.advance();
      result_.timing.ik += seconds_since(ik_start);
      if (!ok) return ik_failed();
      bool retargeted = false;
      if (retarget_due(source, *plan, i + 1) && !retarget_swing(source, k, i + 1, settings, retargeted)) return false;
      const bool replanned = replan_due(source, settings, *plan, i + 1);
      if (replanned) replan(source, k, i + 1, steps, settings);
      if (retargeted || replanned) {
        ik_start = Clock::now();
        ok = references_.refresh();  // the next posture from the replanned rest
        result_.timing.ik += seconds_since(ik_start);
        if (!ok) return ik_failed();
      }
    }
  }
  record_k.finished = true;
  return true;
}

ComEstimate Drive::observed_for_planning(const Source& source, const DriveSettings& settings) {
  ComEstimate observed = estimate_;
  if (source.replans() && settings.com_noise.sd > 0.0) {
    for (int a = 0; a < 3; ++a) observed.com.position(a) += settings.com_noise.sd * com_noise_.next();
  }
  return observed;
}

bool Drive::replan_due(const Source& source, const DriveSettings& settings, const IntervalPlan& plan, int tick) const {
  if (!source.replans() || !settings.replan_every || tick == 0) return false;
  const double dt = driver_.control_period();
  if (plan.ends_at() - tick * dt < kReplanGuard - 1e-9) return false;
  return (tick - last_replan_tick_) * dt >= *settings.replan_every - 1e-9;
}

void Drive::replan(Source& source, std::size_t k, int tick, int steps, const DriveSettings& settings) {
  const ComEstimate observed = observed_for_planning(source, settings);
  ReplanCall call;
  const double tau = tick * driver_.control_period();
  source.replan_rest(k, tau, steps - tick, observed, replan_error_, call);
  last_replan_tick_ = tick;
  result_.timing.plan += call.seconds;
  if (call.refused) {
    if (result_.replans_refused++ == 0) result_.replan_refusal = replan_error_;
    return;
  }
  ++result_.replans;
  blend_.pending = true;
  result_.replan_zmp_jump_max = std::max(result_.replan_zmp_jump_max, call.zmp_jump);
}

bool Drive::retarget_due(const Source& source, const IntervalPlan& plan, int tick) const {
  if (!source.retargets_swing() || !plan.swing.active || tick == 0) return false;
  return plan.ends_at() - tick * driver_.control_period() >= kSwingRetargetGuard - 1e-9;
}

bool Drive::retarget_swing(Source& source, std::size_t k, int tick, const DriveSettings& settings, bool& moved) {
  const ComEstimate observed = observed_for_planning(source, settings);
  IntervalRecord& record = result_.intervals[k];
  const double tau = tick * driver_.control_period();
  const auto start = Clock::now();
  try {
    moved = source.retarget_swing(k, tau, record.start_time + tau, observed, record.stepping);
  } catch (const SteppingError& e) {  // a non-finite state: the run's result, as a refused plan
    result_.timing.plan += seconds_since(start);
    result_.end = DriveEnd::PlanFailed;
    result_.failure = fmt::format("steps[{}] at t = {:.3f} s: the stepping layer refused the measured state: {}", k,
                                  tau, e.what());
    return false;
  }
  result_.timing.plan += seconds_since(start);
  if (moved) {
    const IntervalPlan& plan = source.plans()[k];
    record.realised_target = plan.feet_end.of(plan.command.foot);
    record.stepping_moved = record.realised_target != record.commanded_target || plan.swing.retimed;
    ++record.swing_retargets;
  }
  return true;
}

void Drive::hold(const DriveSettings& settings, int last_interval) {
  if (closed_loop(settings)) {
    // Still stabilised, about the last plan's end at rest.
    const int steps = static_cast<int>(std::lround(settings.hold_time / driver_.control_period()));
    for (int i = 0; i < steps; ++i) {
      tick_.resume();
      const bool ok = stabilise(settings, *last_plan_, last_plan_->T, last_pivot_, true);
      tick_.pause();
      if (!ok) {
        result_.end = DriveEnd::IkFailed;
        result_.failure = ik_.describe_failure(stabilised_.failure(), stabilised_.failed_target());
        return;
      }
      driver_.command(stabilised_.position(), stabilised_.velocity());
      if (!control_step(settings, last_interval, true)) return;
    }
    return;
  }
  // The posture the IK found for the plan's end, at rest.
  const auto joints = model_->joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    hold_(static_cast<Eigen::Index>(j)) = references_.configuration()(joints[j].qpos);
  }
  driver_.command(hold_, zero_);
  const int steps = static_cast<int>(std::lround(settings.hold_time / driver_.control_period()));
  for (int i = 0; i < steps; ++i) {
    if (!control_step(settings, last_interval, true)) return;
  }
}

bool Drive::closed_loop(const DriveSettings& settings) const {
  return settings.stabiliser != nullptr && !settings.stabiliser->open_loop();
}

void Drive::start_stabiliser(const DriveSettings& settings) {
  const Stabiliser& stabiliser = *settings.stabiliser;
  if (workspace_stabiliser_ != &stabiliser) {
    stabiliser_workspace_ = stabiliser.make_workspace();
    workspace_stabiliser_ = &stabiliser;
  }
  stabilised_.start();
  balance_command_ = {};
  stabiliser_started_ = false;
}

bool Drive::stabilise(const DriveSettings& settings, const IntervalPlan& plan, double local_end, StepFoot pivot,
                      bool at_rest) {
  const double dt = driver_.control_period();
  const PlanSample sample = plan.sample(std::clamp(local_end, 0.0, plan.T));
  BalanceReference& r = balance_reference_;
  r.t = time_ + dt;
  r.com = sample.com;
  r.com_velocity = at_rest ? Eigen::Vector3d::Zero() : sample.com_velocity;
  r.com_acceleration = at_rest ? Eigen::Vector3d::Zero() : sample.com_acceleration;
  r.zmp = at_rest ? sample.com.head<2>() : sample.zmp;
  r.feet = sample.feet;
  r.single_support = sample.single_support && !at_rest;
  r.support = sample.single_support ? sample.support : pivot;
  r.swing_vertical_velocity = at_rest ? 0.0 : plan.swing.velocity(local_end).z();

  const RobotMeasurement& m = driver_.measurement();
  BalanceMeasurement& b = balance_measurement_;
  b.t = time_;
  b.com = estimate_.com;
  b.omega = std::sqrt(model_->gravity() / std::max(estimate_.com.position.z() - driver_.ground_height(), 1e-3));
  // The ankle sensors' wrenches and the ZMP from them (zmp_sensed), the contact detector's state,
  // the estimator's attitude and the IMU's gyro: what a real robot measures.
  for (StepFoot f : {StepFoot::Left, StepFoot::Right}) {
    SensedFoot& sensed = b.feet[foot_index(f)];
    const FootMeasurement& foot = m.foot(f);
    sensed.sole_centre = estimate_.soles.of(f);
    sensed.sensor_position = foot.wrench.position;
    sensed.force = foot.wrench.force;
    sensed.torque = foot.wrench.torque;
    sensed.contact = estimate_.contact[foot_index(f)];
  }
  b.zmp = m.zmp_sensed;
  b.zmp_defined = m.zmp_sensed_defined;
  b.trunk_orientation = estimate_.trunk_orientation;
  b.gyro = m.imu.gyro;

  if (!stabiliser_started_) {
    settings.stabiliser->reset(r, b, *stabiliser_workspace_);
    stabiliser_started_ = true;
  }
  settings.stabiliser->step(r, b, *stabiliser_workspace_, balance_command_);
  WholeBodyTarget target = plan_target(plan, local_end, r.t, pivot);
  target.com = balance_command_.com;
  target.feet = balance_command_.feet;
  if (settings.replan_blend > 0.0) blend_replan(target, pivot);
  target.left_orientation = balance_command_.foot_orientation[0];
  target.right_orientation = balance_command_.foot_orientation[1];
  const auto ik_start = Clock::now();
  const bool ok = stabilised_.advance(target);
  result_.timing.ik += seconds_since(ik_start);
  return ok;
}

void Drive::blend_replan(WholeBodyTarget& target, StepFoot pivot) {
  // The COM relative to the stance sole is what the joints hold: kept across a replan, then let go.
  const Eigen::Vector3d relative = target.com - target.feet.of(pivot);
  if (blend_.pending && blend_.has_last) blend_.offset = (blend_.last_com - blend_.last_feet.of(pivot)) - relative;
  blend_.pending = false;
  target.com += blend_.offset;
  blend_.offset *= blend_.decay;
  blend_.last_com = target.com;
  blend_.last_feet = target.feet;
  blend_.has_last = true;
}

bool Drive::run_closed_loop_interval(Source& source, const IntervalPlan& plan, std::size_t k,
                                     const DriveSettings& settings, StepFoot pivot, int steps, int look_ahead_tick,
                                     IntervalRecord& record_k) {
  const double dt = driver_.control_period();
  last_plan_ = &plan;
  last_pivot_ = pivot;
  if (source.replans()) blend_.pending = true;  // a plan from the estimated state starts here
  for (int i = 0; i < steps; ++i) {
    if (i > 0) {
      tick_.resume();  // the boundary tick is running already
      bool retargeted = false;
      if (retarget_due(source, plan, i) && !retarget_swing(source, k, i, settings, retargeted)) return false;
      if (replan_due(source, settings, plan, i)) replan(source, k, i, steps, settings);
    }
    const double local_end = i + 1 >= steps ? plan.T : (i + 1) * dt;
    if (!stabilise(settings, plan, local_end, pivot, false)) {
      result_.end = DriveEnd::IkFailed;
      result_.failure = ik_.describe_failure(stabilised_.failure(), stabilised_.failed_target());
      return false;
    }
    driver_.command(stabilised_.position(), stabilised_.velocity());
    last_target_ = plan_target(plan, local_end, time_ + dt, pivot);
    if (i == look_ahead_tick) source.look_ahead(k);
    result_.tick_seconds.push_back(tick_.finish());
    const bool standing = control_step(settings, static_cast<int>(k), false);
    track_interval(result_.samples.back(), record_k);
    if (!standing) return false;
    if (i + 1 < steps && touched_down_early(source, plan, i + 1)) {
      end_early(source, plan, k, i + 1, record_k);
      break;
    }
  }
  record_k.finished = true;
  return true;
}

bool Drive::touched_down_early(const Source& source, const IntervalPlan& plan, int tick) const {
  if (!source.retargets_swing() || !plan.swing.active) return false;
  const double tau = tick * driver_.control_period();
  // A swing a timing layer shortened ends the interval where it lands, whatever the contacts say.
  if (plan.swing.retimed && tau >= plan.swing.lands_at() - 1e-9) return true;
  const double half_swing = plan.lift_off_time + 0.5 * (plan.ends_at() - plan.lift_off_time);
  return tau >= half_swing && contact_detector_.touched_down(plan.swing.foot);
}

void Drive::end_early(Source& source, const IntervalPlan& plan, std::size_t k, int tick, IntervalRecord& record) {
  record.T = tick * driver_.control_period();
  // The foot came down where its swing was then, short of the plan's landing.
  record.realised_target.head<2>() = plan.swing.position(record.T).head<2>();
  source.ended_early(k, record.T);
}

void Drive::run(Source& source, const DriveSettings& settings) {
  check_drive_settings(settings);
  const auto run_start = Clock::now();
  fall_detector_.emplace(*model_, settings.fall);
  com_noise_.seed(settings.com_noise.seed);
  begin_result(source, settings);
  time_ = 0.0;
  steps_done_ = 0;
  tick_.reset();
  StepFoot pivot = source.first_pivot();
  last_target_ = source.first_target(pivot);
  blend_ = {};
  blend_.decay = settings.replan_blend > 0.0 ? std::exp(-driver_.control_period() / settings.replan_blend) : 0.0;
  blend_.last_com = last_target_.com;  // the settling posture's: the first plan starts from it
  blend_.last_feet = last_target_.feet;
  blend_.has_last = true;
  const bool settled = settle(settings, last_target_);
  if (settled) {
    if (closed_loop(settings)) start_stabiliser(settings);
    bool going = true;
    for (std::size_t k = 0; k < source.size() && going; ++k) going = run_interval(source, k, settings, pivot);
    if (going) hold(settings, static_cast<int>(source.size()) - 1);
  }
  // A run that ended inside an interval may leave a plan in flight: it still uses the planner.
  if (plan_ahead_ && plan_ahead_->busy()) plan_ahead_->pick_up();
  result_.end_time = result_.samples.empty() ? time_ : result_.samples.back().planned.t;
  result_.plans = source.plans();
  result_.ik_trunk_yield_max = ik_workspace_.trunk_yield_max();
  result_.ik_trunk_yielded_solves = ik_workspace_.trunk_yielded_solves();
  result_.ik_near_misses = settled && closed_loop(settings) ? stabilised_.near_misses() : 0;
  result_.timing.total = seconds_since(run_start);
}

}  // namespace pedilab
