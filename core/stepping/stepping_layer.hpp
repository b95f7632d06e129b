#pragma once
// The stepping layer contract: at each interval boundary of an online drive, before the planner
// plans the interval, a stepping layer may move the interval's foot placement (the command's
// target of an L/R step) from the measured state. It is shared by every planner: the drive applies
// it whichever planner plans, and the planner gets the moved command as if it had been commanded.
// A layer that retargets_in_swing() is also asked at every control tick of the step in flight and
// the drive moves the swing to its landing (core/driver/drive.hpp).
//
// The same pattern as the stabilisers' (core/stabiliser/stabiliser.hpp): a configured
// SteppingLayer is immutable and may be shared between threads. A layer is stateless from one
// boundary to the next: what it decides from is in its input (the measured state, the state the
// plan expected there, the stance foot), so it needs no workspace and adjust() allocates nothing.
// adjust() is a template method: the shared checks run around the layer's own move(): a
// non-finite input or output is never passed on, a stay command (S) is never moved, and only the
// target is a layer's to change (and the duration T, for a layer that adapts the step's timing).

#include <stdexcept>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

// What a robot gives every stepping layer (stepping_settings_for: from its planner settings).
struct SteppingSettings {
  double gravity = 9.80665;    // [m/s^2]
  double ground_height = 0.0;  // [m]
  SoleGeometry sole;           // the sole rectangle about its centre (both feet)
  // The longer leg's reach, hip to sole centre, legs straight (core/robot/model_planner_settings.hpp) [m].
  double leg_reach = 0.0;
  // [m] The robot's narrowest stance (PlannerSettings::narrowest_stance); 0: the sole's width.
  double narrowest_stance = 0.0;
};

// Throws std::invalid_argument naming the first bad setting (a leg reach of 0: no robot model).
void check_stepping_settings(const SteppingSettings& settings);

// One boundary (or, for a layer that retargets in the swing, one control tick of the interval):
// the command to adjust and what the layer may read.
struct SteppingInput {
  double t = 0.0;                  // the time from the motion's start [s]
  StepCommand commanded;           // the command as given (what `none` passes on); in the swing, the
                                   // interval's as the layer left it at the boundary
  ComState measured;               // the estimated COM state (the planner's start at a boundary)
  ComState nominal;                // what the plan expected here: at a boundary the previous plan's
                                   // end state (the initial state at the first), in the swing the
                                   // interval's plan at t
  Feet feet;                       // the measured sole centres (heights: the plan's); in the swing
                                   // the kicking foot's is where the plan has it at t
  double elapsed = 0.0;            // the interval's local time: 0 at its boundary, in the swing the
                                   // time since it began [s] (commanded.T - elapsed: the time left)
};

// What a layer reports about a boundary (recorded per interval; sim.csv's stepping signals).
struct SteppingSignals {
  // The horizontal capture point measured minus the one the plan expected [m]: xi = c + v / omega,
  // omega = sqrt(g / (z_c - ground)) at the nominal COM height. Zero for layers that do not read it.
  Eigen::Vector2d capture_point_offset = Eigen::Vector2d::Zero();
  bool clipped = false;  // the layer's placement was clipped to the leg's reach or the no-crossing limit
};

// A layer's output or input was not finite: never passed on silently.
class SteppingError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class SteppingLayer {
 public:
  explicit SteppingLayer(const SteppingSettings& settings) : settings_(settings) { check_stepping_settings(settings_); }
  virtual ~SteppingLayer() = default;
  SteppingLayer(const SteppingLayer&) = delete;
  SteppingLayer& operator=(const SteppingLayer&) = delete;

  // `out` gets the command the planner plans: input.commanded with the layer's target (and T).
  // Returns true if the target (or T) differs from the commanded one. Throws SteppingError for a
  // non-finite input or result, a layer that changed more than an L/R step's target (and, timing
  // layers, T within (0, longest_duration]).
  bool adjust(const SteppingInput& input, StepCommand& out, SteppingSignals& signals) const;

  // The longest the interval of `commanded` may last once adjusted (the drive sizes its buffers by
  // it): the commanded T, or a timing layer's bound.
  virtual double longest_duration(const StepCommand& commanded) const { return commanded.T; }

  // True for `none`: the commanded footsteps, never moved.
  virtual bool identity() const { return false; }

  // True if the drive also calls adjust() at every control tick of an L/R interval (until
  // kSwingRetargetGuard before its end) and moves the landing of the step in flight.
  virtual bool retargets_in_swing() const { return false; }

  const SteppingSettings& settings() const { return settings_; }

 protected:
  // On entry `out` holds input.commanded (an L or R step) and `signals` zero. The layer sets
  // out.target (x, y; z is kept: the foot lands on the floor), a timing layer out.T as well.
  virtual void move(const SteppingInput& input, StepCommand& out, SteppingSignals& signals) const = 0;
  // The layer may change the step's duration (SteppingTraits::moves_timing says so in the registry).
  virtual bool moves_timing() const { return false; }

 private:
  SteppingSettings settings_;
};

}  // namespace pedilab
