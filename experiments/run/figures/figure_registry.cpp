#include "experiments/run/figures/figure_registry.hpp"

namespace pedilab {

const std::map<std::string, FigureMaker>& figure_makers() {
  static const std::map<std::string, FigureMaker> makers{
      {"fig6", make_fig6},
      {"fig7", make_fig7},
      {"fig10", make_fig10},
      {"fig12", make_fig12},
      {"fig14", make_fig14},
      {"fig15", make_fig15},
      {"fig16", make_fig16},
  };
  return makers;
}

PlanRun plan_case(const FigureContext& context, const std::string& planner, const Scenario& scenario) {
  const Planner& p = context.evaluation->variant_planner(planner);
  auto workspace = p.make_workspace();
  return run_plan(planner, p, *workspace, scenario);
}

}  // namespace pedilab
