#pragma once
// The stabiliser a drive is told to use: its registered name and `--stabiliser-option key=value`
// assignments (or the Python module's values), configured for the simulated robot it stabilises.
// Shared by `pedilab drive`, the experiment stages, the robustness trials and Python.

#include <memory>
#include <string>
#include <vector>

#include "core/driver/mujoco_robot.hpp"
#include "core/planning/options.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

struct StabiliserChoice {
  std::string name = "none";
  std::vector<std::string> assignments;  // each key=value
  OptionValues values;                    // applied last
};

struct ConfiguredStabiliser {
  const StabiliserRegistry::Entry* entry = nullptr;
  OptionValues options;  // every option, resolved
  std::unique_ptr<const Stabiliser> stabiliser;
};

// Throws ConfigError naming the flag and the key: an unknown stabiliser, an unknown option, a value
// out of range, a robot whose feet have no ankle the stabiliser can use.
ConfiguredStabiliser configure_stabiliser(const StabiliserChoice& choice, const MujocoRobot& robot,
                                          const Registries& registries);

}  // namespace pedilab
