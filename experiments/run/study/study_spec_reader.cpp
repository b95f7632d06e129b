#include "experiments/run/study/study_spec_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/config/option_reader.hpp"
#include "core/planning/registry.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/study/optimiser_search.hpp"
#include "experiments/run/study/sobol.hpp"

namespace pedilab {

namespace {

bool is_scenario(const ExperimentSpec& spec, const std::string& name) {
  return std::any_of(spec.scenarios.begin(), spec.scenarios.end(), [&](const Scenario& sc) { return sc.name == name; });
}

std::vector<std::string> read_scenario_names(const YamlReader& r, const YAML::Node& node, const std::string& path,
                                             const ExperimentSpec& spec) {
  std::vector<std::string> names = r.strings(node, path);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!is_scenario(spec, names[i])) {
      r.fail(node[i], index_path(path, i), fmt::format("'{}' is not one of the experiment's scenarios", names[i]));
    }
    if (std::count(names.begin(), names.end(), names[i]) > 1) r.fail(node[i], index_path(path, i), "given twice");
  }
  return names;
}

std::pair<double, double> read_bounds(const YamlReader& r, const YAML::Node& node, const std::string& path,
                                      bool positive) {
  const auto v = r.numbers(node, path, 2);
  if (!(v[1] > v[0])) r.fail(node, path, fmt::format("must be [lower, upper] with lower < upper, got [{}, {}]", v[0], v[1]));
  if (positive && !(v[0] > 0.0)) r.fail(node, path, "a log-scale variable needs bounds > 0");
  return {v[0], v[1]};
}

// One entry of `variables:`: weights.x/y, an interval setting, or an option of the planner.
StudyVariable read_study_variable(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                  const std::string& path, const OptionDescriptors& options) {
  StudyVariable v;
  v.key = key;
  static const std::pair<const char*, std::optional<double> IntervalOverrides::*> settings[] = {
      {"T", &IntervalOverrides::T}, {"beta", &IntervalOverrides::beta}, {"lift", &IntervalOverrides::lift},
      {"com_height", &IntervalOverrides::com_height}};
  const OptionDescriptor* option = options.find(key);
  if (key == "weights.x" || key == "weights.y") {
    v.target = VariableTarget::Weights;
    v.axis = key == "weights.x" ? 0 : 1;
    v.reference = {10.0, 0.1, 1.0, 20.0};  // the paper's "applicable to most motions"
  } else if (option) {
    v.target = VariableTarget::PlannerOption;
    v.integer = option->kind == OptionKind::Integer;
    v.scale = option->range.log_scale ? VariableScale::Log : VariableScale::Linear;
    v.reference = {option->default_value};
    if (option->kind == OptionKind::Flag) r.fail(node, path, "a flag cannot be a study variable");
  } else {
    for (const auto& [name, member] : settings) {
      if (key == name) {
        v.target = VariableTarget::IntervalSetting;
        v.setting = member;
        v.scale = VariableScale::Linear;
      }
    }
    if (!v.setting) {
      r.fail(node, path, fmt::format("unknown variable (weights.x, weights.y, T, beta, lift, com_height{}{})",
                                     options.all().empty() ? "" : ", or an option: ", fmt::join(options.keys(), ", ")));
    }
  }
  r.expect_map(node, path, {"bounds", "scale"});
  if (auto scale = r.optional(node, path, "scale")) {
    const std::string text = r.string(*scale, child_path(path, "scale"));
    if (text != "log" && text != "linear") r.fail(*scale, child_path(path, "scale"), "must be log or linear");
    v.scale = text == "log" ? VariableScale::Log : VariableScale::Linear;
  }
  const bool log = v.scale == VariableScale::Log;
  const YAML::Node bounds = r.required(node, path, "bounds");
  const std::string bp = child_path(path, "bounds");
  if (v.target == VariableTarget::Weights) {
    if (!bounds.IsSequence() || bounds.size() != 4) r.fail(bounds, bp, "must be four [lower, upper] pairs, for q1..q4");
    for (std::size_t i = 0; i < 4; ++i) v.bounds.push_back(read_bounds(r, bounds[i], index_path(bp, i), true));
  } else {
    v.bounds.push_back(read_bounds(r, bounds, bp, log));
    if (option) {
      for (double b : {v.bounds[0].first, v.bounds[0].second}) {
        const std::string problem = option_value_problem(*option, v.integer ? std::round(b) : b);
        if (!problem.empty()) r.fail(bounds, bp, problem);
      }
    } else if (!(v.bounds[0].first > 0.0) && v.key != "lift") {
      r.fail(bounds, bp, "must be > 0");
    }
  }
  return v;
}

