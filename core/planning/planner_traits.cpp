#include "core/planning/planner_traits.hpp"

#include "core/planning/options.hpp"

namespace pedilab {

const char* to_string(PlannerFamily family) {
  switch (family) {
    case PlannerFamily::Paper: return "paper";
    case PlannerFamily::CrossCheck: return "cross-check";
    case PlannerFamily::ConstrainedQp: return "constrained-qp";
    case PlannerFamily::SplineNlp: return "spline-nlp";
    case PlannerFamily::Preview: return "preview";
    case PlannerFamily::Mpc: return "mpc";
    case PlannerFamily::Dcm: return "dcm";
    case PlannerFamily::Adaptive: return "adaptive";
    case PlannerFamily::External: return "external";
  }
  return "?";
}

std::optional<double> zmp_margin(const PlannerTraits& traits, const OptionValues& options) {
  if (!traits.zmp_constraint) return std::nullopt;
  if (traits.zmp_constraint->margin_option.empty()) return traits.zmp_constraint->margin;
  return options.at(traits.zmp_constraint->margin_option);
}

}  // namespace pedilab
