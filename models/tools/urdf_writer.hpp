#pragma once
// Writes a parsed ZTK chain as a URDF: the root link first, then each link after the joint that
// carries it, in MuJoCo's body order; the file's masses, inertias, frames and limits, box collision
// geometry and the rated torque as every joint's effort limit.

#include <string>

#include "models/tools/ztk_model.hpp"

namespace pedilab::ztk {

struct UrdfOptions {
  std::string model_name;     // <robot name="...">
  std::string source_name;    // the ZTK file as named in the header comment (no directories)
  std::string licence_text;   // the source's licence, carried into the header comment
  double rated_torque = 0.0;  // <limit effort> of every revolute joint [N m], > 0
};

// The numbers the MJCF writer prints with 12 digits are printed the same here, so that both files
// read as the same doubles; values the URDF derives (rpy angles, full box sizes) are printed with
// the shortest text that reads back as the exact double.
std::string write_urdf(const Chain& chain, const UrdfOptions& options);

}  // namespace pedilab::ztk
