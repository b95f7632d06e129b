#pragma once
// The stabiliser contract: every control tick, between the plan and the whole-body IK, a
// stabiliser reads the plan's reference (COM, COM velocity, ZMP, feet, contact phase) and the
// robot's measurement (estimated COM and DCM, foot force/torque sensors, IMU) and returns the
// corrected references the IK and the joint servos get (COM, sole poses, the support it stands
// on). It is shared by every planner: the drive applies it whichever planner made the plan.
//
// The same pattern as the planners' (core/planning/planner.hpp): a configured Stabiliser is
// immutable and may be shared between threads; its state (integrators, filters, offsets) lives in
// the StabiliserWorkspace it makes, one per drive, preallocated: step() allocates nothing. step()
// is a template method: the shared checks (a non-finite input or output is never passed on) run
// around the stabiliser's own correct().

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/geometry/support_region.hpp"
#include "core/planning/foreign_workspace.hpp"
#include "core/stabiliser/balance_signals.hpp"

namespace pedilab {

// What a robot gives every stabiliser (the robot layer fills it: stabiliser_settings_for).
struct AnkleLimits {
  double roll = 0.0;   // [N m] the largest torque the stance ankle's roll servo can give
  double pitch = 0.0;  // [N m] ... its pitch servo
};
struct AnkleStiffness {
  double roll = 0.0;   // [N m/rad] the servo's proportional gain about the roll axis
  double pitch = 0.0;  // [N m/rad] ... about the pitch axis
};

struct StabiliserSettings {
  double mass = 0.0;             // [kg]
  double gravity = 9.80665;      // [m/s^2]
  double ground_height = 0.0;    // [m]
  double control_period = 0.0;   // [s]
  double com_height = 0.0;       // nominal COM height above the ground [m]
  SoleGeometry sole;             // the sole rectangle about its centre (both feet)
  // The ankle (where its roll and pitch axes meet) from the sole centre, sole frame [m]: the CoP
  // the ankle's torque moves is measured from it.
  std::array<Eigen::Vector3d, 2> ankle_from_sole{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<AnkleLimits, 2> ankle_limits{};
  std::array<AnkleStiffness, 2> ankle_stiffness{};

  double weight() const { return mass * gravity; }
  double omega() const;  // sqrt(g / com_height)
};

// Throws std::invalid_argument naming the first bad setting.
void check_stabiliser_settings(const StabiliserSettings& settings);

// A stabiliser's output or input was not finite: never passed on silently.
class StabiliserError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Stabiliser;

class StabiliserWorkspace {
 public:
  virtual ~StabiliserWorkspace() = default;

 private:
  friend class Stabiliser;
  const Stabiliser* owner_ = nullptr;
};

class Stabiliser {
 public:
  explicit Stabiliser(const StabiliserSettings& settings) : settings_(settings) { check_stabiliser_settings(settings_); }
  virtual ~Stabiliser() = default;
  Stabiliser(const Stabiliser&) = delete;
  Stabiliser& operator=(const Stabiliser&) = delete;

  std::unique_ptr<StabiliserWorkspace> make_workspace() const;

  // The robot stands still at `reference` (before a drive's motion starts): clears every state.
  void reset(const BalanceReference& reference, const BalanceMeasurement& measured, StabiliserWorkspace& workspace) const;
  // One control tick. Throws StabiliserError for a non-finite input or result, ForeignWorkspace
  // for another stabiliser's workspace.
  void step(const BalanceReference& reference, const BalanceMeasurement& measured, StabiliserWorkspace& workspace,
            BalanceCommand& out) const;

  // True for the open-loop stabiliser (`none`): the drive then keeps its own reference path, the
  // paper's experiment bit for bit.
  virtual bool open_loop() const { return false; }

  const StabiliserSettings& settings() const { return settings_; }

 protected:
  virtual std::unique_ptr<StabiliserWorkspace> new_workspace() const = 0;
  virtual void restart(const BalanceReference& reference, const BalanceMeasurement& measured,
                       StabiliserWorkspace& workspace) const = 0;
  // On entry `out` holds the reference passed through (COM, feet, level soles, the plan's phase).
  virtual void correct(const BalanceReference& reference, const BalanceMeasurement& measured,
                       StabiliserWorkspace& workspace, BalanceCommand& out) const = 0;

 private:
  void check_owner(const StabiliserWorkspace& workspace) const;
  StabiliserSettings settings_;
};

// A stabiliser whose workspace is of type W: the downcast done once, after the owner check.
template <class W>
class StabiliserWith : public Stabiliser {
 public:
  using Stabiliser::Stabiliser;

 protected:
  virtual void reset_state(const BalanceReference& reference, const BalanceMeasurement& measured, W& workspace) const = 0;
  virtual void stabilise(const BalanceReference& reference, const BalanceMeasurement& measured, W& workspace,
                         BalanceCommand& out) const = 0;
  virtual std::unique_ptr<W> create_workspace() const { return std::make_unique<W>(); }

 private:
  std::unique_ptr<StabiliserWorkspace> new_workspace() const final { return create_workspace(); }
  void restart(const BalanceReference& reference, const BalanceMeasurement& measured,
               StabiliserWorkspace& workspace) const final {
    reset_state(reference, measured, static_cast<W&>(workspace));
  }
  void correct(const BalanceReference& reference, const BalanceMeasurement& measured, StabiliserWorkspace& workspace,
               BalanceCommand& out) const final {
    stabilise(reference, measured, static_cast<W&>(workspace), out);
  }
};

// The reference passed through unchanged: what `none` returns and every correction starts from.
void pass_through(const BalanceReference& reference, BalanceCommand& out);

}  // namespace pedilab
