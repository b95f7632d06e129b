// The DCM reference over the command queue (see dcm_reference.hpp).
#include "baselines/dcm/dcm_reference.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/planning/planner.hpp"

namespace pedilab {

namespace {

bool stays(const StepCommand& c) { return c.foot == StepFoot::Stay; }

// The offset is along the support foot's own x.
Eigen::Vector2d support_vrp(const StepCommand& c, const Feet& feet, const DcmOptions& options) {
  const StepFoot support = other_foot(c.foot);
  return feet.of(support).head<2>() + Eigen::Rotation2Dd(feet.yaw_of(support)) * Eigen::Vector2d(options.vrp_offset_x, 0.0);
}

void land(const StepCommand& c, Feet& feet) {
  if (stays(c)) return;
  feet.of(c.foot) = c.target;
  feet.yaw_of(c.foot) = c.yaw;
}

double blend_duration(const StepCommand& c, const DcmOptions& options) {
  return stays(c) ? c.T : options.double_support_share * c.T;
}

// The omega of the interval after `previous`: the LIPM height it starts at.
double omega_after(const StepCommand& previous, std::size_t index, const PlannerSettings& settings) {
  const double height = previous.com_height - settings.ground_height;
  if (!(height > 0.0)) {
    throw InvalidCommand("com_height", fmt::format("must be above the ground, height {} (command {} of the queue)",
                                                   height, index));
  }
  return std::sqrt(settings.gravity / height);
}

// The fields of a look-ahead command the reference reads (the front one the contract checked).
void check_look_ahead(const StepCommand& c, std::size_t index) {
  if (!c.target.allFinite()) {
    throw InvalidCommand("target", fmt::format("must be finite numbers (command {} of the queue)", index));
  }
  if (!std::isfinite(c.T) || !(c.T > 0.0)) {
    throw InvalidCommand("T", fmt::format("must be > 0, got {} (command {} of the queue)", c.T, index));
  }
}

}  // namespace

DcmIntervalReference dcm_interval_reference(const Feet& start_feet, std::span<const StepCommand> commands,
                                            double omega, const PlannerSettings& settings,
                                            const DcmOptions& options) {
  const StepCommand& current = commands.front();
  DcmIntervalReference out;
  out.blend_duration = blend_duration(current, options);
  if (stays(current)) {
    out.vrp = out.blend_end_dcm = out.end_dcm = current.target.head<2>();
    out.final_stop = commands.size() == 1;
    return out;
  }
  Feet feet = start_feet;
  out.vrp = support_vrp(current, feet, options);
  land(current, feet);

  // The next switch DCM xi_1, summed forwards. A step's hold time D_k is known once the next
  // command's lead (the time from its start to its switch) is: it waits as `pending`.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 1.0;
  Eigen::Vector2d pending_vrp = Eigen::Vector2d::Zero();
  double pending_exponent = 0.0;  // w_k (T_k - lead_k): the hold within its own interval
  bool pending = false;
  const auto close_pending = [&](double next_lead_exponent) {
    const double f = std::exp(-(pending_exponent + next_lead_exponent));
    sum += weight * (1.0 - f) * pending_vrp;
    weight *= f;
  };
  double first_lead_exponent = 0.0;  // w_1 lead_1: from the end of this interval to the switch
  Eigen::Vector2d rest = Eigen::Vector2d::Zero();
  bool stopped = false;
  for (std::size_t k = 1; k < commands.size() && !stopped; ++k) {
    const StepCommand& c = commands[k];
    check_look_ahead(c, k);
    const double w = omega_after(commands[k - 1], k, settings);
    const double lead = options.switch_share * blend_duration(c, options);
    if (k == 1) first_lead_exponent = w * lead;
    if (pending) close_pending(w * lead);
    if (stays(c)) {
      rest = c.target.head<2>();  // at rest there, whatever follows
      stopped = true;
    } else {
      pending_vrp = support_vrp(c, feet, options);
      pending_exponent = w * (c.T - lead);
      pending = true;
      land(c, feet);
    }
  }
  if (!stopped) {
    rest = 0.5 * (feet.left.head<2>() + feet.right.head<2>());
    if (pending) close_pending(0.0);
  }
  const Eigen::Vector2d next_switch_dcm = sum + weight * rest;
  out.end_dcm = out.vrp + std::exp(-first_lead_exponent) * (next_switch_dcm - out.vrp);
  out.blend_end_dcm = out.vrp + std::exp(-omega * (current.T - out.blend_duration)) * (out.end_dcm - out.vrp);
  return out;
}

}  // namespace pedilab
