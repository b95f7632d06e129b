#pragma once
// A trial's disturbances onto the simulated robot and the drive: the model errors (link masses,
// trunk COM, friction, servo gains, reference latency), the sensor errors (latency, noise, bias of
// the ankle force/torque sensors and the IMU), the floor (tilt, a step under one foot), the COM
// noise given to online replanning and the estimator that measures the COM. The robot returns to
// its nominal model first, so a trial never inherits the previous one's errors.

#include <optional>
#include <string>

#include "core/driver/simulated_drive.hpp"
#include "experiments/run/trials/trial_draw.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

// The floor step of a trial: a box under the footholds of `foot` (the scenario's landing targets
// of that foot) from its first landing whose sole is clear of the foot's earlier soles (its start,
// and earlier landings that overlap one: a step shorter than the sole, walk-forward's first),
// their sole rectangles and 10 mm more on each side, shrunk to keep 1 mm clear of those earlier
// soles and 5 mm of every sole of the other foot: the foot steps up onto it and walks on it, the
// other foot never touches it. None if no landing is clear or nothing is left after the shrinking.
std::optional<FloorStep> floor_step_under(const Scenario& scenario, StepFoot foot, double height,
                                          const SoleGeometry& sole);

// The motion's duration: the sum of its steps' T [s].
double motion_duration(const Scenario& scenario);

// The trial's one push on the trunk: at its share of `scenario`'s duration, its impulse over its
// duration along its direction.
Push trial_push(const TrialDraw& draw, const Scenario& scenario);

// `draw` null: the nominal robot (the push capacity's drives). `scenario`: the trial's, for the
// floor step's place.
void apply_trial_conditions(const TrialDraw* draw, const std::string& estimator, const Scenario& scenario,
                            SimulatedDrive& sim, DriveSettings& settings);

}  // namespace pedilab
