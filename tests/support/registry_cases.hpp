#pragma once
// The registered planners and interval solvers a trait-driven suite runs over, chosen by their
// declared traits (core/planning/planner_traits.hpp), never by a list of names: a planner that
// registers with a trait is tested for it with no other edit.

#include <functional>
#include <string>
#include <vector>

#include "experiments/registry/default_registries.hpp"

namespace pedilab::test {

using TraitPredicate = std::function<bool(const PlannerTraits&)>;

inline std::vector<std::string> planners_where(const TraitPredicate& wanted) {
  std::vector<std::string> out;
  for (const auto& e : default_registries().planners.entries()) {
    if (wanted(e.traits)) out.push_back(e.name);
  }
  return out;
}

inline std::vector<std::string> solvers_where(const TraitPredicate& wanted) {
  std::vector<std::string> out;
  for (const auto& e : default_registries().solvers.entries()) {
    if (wanted(e.traits)) out.push_back(e.name);
  }
  return out;
}

inline const PlannerTraits& planner_traits(const std::string& name) {
  return default_registries().planners.at(name).traits;
}

// For GoogleTest's names in CTest: letters, digits and underscores only.
inline std::string test_name(std::string name) {
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace pedilab::test
