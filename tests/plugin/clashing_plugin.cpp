// A plugin whose registration fails half-way: one new planner and one new stabiliser, then a
// built-in planner's name.
#include "core/planning/plugin.hpp"

namespace {
std::unique_ptr<const pedilab::Planner> no_planner(const pedilab::PlannerSettings&, const pedilab::OptionValues&) {
  return nullptr;
}
std::unique_ptr<const pedilab::Stabiliser> no_stabiliser(const pedilab::StabiliserSettings&,
                                                         const pedilab::OptionValues&) {
  return nullptr;
}
}  // namespace

PEDILAB_PLUGIN(registries) {
  registries.planners.add({"clash-first", "registered before the clash", {}, {}, no_planner});
  registries.stabilisers.add({"clash-stabiliser", "registered before the clash", {}, {}, no_stabiliser});
  registries.planners.add({"bcr", "a built-in planner's name", {}, {}, no_planner});
}
