#include "experiments/run/experiment_spec.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

bool PaperFigureOrder::operator()(const std::string& a, const std::string& b) const {
  const auto split = [](const std::string& key) {
    const std::size_t digits = key.find_first_of("0123456789");
    const std::string prefix = key.substr(0, digits);
    const std::string number = digits == std::string::npos ? std::string() : key.substr(digits);
    return std::tuple(prefix, number.size(), number);  // equal-length digit strings order as numbers
  };
  return split(a) < split(b);
}

const char* to_string(StudyMethod method) {
  switch (method) {
    case StudyMethod::Grid: return "grid";
    case StudyMethod::Random: return "random";
    case StudyMethod::LatinHypercube: return "lhs";
    case StudyMethod::Bobyqa: return "bobyqa";
    case StudyMethod::Sbplx: return "sbplx";
  }
  return "?";
}

const Scenario& ExperimentSpec::scenario_named(const std::string& wanted) const {
  for (const Scenario& s : scenarios) {
    if (s.name == wanted) return s;
  }
  throw std::logic_error("no scenario " + wanted);  // names are validated at load
}

namespace {

std::string label_number(const std::string& key, double v) { return fmt::format("{}={}", key, v); }

VariationAxis read_variation(const YamlReader& r, const YAML::Node& node, const std::string& key,
                             const std::string& path) {
  VariationAxis axis;
  axis.key = key;
  if (!node.IsSequence() || node.size() == 0) r.fail(node, path, "must be a non-empty list of values");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string p = index_path(path, i);
    IntervalOverrides o;
    std::string label;
    if (key == "T" || key == "beta" || key == "com_height") {
      const double v = r.positive(node[i], p);
      (key == "T" ? o.T : key == "beta" ? o.beta : o.com_height) = v;
      label = label_number(key, v);
    } else if (key == "lift") {
      o.lift = r.non_negative(node[i], p);
      label = label_number(key, *o.lift);
    } else if (key == "alpha") {
      const auto a = r.numbers(node[i], p, 2);
      if (a[0] < 0.0 || a[1] < 0.0) r.fail(node[i], p, "must be two numbers >= 0");
      o.alpha = Eigen::Vector2d(a[0], a[1]);
      label = fmt::format("alpha=[{}, {}]", a[0], a[1]);
    } else {  // weights.x, weights.y
      const auto q = r.numbers(node[i], p, 4);
      for (double qi : q) {
        if (!(qi > 0.0)) r.fail(node[i], p, "must be four numbers > 0");
      }
      o.weights[key == "weights.x" ? 0 : 1] = RelaxationWeights{q[0], q[1], q[2], q[3]};
      label = fmt::format("{}=[{}]", key, fmt::join(q, ", "));
    }
    axis.values.push_back(o);
    axis.labels.push_back(label);
  }
  return axis;
}

std::vector<double> read_sweep(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const auto values = r.numbers(node, path, 0);
  for (double v : values) {
    if (!(v > 0.0)) r.fail(node, path, "must be numbers > 0");
  }
  return values;
}

StudySpec read_study(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec,
                     const Registries& registries);

}  // namespace

