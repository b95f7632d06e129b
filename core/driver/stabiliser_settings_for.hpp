#pragma once
// What every stabiliser is told of a simulated robot (core/stabiliser/stabiliser.hpp), read off
// its model and its servos as they run, so that a new robot needs no stabiliser settings:
// mass and gravity of the model; the sole rectangle of robot.yaml; the COM height at the nominal
// posture standing on the soles; per foot the ankle, i.e. the two hinge joints nearest the foot
// body on its chain to the trunk whose axes are horizontal at the nominal posture (the one nearer
// x is roll, nearer y pitch), its position from the sole centre (the midpoint of the two joints'
// anchors), and each servo's stiffness (kp) and smaller torque limit.

#include "core/driver/mujoco_robot.hpp"
#include "core/stabiliser/stabiliser.hpp"

namespace pedilab {

// Throws ConfigError naming the robot file and foot when a foot has no two horizontal hinges.
StabiliserSettings stabiliser_settings_for(const MujocoRobot& robot);

}  // namespace pedilab
