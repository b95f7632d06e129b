#pragma once
// The desired boundary values of an interval from its step command (paper Sec. III, eq. (23)-(26)):
// what every planner is asked to reach, written once here.

#include <Eigen/Core>

#include "core/lipm/axis_types.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

struct DesiredZmpEnds {
  Eigen::Vector2d start;  // (25): kick from the kicking foot (S: the COM target)
  Eigen::Vector2d end;    // (26): carry the ZMP into the support foot (S: the COM target)
};

DesiredZmpEnds desired_zmp_ends(const StepCommand& command, const Feet& feet);

// Eq. (23)-(26) with the goal velocity (24), on one axis (0 = x, 1 = y).
BoundaryValues desired_boundary(const StepCommand& command, const PlannerState& state, int axis);

}  // namespace pedilab