// train (or the older scenario) and test: the experiment's scenarios, none in both.
void read_study_scenarios(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec, StudySpec& s) {
  const std::string p = "study";
  const auto train = r.optional(node, p, "train");
  const auto scenario = r.optional(node, p, "scenario");
  if (train && scenario) r.fail(*scenario, "study.scenario", "give train or scenario, not both");
  if (!train && !scenario && s.folds == 0) r.fail(node, "study.train", "missing (the scenarios the study tunes on)");
  if (!train && !scenario) {
    for (const Scenario& sc : spec.scenarios) s.train.push_back(sc.name);  // cross-validated over all
  } else if (train) {
    s.train = read_scenario_names(r, *train, "study.train", spec);
  } else {
    const std::string name = r.string(*scenario, "study.scenario");
    if (!is_scenario(spec, name)) {
      r.fail(*scenario, "study.scenario", fmt::format("'{}' is not one of the experiment's scenarios", name));
    }
    s.train = {name};
  }
  if (auto test = r.optional(node, p, "test")) {
    if (s.folds > 0) r.fail(*test, "study.test", "with folds every scenario is held out once: give train only");
    s.test = read_scenario_names(r, *test, "study.test", spec);
    for (std::size_t i = 0; i < s.test.size(); ++i) {
      if (std::count(s.train.begin(), s.train.end(), s.test[i])) {
        r.fail((*test)[i], index_path("study.test", i), fmt::format("'{}' is also a training scenario", s.test[i]));
      }
    }
  }
}

// variables, or the older axis and bounds (one axis's weights).
void read_study_variables(const YamlReader& r, const YAML::Node& node, const OptionDescriptors& options, StudySpec& s) {
  const std::string p = "study";
  const auto variables = r.optional(node, p, "variables");
  const auto axis = r.optional(node, p, "axis");
  const auto bounds = r.optional(node, p, "bounds");
  if (variables && (axis || bounds)) r.fail(*variables, "study.variables", "give variables, or axis and bounds, not both");
  if (variables) {
    if (!variables->IsMap() || variables->size() == 0) r.fail(*variables, "study.variables", "must map variables to bounds");
    for (const auto& item : *variables) {
      const std::string key = item.first.Scalar();
      const std::string vp = child_path("study.variables", key);
      for (const StudyVariable& earlier : s.variables) {
        if (earlier.key == key) r.fail(item.first, vp, "given twice");
      }
      s.variables.push_back(read_study_variable(r, item.second, key, vp, options));
    }
    return;
  }
  if (!axis) r.fail(node, "study.variables", "missing (what the study varies)");
  const std::string a = r.string(*axis, "study.axis");
  if (a != "x" && a != "y") r.fail(*axis, "study.axis", "must be x or y");
  if (!bounds) r.fail(node, "study.bounds", "missing (with axis: the bounds of q1..q4)");
  r.expect_map(*bounds, "study.bounds", {"q1", "q2", "q3", "q4"});
  StudyVariable v;
  v.key = "weights." + a;
  v.target = VariableTarget::Weights;
  v.axis = a == "x" ? 0 : 1;
  v.reference = {10.0, 0.1, 1.0, 20.0};
  for (int i = 1; i <= 4; ++i) {
    const std::string key = fmt::format("q{}", i);
    v.bounds.push_back(read_bounds(r, r.required(*bounds, "study.bounds", key), child_path("study.bounds", key), true));
  }
  s.variables.push_back(v);
}

// method, and how many candidates: count per dimension for a grid, evaluations otherwise; seed.
void read_study_method(const YamlReader& r, const YAML::Node& node, StudySpec& s) {
  const std::string p = "study";
  const YAML::Node method = r.required(node, p, "method");
  const std::string m = r.string(method, "study.method");
  bool known = false;
  for (StudyMethod candidate : {StudyMethod::Grid, StudyMethod::Random, StudyMethod::LatinHypercube, StudyMethod::Sobol,
                                StudyMethod::Bobyqa, StudyMethod::Sbplx, StudyMethod::Crs2, StudyMethod::Isres,
                                StudyMethod::DirectL, StudyMethod::Esch, StudyMethod::Mlsl}) {
    if (m == to_string(candidate)) {
      s.method = candidate;
      known = true;
    }
  }
  if (!known) r.fail(method, "study.method", "must be grid, random, lhs, sobol, bobyqa, sbplx, crs2, isres, direct-l, esch or mlsl");
  if (!is_sampler(s.method) && !optimisers_available()) {
    r.fail(method, "study.method",
           fmt::format("'{}' is an NLopt optimiser, and this build has none (PEDILAB_WITH_NLOPT=OFF): use grid, random, "
                       "lhs or sobol", m));
  }
  const auto count = r.optional(node, p, "count");
  const auto evaluations = r.optional(node, p, "evaluations");
  if (s.method == StudyMethod::Grid) {
    if (!count) r.fail(node, "study.count", "missing (a grid takes count values per dimension)");
    s.count = r.integer(*count, "study.count");
    if (s.count < 2) r.fail(*count, "study.count", "must be >= 2");
    if (std::pow(static_cast<double>(s.count), static_cast<double>(s.dimensions())) > 1e5) {
      r.fail(*count, "study.count", fmt::format("{}^{} grid points: at most 100000", s.count, s.dimensions()));
    }
  } else {
    if (count && evaluations) r.fail(*count, "study.count", "give evaluations (or count), not both");
    if (!count && !evaluations) r.fail(node, "study.evaluations", "missing (the number of candidates to evaluate)");
    const YAML::Node n = evaluations ? *evaluations : *count;
    const std::string np = evaluations ? "study.evaluations" : "study.count";
    s.evaluations = r.integer(n, np);
    const int least = is_sampler(s.method) ? 1 : 10;
    if (s.evaluations < least) r.fail(n, np, fmt::format("must be >= {}", least));
  }
  if (s.method == StudyMethod::Sobol && s.dimensions() > static_cast<std::size_t>(kMaxSobolDimensions)) {
    r.fail(method, "study.method", fmt::format("sobol handles at most {} dimensions", kMaxSobolDimensions));
  }
  if (auto seed = r.optional(node, p, "seed")) {
    const int v = r.integer(*seed, "study.seed");
    if (v < 0) r.fail(*seed, "study.seed", "must be >= 0");
    s.seed = static_cast<unsigned>(v);
  }
}

