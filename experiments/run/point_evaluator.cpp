#include "experiments/run/point_evaluator.hpp"

#include <fmt/format.h>

#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/registry/stepping_options.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/replan_every.hpp"

namespace pedilab {

const std::vector<ColumnSpec>& point_column_specs() {
  static const std::vector<ColumnSpec> columns = [] {
    std::vector<ColumnSpec> c{
        {"point", "", "index of the point in the experiment (row order)"},
        {"planner", "", "planner variant (the experiment's name for it)"},
        {"family", "", "family of the registered planner"},
        {"planner_options", "", "the variant's option overrides"},
        {"stabiliser", "", "balance stabiliser variant the driving stages ran (the experiment's name; empty: not driven)"},
        {"stabiliser_options", "", "the stabiliser's options as changed from its registered defaults"},
        {"stepping", "", "stepping layer variant the online drives ran (the experiment's name; inactive in playback; "
                         "empty: not driven)"},
        {"stepping_options", "", "the stepping layer's options as changed from its registered defaults"},
        {"replan_every", "", "the online drives' replanning within intervals: boundary (at the interval boundaries "
                             "only) or the period [s] (0: every control tick); empty: not driven"},
        {"scenario", "", "scenario name"},
        {"variation", "", "label of the variation applied to the scenario"},
        {"T", "s", "interval (step) duration T"},
        {"beta", "", "ZMP motion parameter beta"},
        {"lift", "m", "swing foot lift height"},
        {"com_height", "m", "COM height"},
        {"alpha_x", "", "ZMP position parameter alpha, x"},
        {"alpha_y", "", "ZMP position parameter alpha, y"}};
    for (const char axis : {'x', 'y'}) {
      for (const char k : {'1', '2', '3', '4'}) {
        c.push_back({std::string("q") + axis + k, "", std::string("relaxation weight q") + k + ", " + axis + " axis"});
      }
    }
    return c;
  }();
  return columns;
}

const std::vector<std::string>& point_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ColumnSpec& c : point_column_specs()) n.push_back(c.name);
    return n;
  }();
  return names;
}

void EvaluationContext::add_stabilisers(const RobotSettings& robot, const std::shared_ptr<const RobotModel>& model) {
  for (const StabiliserVariant& v : spec->stabilisers) {
    const ResolvedStabiliser resolved = resolve_stabiliser({v.stabiliser, {}, v.options}, robot, *registries);
    stabilisers[v.name] = {build_stabiliser(resolved, model), resolved.options,
                           resolved.entry->options.describe_changes(resolved.options)};
  }
}

const Stabiliser* EvaluationContext::stabiliser(const std::string& name) const {
  if (name.empty()) return nullptr;
  return stabilisers.at(name).stabiliser.get();  // every variant was made before the run
}

void EvaluationContext::add_stepping() {
  for (const SteppingVariant& v : spec->stepping) {
    const ResolvedStepping resolved = resolve_stepping({v.stepping, {}, v.options}, *registries);
    stepping[v.name] = {make_stepping(resolved, planner_settings), resolved.options,
                        resolved.entry->options.describe_changes(resolved.options)};
  }
}

const SteppingLayer* EvaluationContext::stepping_layer(const std::string& name, const PlannerTraits& planner) const {
  if (name.empty() || !stepping_applies(planner)) return nullptr;
  return stepping.at(name).layer.get();  // every variant was made before the run
}

std::string EvaluationContext::describe_stepping() const {
  std::string out;
  for (const SteppingVariant& v : spec->stepping) {
    const auto found = stepping.find(v.name);
    if (found == stepping.end()) continue;
    const SteppingSettings& s = found->second.layer->settings();
    out += fmt::format("{} = {}:", v.name, v.stepping);
    for (const auto& [key, value] : found->second.options.entries()) out += fmt::format(" {}={}", key, value);
    out += fmt::format(" | gravity {} ground {} sole {} x {} leg_reach {}\n", s.gravity, s.ground_height, s.sole.length,
                       s.sole.width, s.leg_reach);
  }
  return out;
}

std::string EvaluationContext::describe_stabilisers() const {
  std::string out;
  for (const StabiliserVariant& v : spec->stabilisers) {
    const auto found = stabilisers.find(v.name);
    if (found == stabilisers.end()) continue;
    const StabiliserSettings& s = found->second.stabiliser->settings();
    out += fmt::format("{} = {}:", v.name, v.stabiliser);
    for (const auto& [key, value] : found->second.options.entries()) out += fmt::format(" {}={}", key, value);
    out += fmt::format(" | mass {} gravity {} ground {} period {} com_height {} sole {} x {}", s.mass, s.gravity,
                       s.ground_height, s.control_period, s.com_height, s.sole.length, s.sole.width);
    for (std::size_t f = 0; f < 2; ++f) {
      const Eigen::Vector3d& a = s.ankle_from_sole[f];
      out += fmt::format(" | ankle {} at ({}, {}, {}) limits {} {} stiffness {} {}", f, a.x(), a.y(), a.z(),
                         s.ankle_limits[f].roll, s.ankle_limits[f].pitch, s.ankle_stiffness[f].roll,
                         s.ankle_stiffness[f].pitch);
    }
    out += "\n";
  }
  return out;
}