ExperimentSpec load_experiment(const std::filesystem::path& path, const Registries& registries,
                               const std::vector<std::string>& stage_names) {
  const YamlReader r = YamlReader::from_file(path);
  const YAML::Node& root = r.root();
  ExperimentSpec spec;
  spec.file = path;
  {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    spec.text = ss.str();
  }
  r.expect_map(root, "", {"name", "description", "planners", "scenarios", "stages", "dt", "robot", "threads",
                          "variations", "figures", "study"});
  spec.name = r.string(r.required(root, "", "name"), "name");
  if (auto d = r.optional(root, "", "description")) spec.description = r.string(*d, "description");

  const YAML::Node planners = r.required(root, "", "planners");
  if (planners.IsScalar() && planners.Scalar() == "all") {
    spec.planners = registries.planners.names();
  } else {
    spec.planners = r.strings(planners, "planners");
    for (std::size_t i = 0; i < spec.planners.size(); ++i) {
      if (!registries.planners.find(spec.planners[i])) {
        r.fail(planners[i], index_path("planners", i),
               fmt::format("unknown planner '{}' (known: {})", spec.planners[i],
                           fmt::join(registries.planners.names(), ", ")));
      }
    }
  }

  const YAML::Node scenarios = r.required(root, "", "scenarios");
  const auto scenario_paths = r.strings(scenarios, "scenarios");
  for (std::size_t i = 0; i < scenario_paths.size(); ++i) {
    const auto file = path.parent_path() / scenario_paths[i];
    if (!std::filesystem::exists(file)) {
      r.fail(scenarios[i], index_path("scenarios", i), fmt::format("no such file {}", file.string()));
    }
    spec.scenarios.push_back(load_scenario(file));
    spec.scenario_files.push_back(file);
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.scenarios[j].name == spec.scenarios[i].name) {
        r.fail(scenarios[i], index_path("scenarios", i),
               fmt::format("two scenarios are named '{}'", spec.scenarios[i].name));
      }
    }
  }

  const YAML::Node stages = r.required(root, "", "stages");
  spec.stages = r.strings(stages, "stages");
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    if (std::find(stage_names.begin(), stage_names.end(), spec.stages[i]) == stage_names.end()) {
      r.fail(stages[i], index_path("stages", i),
             fmt::format("unknown stage '{}' (known: {})", spec.stages[i], fmt::join(stage_names, ", ")));
    }
    if (std::count(spec.stages.begin(), spec.stages.end(), spec.stages[i]) > 1) {
      r.fail(stages[i], index_path("stages", i), "given twice");
    }
  }
  if (std::find(spec.stages.begin(), spec.stages.end(), "lipm") == spec.stages.end()) {
    spec.stages.insert(spec.stages.begin(), "lipm");  // every other stage checks the plan
  }

  if (auto dt = r.optional(root, "", "dt")) spec.dt = r.positive(*dt, "dt");
  if (auto robot = r.optional(root, "", "robot")) {
    spec.robot = path.parent_path() / r.string(*robot, "robot");
    if (!std::filesystem::exists(spec.robot)) r.fail(*robot, "robot", fmt::format("no such file {}", spec.robot.string()));
  }
  if (auto threads = r.optional(root, "", "threads")) {
    spec.threads = r.integer(*threads, "threads");
    if (spec.threads < 0) r.fail(*threads, "threads", "must be >= 0 (0: all cores)");
  }

  if (auto variations = r.optional(root, "", "variations")) {
    r.expect_map(*variations, "variations",
                 {"T", "beta", "lift", "com_height", "alpha", "weights.x", "weights.y"});
    for (const auto& item : *variations) {
      const std::string key = item.first.Scalar();
      spec.variations.push_back(read_variation(r, item.second, key, child_path("variations", key)));
    }
  }

  if (auto figures = r.optional(root, "", "figures")) {
    r.expect_map(*figures, "figures", {"fig6", "fig7", "fig10", "fig14", "fig16"});
    for (const auto& item : *figures) {
      const std::string key = item.first.Scalar();
      const std::string p = child_path("figures", key);
      const char* sweep_key = key == "fig10" ? "T" : key == "fig16" ? "beta" : nullptr;
      if (sweep_key) {
        r.expect_map(item.second, p, {"planner", "scenario", sweep_key});
      } else {
        r.expect_map(item.second, p, {"planner", "scenario"});
      }
      FigureCase c;
      c.planner = r.string(r.required(item.second, p, "planner"), child_path(p, "planner"));
      if (!registries.planners.find(c.planner)) {
        r.fail(item.second, child_path(p, "planner"), fmt::format("unknown planner '{}'", c.planner));
      }
      const YAML::Node scenario = r.required(item.second, p, "scenario");
      c.scenario = r.string(scenario, child_path(p, "scenario"));
      if (std::none_of(spec.scenarios.begin(), spec.scenarios.end(),
                       [&](const Scenario& s) { return s.name == c.scenario; })) {
        r.fail(scenario, child_path(p, "scenario"),
               fmt::format("'{}' is not one of the experiment's scenarios", c.scenario));
      }
      if (sweep_key) c.sweep = read_sweep(r, r.required(item.second, p, sweep_key), child_path(p, sweep_key));
      spec.figures[key] = c;
    }
  }

  if (auto study = r.optional(root, "", "study")) spec.study = read_study(r, *study, spec, registries);
  return spec;
}