// objective (weighted result columns), pareto (two columns), failure_penalty.
void read_study_objective(const YamlReader& r, const YAML::Node& node, StudySpec& s) {
  const std::string p = "study";
  const YAML::Node objective = r.required(node, p, "objective");
  if (!objective.IsMap() || objective.size() == 0) {
    r.fail(objective, "study.objective", "must map result columns to weights");
  }
  for (const auto& item : objective) {
    const std::string column = item.first.Scalar();
    s.objective.emplace_back(column, r.number(item.second, child_path("study.objective", column)));
  }
  const YAML::Node pareto = r.required(node, p, "pareto");
  const auto columns = r.strings(pareto, "study.pareto");
  if (columns.size() != 2) r.fail(pareto, "study.pareto", "must name two result columns");
  s.pareto = {columns[0], columns[1]};
  if (auto penalty = r.optional(node, p, "failure_penalty")) {
    s.failure_penalty = r.non_negative(*penalty, "study.failure_penalty");
  }
}

// folds and equivalence_margin: read before the scenarios, which depend on them.
void read_study_folds(const YamlReader& r, const YAML::Node& node, StudySpec& s) {
  const std::string p = "study";
  const auto folds = r.optional(node, p, "folds");
  const auto margin = r.optional(node, p, "equivalence_margin");
  if (!folds) {
    if (margin) r.fail(*margin, "study.equivalence_margin", "needs folds (it tests the cross-validated choice)");
    return;
  }
  s.folds = r.integer(*folds, "study.folds");
  if (s.folds < 2) r.fail(*folds, "study.folds", fmt::format("must be >= 2, got {}", s.folds));
  if (margin) {
    s.equivalence_margin = r.number(*margin, "study.equivalence_margin");
    if (!(s.equivalence_margin > 0.0)) {
      r.fail(*margin, "study.equivalence_margin", fmt::format("must be > 0, got {}", s.equivalence_margin));
    }
  }
}

// With folds: enough training scenarios, and a sampler's candidates (the same for every fold).
void check_study_folds(const YamlReader& r, const YAML::Node& node, const StudySpec& s) {
  if (s.folds == 0) return;
  if (static_cast<std::size_t>(s.folds) > s.train.size()) {
    r.fail(node["folds"], "study.folds",
           fmt::format("{} folds of {} training scenarios: at most one fold per scenario", s.folds, s.train.size()));
  }
  if (!is_sampler(s.method)) {
    r.fail(node["method"], "study.method",
           fmt::format("'{}' cannot cross-validate: an optimiser's candidates depend on the training set; use grid, "
                       "random, lhs or sobol with folds", to_string(s.method)));
  }
}

}  // namespace

StudySpec read_study(const YamlReader& r, const YAML::Node& node, ExperimentSpec& spec, const Registries& registries) {
  r.expect_map(node, "study", {"planner", "train", "test", "variables", "scenario", "axis", "bounds", "method", "count",
                               "evaluations", "seed", "objective", "pareto", "failure_penalty", "folds",
                               "equivalence_margin"});
  StudySpec s;
  s.planner = r.string(r.required(node, "study", "planner"), "study.planner");
  require_planner(r, node, "study.planner", s.planner, registries, spec);
  const OptionDescriptors& options = registries.planners.at(spec.variant_named(s.planner)->planner).options;
  read_study_folds(r, node, s);
  read_study_scenarios(r, node, spec, s);
  read_study_variables(r, node, options, s);
  read_study_method(r, node, s);
  read_study_objective(r, node, s);
  check_study_folds(r, node, s);
  return s;
}

}  // namespace pedilab