void EvaluationContext::add_planner(const ExperimentPoint& point) {
  const std::string instance = point.planner_instance();
  if (!planners.count(instance)) planners[instance] = registries->planners.create(point.registered, planner_settings, point.options);
}

const Planner& EvaluationContext::variant_planner(const std::string& name) const {
  const PlannerVariant& v = *spec->variant_named(name);
  ExperimentPoint p;
  p.planner = v.name;
  p.options = v.options;
  return *planners.at(p.planner_instance());
}

std::vector<std::string> EvaluationContext::header() const {
  std::vector<std::string> h;
  for (const ColumnSpec& c : column_specs()) h.push_back(c.name);
  return h;
}

std::vector<ColumnSpec> EvaluationContext::column_specs() const {
  std::vector<ColumnSpec> specs = point_column_specs();
  for (const auto& stage : stages) specs.insert(specs.end(), stage->column_specs().begin(), stage->column_specs().end());
  return specs;
}

PointEvaluator::PointEvaluator(const EvaluationContext& context) : context_(context) {
  for (const auto& stage : context.stages) stage_workspaces_.push_back(stage->make_workspace());
}

const Planner& PointEvaluator::planner_of(const ExperimentPoint& point) {
  const std::string instance = point.planner_instance();
  if (const auto shared = context_.planners.find(instance); shared != context_.planners.end()) return *shared->second;
  auto found = own_planners_.find(instance);
  if (found == own_planners_.end()) {
    // An optimiser's points rarely repeat an instance: keep few, so a long study stays small.
    constexpr std::size_t kKept = 64;
    if (own_planners_.size() >= kKept) {
      for (const auto& [name, planner] : own_planners_) planner_workspaces_.erase(name);
      own_planners_.clear();
    }
    found = own_planners_
                .emplace(instance, context_.registries->planners.create(point.registered, context_.planner_settings,
                                                                         point.options))
                .first;
  }
  return *found->second;
}

std::vector<std::string> PointEvaluator::evaluate(const ExperimentPoint& point) {
  const ExperimentSpec& spec = *context_.spec;
  PointState state;
  state.planner_name = point.planner;
  state.planner = &planner_of(point);
  auto& workspace = planner_workspaces_[point.planner_instance()];
  if (!workspace) workspace = state.planner->make_workspace();
  state.planner_workspace = workspace.get();
  state.stabiliser = context_.stabiliser(point.stabiliser);
  state.scenario = spec.scenarios[static_cast<std::size_t>(point.scenario)].with_defaults(point.variation);
  state.dt = spec.dt;

  const IntervalSettings& d = state.scenario.defaults;
  const auto& entry = context_.registries->planners.at(point.registered);
  std::string options = entry.options.describe_changes(entry.options.resolve(point.options));
  const auto stabiliser = context_.stabilisers.find(point.stabiliser);
  const std::string stabiliser_options = stabiliser == context_.stabilisers.end() ? "" : stabiliser->second.changes;
  state.stepping = context_.stepping_layer(point.stepping, entry.traits);
  state.replan_every = point.replan_every;
  const auto stepping = context_.stepping.find(point.stepping);
  const std::string stepping_options = stepping == context_.stepping.end() ? "" : stepping->second.changes;
  std::vector<Cell> cells{static_cast<double>(point.index), point.planner, entry.traits.family,
                          options, point.stabiliser, stabiliser_options, point.stepping, stepping_options,
                          point.stabiliser.empty() ? std::string() : replan_every_label(point.replan_every),
                          state.scenario.name, point.label, d.T,
                          d.beta, d.lift, d.com_height, d.alpha.x(), d.alpha.y()};
  for (const RelaxationWeights& q : d.weights) {
    for (double v : {q.q1, q.q2, q.q3, q.q4}) cells.emplace_back(v);
  }
  for (std::size_t s = 0; s < context_.stages.size(); ++s) {
    const Stage& stage = *context_.stages[s];
    std::vector<Cell> stage_cells(stage.columns().size());
    if (s == 0 || state.planned) {
      stage.run(state, *stage_workspaces_[s], stage_cells);
    } else if (!stage_cells.empty()) {  // the status column of a stage that did not run, and why
      stage_cells[0] = "skipped: " + state.failure;
    }
    cells.insert(cells.end(), stage_cells.begin(), stage_cells.end());
  }
  std::vector<std::string> out;
  out.reserve(cells.size());
  for (const Cell& c : cells) out.push_back(format_cell(c));
  return out;
}

}  // namespace pedilab
