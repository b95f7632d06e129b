#pragma once
// Writes a parsed ZTK chain as a MuJoCo 2.2 MJCF model: a free-floating root, one hinge per revolute
// link, the file's masses, inertias and limits, box collision geometry and torque actuators.

#include <string>

#include "models/tools/ztk_model.hpp"

namespace pedilab::ztk {

struct MjcfOptions {
  std::string model_name;     // <mujoco model="...">
  std::string source_name;    // the ZTK file as named in the header comment (no directories)
  std::string licence_text;   // the source's licence, carried into the header comment
  double rated_torque = 0.0;  // actuator limit of every revolute joint [N m], > 0
  double gravity = 9.80665;   // standard gravity [m/s^2], the planner's default
};

// Collision geometry: every shape becomes the box bounding its vertices in its link frame (a sole
// polyhedron is exactly its box). Collisions are excluded between a link and its nearest
// ancestor that has geometry (links without geometry, such as the small joint links of a
// two-axis hip, do not separate neighbours) and between links whose boxes overlap in the initial
// pose; MuJoCo already excludes parent and child.
std::string write_mjcf(const Chain& chain, const MjcfOptions& options);

}  // namespace pedilab::ztk
