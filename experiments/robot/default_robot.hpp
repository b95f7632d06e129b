#pragma once
// The robot a command or an experiment runs on when none is given.

#include <filesystem>

namespace pedilab {

// The robot `--robot` selects by default, found relative to the executable:
// <exe dir>/../share/pedilab/models/ut-mu2/robot.yaml (an installed pedilab), else, only when the
// executable lies in the build tree, the source tree's models/ut-mu2/robot.yaml (recorded at
// configure time). Throws ConfigError if neither exists.
std::filesystem::path default_robot_settings_path();
// A host that is not a pedilab executable (the Python module, loaded by the Python interpreter)
// says where its default robot is; default_robot_settings_path() returns it from then on.
void set_default_robot_settings_path(const std::filesystem::path& path);

}  // namespace pedilab
