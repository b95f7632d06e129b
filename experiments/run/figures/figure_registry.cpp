#include "experiments/run/figures/figure_registry.hpp"

#include "experiments/robot/robot_layer.hpp"

namespace pedilab {

const std::map<std::string, FigureMaker>& figure_makers() {
  static const std::map<std::string, FigureMaker> makers = [] {
    std::map<std::string, FigureMaker> m{{"fig6", make_fig6}, {"fig12", make_fig12}, {"fig16", make_fig16}};
    add_robot_figures(m);  // fig7, fig10, fig14, fig15: the whole-body check's
    return m;
  }();
  return makers;
}

PlanRun plan_case(const FigureContext& context, const std::string& planner, const Scenario& scenario) {
  const Planner& p = context.evaluation->variant_planner(planner);
  auto workspace = p.make_workspace();
  return run_plan(planner, p, *workspace, scenario);
}

}  // namespace pedilab
