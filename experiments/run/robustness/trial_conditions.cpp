#include "experiments/run/robustness/trial_conditions.hpp"

namespace pedilab {

void apply_trial_conditions(const TrialDraw*, const std::string&, SimulatedDrive&, DriveSettings&) {
  // Filled in with the driver's perturbation interface (core/driver) when it lands.
}

}  // namespace pedilab
