#pragma once
// The reference ZMP preview control tracks, sampled every dt from the start of the interval to
// plan through the command queue: in each interval the ZMP moves linearly from the desired start
// to the desired end of eq. (25)-(26) (L/R: the kicking sole centre to the support sole centre;
// S: the COM target, constant) over a double-support share of T, and holds the end for the rest
// (single support). Later commands start from the feet the earlier ones leave (each kicking foot
// lands on its target); beyond the end of the queue the last value is held.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"
#include "core/planning/step_targets.hpp"

namespace pedilab {

// Fills out[a][k], k = 0..count-1, with the reference of axis a at t = k dt (commands not empty,
// double_support_share in (0, 1]). `out` keeps its capacity: repeated calls with the same count
// do not allocate.
void sample_footstep_reference(const Feet& feet, std::span<const StepCommand> commands, double dt,
                               double double_support_share, int count,
                               std::array<std::vector<double>, 2>& out);

}  // namespace pedilab
