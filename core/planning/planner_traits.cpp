#include "core/planning/planner_traits.hpp"

#include "core/planning/options.hpp"

namespace pedilab {

std::optional<double> zmp_margin(const PlannerTraits& traits, const OptionValues& options) {
  if (!traits.zmp_constraint) return std::nullopt;
  if (traits.zmp_constraint->margin_option.empty()) return traits.zmp_constraint->margin;
  return options.at(traits.zmp_constraint->margin_option);
}

}  // namespace pedilab
