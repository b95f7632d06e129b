#include "experiments/plan/plan_outputs.hpp"

#include "experiments/output/options_json.hpp"
#include "experiments/output/plan_tables.hpp"
#include "experiments/run/version.hpp"

namespace pedilab {

PlanOutputs plan_outputs(const ScenarioPlan& planned, const std::string& planner_name, double dt) {
  PlanOutputs o;
  sample_plans(planned.run.plans, dt, planned.settings.sole, o.samples);
  o.metrics = compute_plan_metrics(planned.run.plans, planned.settings.sole);
  nlohmann::json& json = o.document;
  json = plan_metrics_json(o.metrics, planned.run);
  json["scenario"] = planned.scenario.name;
  json["planner"] = planner_name;
  json["planner_options"] = options_json(planned.configured.entry->options, planned.configured.options);
  json["dt"] = dt;
  json["pedilab_version"] = pedilab_version();
  json["pedilab_commit"] = pedilab_commit();
  json["schema_version"] = kMetricsSchemaVersion;
  return o;
}

}  // namespace pedilab
