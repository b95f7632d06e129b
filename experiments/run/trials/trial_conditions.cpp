#include "experiments/run/trials/trial_conditions.hpp"

#include <algorithm>
#include <numbers>
#include <vector>

#include "core/driver/model_perturbation.hpp"

namespace pedilab {

namespace {

constexpr double kStepMargin = 0.01;        // [m] beyond the footholds' soles
constexpr double kEarlierClearance = 0.001;  // [m] from the foot's soles before the step
constexpr double kOtherClearance = 0.005;    // [m] from the other foot's soles

struct Rectangle {
  Eigen::Vector2d min, max;
  bool empty() const { return !(min.array() < max.array()).all(); }
  bool overlaps(const Rectangle& o) const { return (min.array() < o.max.array()).all() && (o.min.array() < max.array()).all(); }
};

Rectangle sole_at(const Eigen::Vector3d& centre, const SoleGeometry& sole, double grow) {
  const Eigen::Vector2d half(0.5 * sole.length + grow, 0.5 * sole.width + grow);
  return {centre.head<2>() - half, centre.head<2>() + half};
}

// `box` shrunk along the axis and side that loses the least of it, until it clears `keep_out`.
void clear_of(Rectangle& box, const Rectangle& keep_out) {
  if (box.empty() || !box.overlaps(keep_out)) return;
  Rectangle best{{0, 0}, {0, 0}};
  double best_area = -1.0;
  for (int axis = 0; axis < 2; ++axis) {
    for (bool from_below : {true, false}) {
      Rectangle candidate = box;
      if (from_below) {
        candidate.min(axis) = keep_out.max(axis);
      } else {
        candidate.max(axis) = keep_out.min(axis);
      }
      const double area = candidate.empty() ? 0.0 : (candidate.max - candidate.min).prod();
      if (area > best_area) {
        best_area = area;
        best = candidate;
      }
    }
  }
  box = best;
}

}  // namespace

std::optional<FloorStep> floor_step_under(const Scenario& scenario, StepFoot foot, double height,
                                          const SoleGeometry& sole) {
  // The foot's soles before the step (its start, landings that overlap an earlier sole) stay off it.
  std::vector<Rectangle> earlier{sole_at(scenario.initial.feet.of(foot), sole, kEarlierClearance)};
  std::optional<Rectangle> box;
  for (const StepCommand& c : scenario.steps) {
    if (c.foot != foot) continue;
    const Rectangle landing = sole_at(c.target, sole, kEarlierClearance);
    if (!box && std::any_of(earlier.begin(), earlier.end(), [&](const Rectangle& e) { return e.overlaps(landing); })) {
      earlier.push_back(landing);
      continue;
    }
    const Rectangle r = sole_at(c.target, sole, kStepMargin);
    if (!box) {
      box = r;
    } else {
      box->min = box->min.cwiseMin(r.min);
      box->max = box->max.cwiseMax(r.max);
    }
  }
  if (!box) return std::nullopt;
  for (const Rectangle& e : earlier) clear_of(*box, e);
  std::vector<Rectangle> other{sole_at(scenario.initial.feet.of(other_foot(foot)), sole, kOtherClearance)};
  for (const StepCommand& c : scenario.steps) {
    if (c.foot == other_foot(foot)) other.push_back(sole_at(c.target, sole, kOtherClearance));
  }
  for (const Rectangle& o : other) clear_of(*box, o);
  if (box->empty()) return std::nullopt;
  return FloorStep{box->min, box->max, height};
}

double motion_duration(const Scenario& scenario) {
  double t = 0.0;
  for (const StepCommand& c : scenario.steps) t += c.T;
  return t;
}

Push trial_push(const TrialDraw& draw, const Scenario& scenario) {
  return Push{draw.push_time_share * motion_duration(scenario), draw.push_duration, draw.push_force()};
}

void apply_trial_conditions(const TrialDraw* draw, const std::string& estimator, const Scenario& scenario,
                            SimulatedDrive& sim, DriveSettings& settings) {
  settings.estimator.kind = *parse_com_estimator(estimator);  // validated when the file was read
  ModelPerturbation p;  // empty: the robot as modelled
  if (draw) {
    p.mass_scale = draw->mass_scales;
    p.trunk_com_offset = draw->trunk_com_offset;
    if (draw->friction > 0.0) p.friction = draw->friction;
    p.servo_gain_scale = draw->servo_gain_scale;
    p.latency = draw->latency;
    settings.com_noise = {draw->com_noise, draw->noise_seed};
    SensorPerturbation& s = p.sensors;
    s.latency = draw->sensor_latency;
    s.force_sd = draw->force_noise;
    s.torque_sd = draw->torque_noise;
    s.gyro_sd = draw->gyro_noise;
    s.accelerometer_sd = draw->accelerometer_noise;
    s.gyro_bias = draw->gyro_bias;
    s.accelerometer_bias = draw->accelerometer_bias;
    s.noise_seed = draw->sensor_noise_seed;
    p.floor_tilt = draw->floor_tilt_deg * std::numbers::pi / 180.0;
    p.floor_tilt_axis = draw->floor_tilt_axis_deg * std::numbers::pi / 180.0;
    if (draw->floor_step > 0.0) {
      p.floor_step = floor_step_under(scenario, draw->floor_step_foot, draw->floor_step, sim.robot.model().sole_geometry());
    }
  }
  sim.robot.perturb(p);  // replaces the previous trial's errors
}

}  // namespace pedilab
