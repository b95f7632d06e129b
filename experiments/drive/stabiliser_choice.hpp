#pragma once
// The stabiliser a drive is told to use (experiments/registry/stabiliser_options.hpp: its name and
// options, resolved), made for the simulated robot it stabilises: its StabiliserSettings read off
// the robot (core/driver/stabiliser_settings_for.hpp). Shared by `pedilab drive`, the experiment
// stages, the robustness trials and Python.

#include <memory>

#include "core/driver/mujoco_robot.hpp"
#include "experiments/registry/stabiliser_options.hpp"

namespace pedilab {

struct ConfiguredStabiliser {
  const StabiliserRegistry::Entry* entry = nullptr;  // entry->name: the registered stabiliser
  OptionValues options;                              // every option, resolved
  std::unique_ptr<const Stabiliser> stabiliser;
};

// Throws ConfigError naming the place and the key (resolve_stabiliser's, and a robot whose feet
// have no ankle the stabiliser can use).
ConfiguredStabiliser configure_stabiliser(const StabiliserChoice& choice, const MujocoRobot& robot,
                                          const Registries& registries);

// A resolved stabiliser made for `robot`: ConfigError as configure_stabiliser.
std::unique_ptr<const Stabiliser> make_stabiliser(const ResolvedStabiliser& resolved, const MujocoRobot& robot);

}  // namespace pedilab
