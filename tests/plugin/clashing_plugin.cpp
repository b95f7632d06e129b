// A plugin whose registration fails half-way: one new planner, then a built-in planner's name.
#include "core/planning/plugin.hpp"

namespace {
std::unique_ptr<const pedilab::Planner> no_planner(const pedilab::PlannerSettings&, const pedilab::OptionValues&) {
  return nullptr;
}
}  // namespace

PEDILAB_PLUGIN(registries) {
  registries.planners.add({"clash-first", "registered before the clash", {}, {}, no_planner});
  registries.planners.add({"bcr", "a built-in planner's name", {}, {}, no_planner});
}
