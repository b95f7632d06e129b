#pragma once
// The planner contract: "given the current COM state, the feet, and the queue of step commands
// (the current one and those after it), plan the next interval and return its COM/ZMP trajectory
// plus diagnostics". Every planner (the paper's relaxed solver and every baseline) implements it.
//
// A configured Planner is immutable and safe to share between threads; all scratch space lives in
// the PlannerWorkspace it creates, one per thread. plan() is a template method: the shared steps
// (command checks, the desired boundary values of eq. (23)-(26), omega, the vertical COM, the
// swing foot, lift-off, NaN guard) run for every planner; a planner fills in only the horizontal
// COM/ZMP trajectories.

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/foreign_workspace.hpp"
#include "core/planning/interval_plan.hpp"
#include "core/planning/settings.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

// A command the planner cannot accept (thrown before any planning happens).
class InvalidCommand : public std::invalid_argument {
 public:
  InvalidCommand(std::string key, const std::string& reason);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The planned motion is not finite: never passed on silently.
class NumericalError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A commanded horizontal COM velocity over time, for planners that track one (mpc-herdt): the
// input a walk given by velocity commands feeds in. Time t from the start of the planned interval.
class VelocityReference {
 public:
  virtual ~VelocityReference() = default;
  virtual Eigen::Vector2d at(double t) const = 0;  // [m/s], world x and y
};

struct PlanRequest {
  PlannerState state;                     // reached or measured COM state and the feet, t = 0
  std::span<const StepCommand> commands;  // front(): the interval to plan; the rest: look-ahead
  // None: a planner that tracks a velocity takes the one the step commands imply (its header says how).
  const VelocityReference* velocity = nullptr;
  // A replan inside an interval (the drive's --replan-every): the ZMP the rest of the interval
  // starts from, the reference in force when it was asked. begin_interval makes it the desired
  // xZ0 with the weight kReplanZmpStartWeight, so the relaxed QP keeps the ZMP near continuous (a
  // planner that replaces the weights keeps q1 by hold_zmp_start). Empty at a boundary.
  std::optional<Eigen::Vector2d> zmp_start = std::nullopt;
};

// q1 of a replan's ZMP start (the relaxed cost weighs xZ0's deviation from the reference ZMP by
// 1/q1). Measured on UT-mu2 walk-forward online with dcm-tracking, replanned every tick: 1e-6
// (held exactly, jump 0.3 um) leaves the rest only xZT to act with, the goal gives way, the COM
// drifts from the footsteps and the IK stops at 1.10 s; 0.1 completes with jumps of at most
// 1.9 mm a tick (1: 3.0 mm, 10: 12 mm, ZMP error RMS 12.3 / 19.0 / 61.8 mm).
inline constexpr double kReplanZmpStartWeight = 0.1;

// q1 of a replan where the request gives its ZMP start (for planners that choose their weights).
inline void hold_zmp_start(const PlanRequest& request, RelaxationWeights& weights) {
  if (request.zmp_start) weights.q1 = kReplanZmpStartWeight;
}

class Planner;

// A planner's scratch space. It belongs to the planner that made it: plan() refuses a workspace
// another planner made (ForeignWorkspace).
class PlannerWorkspace {
 public:
  virtual ~PlannerWorkspace() = default;

 private:
  friend class Planner;
  const Planner* owner_ = nullptr;
};

class Planner {
 public:
  // Throws std::invalid_argument for bad settings (check_planner_settings).
  explicit Planner(const PlannerSettings& settings) : settings_(settings) { check_planner_settings(settings_); }
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // A workspace for this planner (one per thread).
  std::unique_ptr<PlannerWorkspace> make_workspace() const;

  // Plans request.commands.front() in a workspace this planner made. Throws InvalidCommand for a
  // bad request, NumericalError if the result is not finite, ForeignWorkspace for another
  // planner's workspace. A solver that did not converge is reported in out.diagnostics.
  void plan(const PlanRequest& request, PlannerWorkspace& workspace, IntervalPlan& out) const;

  const PlannerSettings& settings() const { return settings_; }

  // True for planners whose formulation holds the LIPM ZMP inside the support region as a hard
  // constraint (the conformance suite then checks that it does).
  virtual bool constrains_zmp_to_support() const { return false; }

  // Planners that choose the landing of an L/R step themselves (PlannerTraits::chooses_footsteps)
  // set out.feet_end.of(foot) in plan_horizontal, within this region: where `kicking` may land
  // with the other foot at `support` (world frame). The others land on the command's target (the
  // default, std::nullopt).
  virtual std::optional<SupportRegion> landing_region(StepFoot kicking, const Eigen::Vector2d& support) const {
    (void)kicking;
    (void)support;
    return std::nullopt;
  }

 protected:
  virtual std::unique_ptr<PlannerWorkspace> new_workspace() const = 0;

  // Fill out.axes[a].trajectory and out.axes[a].planned (and out.diagnostics) for both axes. On
  // entry out.axes[a].problem holds the interval problem of eq. (23)-(26), out.start and
  // out.command are set, and out.feet_end holds the command's landing, which a planner that
  // chooses footsteps replaces by its own (the swing then goes there).
  virtual void plan_horizontal(const PlanRequest& request, PlannerWorkspace& workspace,
                               IntervalPlan& out) const = 0;

 private:
  PlannerSettings settings_;
};

// A planner whose workspace is of type W: does the downcast once, in one place.
template <class W>
class PlannerWith : public Planner {
 public:
  using Planner::Planner;

 protected:
  // Planners whose workspace needs constructor arguments override this.
  virtual std::unique_ptr<W> create_workspace() const {
    if constexpr (std::is_default_constructible_v<W>) {
      return std::make_unique<W>();
    } else {
      throw std::logic_error("PlannerWith: this planner must override create_workspace()");
    }
  }
  virtual void plan_axes(const PlanRequest& request, W& workspace, IntervalPlan& out) const = 0;

 private:
  std::unique_ptr<PlannerWorkspace> new_workspace() const final { return create_workspace(); }
  // plan() has checked that this planner made the workspace, so it is a W.
  void plan_horizontal(const PlanRequest& request, PlannerWorkspace& workspace,
                       IntervalPlan& out) const final {
    plan_axes(request, static_cast<W&>(workspace), out);
  }
};

// The shared first and last steps of plan(), exposed for tests and for planners that need them.
void begin_interval(const PlanRequest& request, const PlannerSettings& settings, IntervalPlan& out);
void finish_interval(const PlannerSettings& settings, IntervalPlan& out);

}  // namespace pedilab