namespace {

StudySpec read_study(const YamlReader& r, const YAML::Node& node, const ExperimentSpec& spec,
                     const Registries& registries) {
  const std::string p = "study";
  r.expect_map(node, p, {"planner", "scenario", "axis", "method", "bounds", "count", "seed",
                         "evaluations", "objective", "pareto"});
  StudySpec s;
  s.planner = r.string(r.required(node, p, "planner"), "study.planner");
  if (!registries.planners.find(s.planner)) {
    r.fail(node, "study.planner", fmt::format("unknown planner '{}'", s.planner));
  }
  const YAML::Node scenario = r.required(node, p, "scenario");
  s.scenario = r.string(scenario, "study.scenario");
  if (std::none_of(spec.scenarios.begin(), spec.scenarios.end(),
                   [&](const Scenario& sc) { return sc.name == s.scenario; })) {
    r.fail(scenario, "study.scenario", fmt::format("'{}' is not one of the experiment's scenarios", s.scenario));
  }
  const YAML::Node axis = r.required(node, p, "axis");
  const std::string a = r.string(axis, "study.axis");
  if (a != "x" && a != "y") r.fail(axis, "study.axis", "must be x or y");
  s.axis = a == "x" ? 0 : 1;
  const YAML::Node method = r.required(node, p, "method");
  const std::string m = r.string(method, "study.method");
  const std::pair<const char*, StudyMethod> methods[] = {{"grid", StudyMethod::Grid},
                                                         {"random", StudyMethod::Random},
                                                         {"lhs", StudyMethod::LatinHypercube},
                                                         {"bobyqa", StudyMethod::Bobyqa},
                                                         {"sbplx", StudyMethod::Sbplx}};
  bool known = false;
  for (const auto& [name, value] : methods) {
    if (m == name) {
      s.method = value;
      known = true;
    }
  }
  if (!known) r.fail(method, "study.method", "must be grid, random, lhs, bobyqa or sbplx");

  const YAML::Node bounds = r.required(node, p, "bounds");
  r.expect_map(bounds, "study.bounds", {"q1", "q2", "q3", "q4"});
  for (int i = 0; i < 4; ++i) {
    const std::string key = fmt::format("q{}", i + 1);
    const std::string bp = child_path("study.bounds", key);
    const YAML::Node b = r.required(bounds, "study.bounds", key);
    const auto v = r.numbers(b, bp, 2);
    if (!(v[0] > 0.0) || !(v[1] > v[0])) r.fail(b, bp, "must be [lower, upper] with 0 < lower < upper");
    s.bounds[static_cast<std::size_t>(i)] = {v[0], v[1]};
  }
  const bool sampled = s.method == StudyMethod::Grid || s.method == StudyMethod::Random ||
                       s.method == StudyMethod::LatinHypercube;
  if (sampled) {
    const YAML::Node count = r.required(node, p, "count");
    s.count = r.integer(count, "study.count");
    if (s.count < (s.method == StudyMethod::Grid ? 2 : 1)) {
      r.fail(count, "study.count", s.method == StudyMethod::Grid ? "must be >= 2" : "must be >= 1");
    }
    if (s.method == StudyMethod::Grid && s.count > 40) r.fail(count, "study.count", "a grid takes at most 40 values per q");
  } else {
    const YAML::Node evaluations = r.required(node, p, "evaluations");
    s.evaluations = r.integer(evaluations, "study.evaluations");
    if (s.evaluations < 10) r.fail(evaluations, "study.evaluations", "must be >= 10");
  }
  if (auto seed = r.optional(node, p, "seed")) {
    const int v = r.integer(*seed, "study.seed");
    if (v < 0) r.fail(*seed, "study.seed", "must be >= 0");
    s.seed = static_cast<unsigned>(v);
  }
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
  return s;
}

}  // namespace

}  // namespace pedilab
