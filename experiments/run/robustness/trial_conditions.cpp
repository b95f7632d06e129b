#include "experiments/run/robustness/trial_conditions.hpp"

#include "core/driver/model_perturbation.hpp"

namespace pedilab {

void apply_trial_conditions(const TrialDraw* draw, const std::string& estimator, SimulatedDrive& sim,
                            DriveSettings& settings) {
  settings.estimator.kind = *parse_com_estimator(estimator);  // validated when the file was read
  ModelPerturbation p;  // empty: the robot as modelled
  if (draw) {
    p.mass_scale = draw->mass_scales;
    p.trunk_com_offset = draw->trunk_com_offset;
    if (draw->friction > 0.0) p.friction = draw->friction;
    p.servo_gain_scale = draw->servo_gain_scale;
    p.latency = draw->latency;
    settings.com_noise = {draw->com_noise, draw->noise_seed};
  }
  sim.robot.perturb(p);  // replaces the previous trial's errors
}

}  // namespace pedilab
