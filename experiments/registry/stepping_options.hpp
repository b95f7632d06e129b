#pragma once
// The stepping layer an online drive is told to use and its options, resolved against the
// registry, and the layer made for a robot (its planner settings: gravity, sole, leg reach).
// Shared by `pedilab drive`, the experiment runner, the robustness trials and Python.
//
// The layer: the one named (`--stepping`, an experiment's `stepping:`, Python's stepping=), else
// `none`. Its options, each later source over the earlier: the registered defaults; the choice's
// assignments (`--stepping-option key=value`); the choice's values (an experiment variant's
// options, Python's dict).

#include <memory>
#include <string>
#include <vector>

#include "core/planning/options.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

struct SteppingChoice {
  std::string name;                      // empty: none
  std::vector<std::string> assignments;  // each key=value
  OptionValues values;                   // applied last
};

struct ResolvedStepping {
  const SteppingRegistry::Entry* entry = nullptr;  // entry->name: the registered layer
  OptionValues options;                            // every option, resolved
};

// Throws ConfigError, one line naming the place and the key: an unknown layer (`--stepping: unknown
// stepping layer 'x' (known: ...)`), an unknown option or a value out of range (`--stepping-option:
// KEY: ...`, `stepping options: KEY: ...`).
ResolvedStepping resolve_stepping(const SteppingChoice& choice, const Registries& registries);

// The resolved layer made with `planner`'s settings (stepping_settings_for): ConfigError for a robot
// without a leg reach (no robot model) or options the layer refuses together.
std::unique_ptr<const SteppingLayer> make_stepping(const ResolvedStepping& resolved, const PlannerSettings& planner);

// A stepping layer sits before planners that land on the commanded footsteps: one that chooses
// them itself (PlannerTraits::chooses_footsteps, as mpc-herdt) is given the commanded footsteps,
// and the layer is recorded as not applicable (two layers would both answer the same push).
bool stepping_applies(const PlannerTraits& planner);

}  // namespace pedilab
