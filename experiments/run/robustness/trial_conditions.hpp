#pragma once
// A trial's disturbances onto the simulated robot and the drive: the model errors (link masses,
// trunk COM, friction, servo gains, reference latency), the COM noise given to online replanning
// and the estimator that measures the COM. The robot returns to its nominal model first, so a
// trial never inherits the previous one's errors.

#include <string>

#include "core/driver/simulated_drive.hpp"
#include "experiments/run/robustness/trial_draw.hpp"

namespace pedilab {

// `draw` null: the nominal robot (the push capacity's drives).
void apply_trial_conditions(const TrialDraw* draw, const std::string& estimator, SimulatedDrive& sim,
                            DriveSettings& settings);

}  // namespace pedilab
