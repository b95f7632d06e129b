#pragma once
// The stabiliser a drive is told to use and its options, resolved against the registry before a
// robot is simulated (the MuJoCo part is experiments/drive/stabiliser_choice.hpp). Shared by
// `pedilab drive`, the experiment runner, the robustness trials and Python.
//
// The stabiliser: the one named (`--stabiliser`, an experiment's `stabilisers:`, Python's
// stabiliser=), else the robot's default (robot.yaml `stabiliser.kind`), else `none`. Its options,
// each later source over the earlier: the registered defaults; robot.yaml's `stabiliser.options`
// when robot.yaml names this same stabiliser (the robot's own gains for it); the choice's
// assignments (`--stabiliser-option key=value`); the choice's values (an experiment variant's
// options, Python's dict).

#include <string>
#include <vector>

#include "core/config/robot_settings.hpp"
#include "core/planning/options.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

struct StabiliserChoice {
  std::string name;                      // empty: the robot's default
  std::vector<std::string> assignments;  // each key=value
  OptionValues values;                    // applied last
};

struct ResolvedStabiliser {
  const StabiliserRegistry::Entry* entry = nullptr;  // entry->name: the registered stabiliser
  OptionValues options;                              // every option, resolved
};

// robot.yaml's stabiliser, or "none" when it names none.
std::string default_stabiliser(const RobotSettings& robot);

// Throws ConfigError, one line naming the place and the key: an unknown stabiliser (`--stabiliser:
// unknown stabiliser 'x' (known: ...)`, or `robot.yaml:LINE: stabiliser.kind: ...` for the
// robot's default), an unknown option or a value out of range (`robot.yaml:LINE:
// stabiliser.options.KEY: ...`, `--stabiliser-option: KEY: ...`, `stabiliser options: KEY: ...`).
ResolvedStabiliser resolve_stabiliser(const StabiliserChoice& choice, const RobotSettings& robot,
                                      const Registries& registries);

// robot.yaml's own stabiliser, name and options, checked as resolve_stabiliser checks them (a
// robot file that names an unknown stabiliser is refused whichever stabiliser drives it).
void check_robot_stabiliser(const RobotSettings& robot, const Registries& registries);

}  // namespace pedilab
