#include "experiments/run/experiment_spec.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string_view>
#include <tuple>

#include <fmt/format.h>

#include "core/config/option_reader.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/planning/registry.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/render_request/render_request.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/replan_every.hpp"
#include "experiments/run/study/study_spec_reader.hpp"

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

const PlannerVariant* ExperimentSpec::variant_named(const std::string& wanted) const {
  for (const auto* list : {&planners, &extra_planners}) {
    for (const PlannerVariant& v : *list) {
      if (v.name == wanted) return &v;
    }
  }
  return nullptr;
}

const SteppingVariant* ExperimentSpec::stepping_named(const std::string& wanted) const {
  for (const SteppingVariant& v : stepping) {
    if (v.name == wanted) return &v;
  }
  return nullptr;
}

const StabiliserVariant* ExperimentSpec::stabiliser_named(const std::string& wanted) const {
  for (const StabiliserVariant& v : stabilisers) {
    if (v.name == wanted) return &v;
  }
  return nullptr;
}

bool is_driving_stage(const std::string& stage) { return stage == "drive" || stage == "drive-online" || stage == "tick"; }

bool ExperimentSpec::drives() const { return std::any_of(stages.begin(), stages.end(), is_driving_stage); }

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

// An item of a variant list (planners, stabilisers, stepping): a registered name, or {name,
// KEY: registered name, options}; `key` is "planner", "stabiliser" or "stepping", `kind` words the
// messages ("planner", "stepping layer", ...). Returns (name, registered name, options).
template <class Registry>
std::tuple<std::string, std::string, OptionValues> read_variant_item(const YamlReader& r, const YAML::Node& node,
                                                                     const std::string& path, const Registry& registry,
                                                                     const char* key, const char* kind) {
  const auto unknown = [&](const std::string& name) {
    return fmt::format("unknown {} '{}' (known: {})", kind, name, fmt::join(registry.names(), ", "));
  };
  if (node.IsScalar()) {
    const std::string name = r.string(node, path);
    if (!registry.find(name)) r.fail(node, path, unknown(name));
    return {name, name, {}};
  }
  r.expect_map(node, path, {"name", key, "options"});
  const std::string name = r.string(r.required(node, path, "name"), child_path(path, "name"));
  const YAML::Node registered_node = r.required(node, path, key);
  const std::string registered = r.string(registered_node, child_path(path, key));
  const auto* entry = registry.find(registered);
  if (!entry) r.fail(registered_node, child_path(path, key), unknown(registered));
  if (name.empty() || name.find_first_of(" ,|.") != std::string::npos) {
    r.fail(node, child_path(path, "name"), "must be a non-empty name without spaces, commas, '|' or '.'");
  }
  OptionValues options;
  if (auto given = r.optional(node, path, "options")) {
    options = read_option_values(r, *given, child_path(path, "options"), entry->options);
  }
  return {name, registered, options};
}

// A variant list's items, each named once; `read_item(node, path)` reads one (nullopt: skipped).
template <class Variant, class ReadItem>
std::vector<Variant> read_variant_list(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                       const std::string& must_be, ReadItem read_item) {
  if (!node.IsSequence() || node.size() == 0) r.fail(node, key, "must be " + must_be);
  std::vector<Variant> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    std::optional<Variant> v = read_item(node[i], index_path(key, i));
    if (!v) continue;
    for (const Variant& earlier : out) {
      if (earlier.name == v->name) r.fail(node[i], index_path(key, i), fmt::format("'{}' is named twice", v->name));
    }
    out.push_back(std::move(*v));
  }
  return out;
}

// The registered planner a `planners` item names, if this build lacks it: the reason.
const std::string* unbuilt_planner(const YAML::Node& item, const Registries& registries) {
  const YAML::Node planner = item.IsMap() ? item["planner"] : item;
  if (!planner || !planner.IsScalar()) return nullptr;
  return registries.planners.unavailable_reason(planner.Scalar());
}

std::vector<PlannerVariant> read_planners(const YamlReader& r, const YAML::Node& node, const Registries& registries,
                                          ExperimentSpec& spec) {
  if (node.IsScalar() && node.Scalar() == "all") {
    std::vector<PlannerVariant> out;
    for (const auto& name : registries.planners.names()) out.push_back({name, name, {}});
    return out;
  }
  return read_variant_list<PlannerVariant>(
      r, node, "planners", "'all' or a non-empty list of planners and variants",
      [&](const YAML::Node& item, const std::string& path) -> std::optional<PlannerVariant> {
        if (const std::string* reason = unbuilt_planner(item, registries)) {
          const YAML::Node name = item.IsMap() ? item["name"] : item;
          spec.unbuilt_variants.push_back(name && name.IsScalar() ? name.Scalar() : "");
          spec.skipped.push_back(fmt::format("{}: {}: '{}' skipped: {}", r.file(), path, spec.unbuilt_variants.back(), *reason));
          return std::nullopt;
        }
        auto [name, planner, options] = read_variant_item(r, item, path, registries.planners, "planner", "planner");
        return PlannerVariant{name, planner, options};
      });
}

std::vector<StabiliserVariant> read_stabilisers(const YamlReader& r, const YAML::Node& node,
                                                const Registries& registries) {
  return read_variant_list<StabiliserVariant>(
      r, node, "stabilisers", "a non-empty list of stabilisers and variants",
      [&](const YAML::Node& item, const std::string& path) -> std::optional<StabiliserVariant> {
        auto [name, stabiliser, options] =
            read_variant_item(r, item, path, registries.stabilisers, "stabiliser", "stabiliser");
        return StabiliserVariant{name, stabiliser, options};
      });
}

std::vector<SteppingVariant> read_stepping(const YamlReader& r, const YAML::Node& node, const Registries& registries) {
  return read_variant_list<SteppingVariant>(
      r, node, "stepping", "a non-empty list of stepping layers and variants",
      [&](const YAML::Node& item, const std::string& path) -> std::optional<SteppingVariant> {
        auto [name, stepping, options] = read_variant_item(r, item, path, registries.stepping, "stepping", "stepping layer");
        // `none` names the commanded footsteps in every row and journal key: never another layer.
        if (name == "none" && stepping != "none") r.fail(item, child_path(path, "name"), "'none' is the registered none");
        return SteppingVariant{name, stepping, options};
      });
}

// `VARIANT.OPTION: [values]`: an option of one of the experiment's planner variants.
VariationAxis read_option_variation(const YamlReader& r, const YAML::Node& node, const std::string& key,
                                    const std::string& path, const ExperimentSpec& spec,
                                    const Registries& registries) {
  const std::size_t dot = key.find('.');
  VariationAxis axis;
  axis.key = key;
  axis.variant = key.substr(0, dot);
  const std::string option = key.substr(dot + 1);
  const PlannerVariant* variant = nullptr;
  for (const PlannerVariant& v : spec.planners) {
    if (v.name == axis.variant) variant = &v;
  }
  if (!variant) {
    std::vector<std::string> names;
    for (const PlannerVariant& v : spec.planners) names.push_back(v.name);
    r.fail(node, path, fmt::format("'{}' is not one of the experiment's planners ({}); keys are VARIANT.OPTION or "
                                   "T, beta, lift, com_height, alpha, weights.x, weights.y",
                                   axis.variant, fmt::join(names, ", ")));
  }
  const OptionDescriptors& descriptors = registries.planners.at(variant->planner).options;
  const OptionDescriptor* d = descriptors.find(option);
  if (!d) {
    r.fail(node, path, fmt::format("{} has no option '{}' ({})", variant->planner, option,
                                   descriptors.all().empty() ? std::string("it has none")
                                                             : fmt::format("known: {}", fmt::join(descriptors.keys(), ", "))));
  }
  if (!node.IsSequence() || node.size() == 0) r.fail(node, path, "must be a non-empty list of values");
  for (std::size_t i = 0; i < node.size(); ++i) {
    OptionValues values;
    values.set(option, read_option_value(r, node[i], index_path(path, i), *d));
    axis.options.push_back(values);
    axis.values.emplace_back();
    axis.labels.push_back(fmt::format("{}={}", option, format_option_value(*d, values.at(option))));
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

}  // namespace

void require_planner(const YamlReader& r, const YAML::Node& at, const std::string& path, const std::string& name,
                     const Registries& registries, ExperimentSpec& spec) {
  if (spec.variant_named(name)) return;
  if (!registries.planners.find(name)) {
    r.fail(at, path, fmt::format("'{}' is neither one of the experiment's planners nor a registered planner", name));
  }
  spec.extra_planners.push_back({name, name, {}});
}

namespace {

// A chosen case's planner (one of the experiment's, or a registered one) and scenario (one of
// the experiment's, by name).
void read_case(const YamlReader& r, const YAML::Node& node, const std::string& p, const Registries& registries,
               ExperimentSpec& spec, std::string& planner, std::string& scenario_name) {
  planner = r.string(r.required(node, p, "planner"), child_path(p, "planner"));
  require_planner(r, node, child_path(p, "planner"), planner, registries, spec);
  const YAML::Node scenario = r.required(node, p, "scenario");
  scenario_name = r.string(scenario, child_path(p, "scenario"));
  if (std::none_of(spec.scenarios.begin(), spec.scenarios.end(),
                   [&](const Scenario& s) { return s.name == scenario_name; })) {
    r.fail(scenario, child_path(p, "scenario"), fmt::format("'{}' is not one of the experiment's scenarios", scenario_name));
  }
}

// Why this build lacks `stage`, or nullptr.
const std::string* unbuilt_reason(const UnbuiltNames& unbuilt, const std::string& stage) {
  for (const auto& [name, reason] : unbuilt) {
    if (name == stage) return &reason;
  }
  return nullptr;
}

// Whether what `path` names needs `stage`, which this build lacks: if so, the line saying it is skipped.
bool skipped_with_stage(const YamlReader& r, const std::string& path, const std::string& stage,
                        const UnbuiltNames& unbuilt, ExperimentSpec& spec) {
  const std::string* reason = unbuilt_reason(unbuilt, stage);
  if (reason) spec.skipped.push_back(fmt::format("{}: {}: skipped with the stage '{}': {}", r.file(), path, stage, *reason));
  return reason != nullptr;
}

void read_report(const YamlReader& r, const YAML::Node& report, const Registries& registries,
                 const UnbuiltNames& unbuilt, ExperimentSpec& spec) {
  r.expect_map(report, "report", {"strips"});
  const YAML::Node strips = r.required(report, "report", "strips");
  if (!strips.IsSequence()) r.fail(strips, "report.strips", "must be a list of {planner, scenario, source, every}");
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const std::string p = index_path("report.strips", i);
    r.expect_map(strips[i], p, {"planner", "scenario", "source", "every", "size"});
    StripCase c;
    read_case(r, strips[i], p, registries, spec, c.planner, c.scenario);
    if (auto source = r.optional(strips[i], p, "source")) {
      c.source = r.string(*source, child_path(p, "source"));
      if (c.source != "whole-body" && c.source != "drive") {
        r.fail(*source, child_path(p, "source"), fmt::format("must be whole-body or drive, got '{}'", c.source));
      }
    }
    if (auto every = r.optional(strips[i], p, "every")) c.every = r.positive(*every, child_path(p, "every"));
    if (auto size = r.optional(strips[i], p, "size")) {
      c.size = r.string(*size, child_path(p, "size"));
      if (!parse_render_size(c.size)) {
        r.fail(*size, child_path(p, "size"), fmt::format("must be WxH, each 16 to {} pixels, got '{}'", kMaxRenderSide, c.size));
      }
    }
    if (!skipped_with_stage(r, p, c.source, unbuilt, spec)) spec.strips.push_back(c);
  }
}

void read_plugins(const YamlReader& r, const YAML::Node& plugins, const std::filesystem::path& folder,
                  ExperimentSpec& spec) {
  const auto files = r.strings(plugins, "plugins");
  for (std::size_t i = 0; i < files.size(); ++i) {
    spec.plugins.push_back(folder / files[i]);
    if (!std::filesystem::exists(spec.plugins.back())) {
      r.fail(plugins[i], index_path("plugins", i), fmt::format("no such file {}", spec.plugins.back().string()));
    }
    load_plugin(spec.plugins.back());  // into default_registries(), before the planners are read
  }
}

// A `{generate: {...}}` item: its scenarios, parsed as the files they will be written as.
void read_generated(const YamlReader& r, const YAML::Node& item, const std::string& path, ExperimentSpec& spec) {
  r.expect_map(item, path, {"generate"});
  const MotionGenerator g = read_motion_generator(r, r.required(item, path, "generate"), path + ".generate");
  for (GeneratedScenario& generated : generate_motions(g, static_cast<int>(spec.motion_generators.size()))) {
    try {
      spec.scenarios.push_back(parse_scenario(generated.text, "scenarios/" + generated.name + ".yaml"));
    } catch (const ConfigError& e) {  // a range the scenario reader refuses (a turn, a width)
      r.fail(item, path + ".generate", fmt::format("generated motion {} is refused: {}", generated.name, e.what()));
    }
    spec.generated_scenarios.push_back(std::move(generated));
  }
  spec.motion_generators.push_back(g);
}

void read_scenarios(const YamlReader& r, const YAML::Node& scenarios, const std::filesystem::path& folder,
                    ExperimentSpec& spec) {
  if (!scenarios.IsSequence()) r.fail(scenarios, "scenarios", "must be a list of scenario files or {generate: {...}}");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string path = index_path("scenarios", i);
    const std::size_t before = spec.scenarios.size();
    if (scenarios[i].IsMap()) {
      read_generated(r, scenarios[i], path, spec);
    } else {
      const auto file = folder / r.string(scenarios[i], path);
      if (!std::filesystem::exists(file)) r.fail(scenarios[i], path, fmt::format("no such file {}", file.string()));
      spec.scenarios.push_back(load_scenario(file));
      spec.scenario_files.push_back(file);
    }
    for (std::size_t k = before; k < spec.scenarios.size(); ++k) {
      for (std::size_t j = 0; j < k; ++j) {
        if (spec.scenarios[j].name == spec.scenarios[k].name) {
          r.fail(scenarios[i], path, fmt::format("two scenarios are named '{}'", spec.scenarios[k].name));
        }
      }
    }
  }
}

// The stages named, those this build lacks skipped with a line each; lipm always first.
void read_stages(const YamlReader& r, const YAML::Node& stages, const std::vector<std::string>& stage_names,
                 const UnbuiltNames& unbuilt_stages, ExperimentSpec& spec) {
  const std::vector<std::string> named_stages = r.strings(stages, "stages");
  for (std::size_t i = 0; i < named_stages.size(); ++i) {
    const std::string& stage = named_stages[i];
    if (std::count(named_stages.begin(), named_stages.end(), stage) > 1) {
      r.fail(stages[i], index_path("stages", i), "given twice");
    }
    if (const std::string* reason = unbuilt_reason(unbuilt_stages, stage)) {
      spec.unbuilt_stages.push_back(stage);
      spec.skipped.push_back(fmt::format("{}: {}: '{}' skipped: {}", r.file(), index_path("stages", i), stage, *reason));
      continue;
    }
    if (std::find(stage_names.begin(), stage_names.end(), stage) == stage_names.end()) {
      r.fail(stages[i], index_path("stages", i),
             fmt::format("unknown stage '{}' (known: {})", stage, fmt::join(stage_names, ", ")));
    }
    spec.stages.push_back(stage);
  }
  if (std::find(spec.stages.begin(), spec.stages.end(), "lipm") == spec.stages.end()) {
    spec.stages.insert(spec.stages.begin(), "lipm");  // every other stage checks the plan
  }
}

// dt, robot, threads.
void read_run_settings(const YamlReader& r, const YAML::Node& root, const std::filesystem::path& folder,
                       ExperimentSpec& spec) {
  if (auto dt = r.optional(root, "", "dt")) spec.dt = r.positive(*dt, "dt");
  if (auto robot = r.optional(root, "", "robot")) {
    spec.robot = folder / r.string(*robot, "robot");
    if (!std::filesystem::exists(spec.robot)) r.fail(*robot, "robot", fmt::format("no such file {}", spec.robot.string()));
  }
  if (auto threads = r.optional(root, "", "threads")) {
    spec.threads = r.integer(*threads, "threads");
    if (spec.threads < 0) r.fail(*threads, "threads", "must be >= 0 (0: all cores)");
  }
}

void read_variations(const YamlReader& r, const YAML::Node& variations, const Registries& registries,
                     ExperimentSpec& spec) {
  if (!variations.IsMap()) r.fail(variations, "variations", "must map keys to lists of values");
  static const std::vector<std::string> interval_keys{"T", "beta", "lift", "com_height", "alpha", "weights.x",
                                                      "weights.y"};
  for (const auto& item : variations) {
    const std::string key = item.first.Scalar();
    const std::string p = child_path("variations", key);
    for (const VariationAxis& earlier : spec.variations) {
      if (earlier.key == key) r.fail(item.first, p, "given twice");
    }
    if (std::find(interval_keys.begin(), interval_keys.end(), key) != interval_keys.end()) {
      spec.variations.push_back(read_variation(r, item.second, key, p));
    } else if (key.find('.') != std::string::npos) {
      const std::string variant = key.substr(0, key.find('.'));
      if (std::count(spec.unbuilt_variants.begin(), spec.unbuilt_variants.end(), variant)) {
        spec.skipped.push_back(fmt::format("{}: {}: skipped with its planner '{}'", r.file(), p, variant));
        continue;
      }
      spec.variations.push_back(read_option_variation(r, item.second, key, p, spec, registries));
    } else {
      r.fail(item.first, p, "unknown key (allowed: T, beta, lift, com_height, alpha, weights.x, weights.y, or VARIANT.OPTION)");
    }
  }
}

// The figures (figure_entries()): each a planner, a scenario and, for a sweep, its values; a
// figure whose planner or stage this build lacks is skipped with a line.
void read_figures(const YamlReader& r, const YAML::Node& figures, const Registries& registries,
                  const UnbuiltNames& unbuilt_stages, ExperimentSpec& spec) {
  std::vector<std::string_view> figure_keys;
  for (const FigureEntry& f : figure_entries()) figure_keys.push_back(f.key);
  r.expect_map(figures, "figures", figure_keys);
  for (const auto& item : figures) {
    const std::string key = item.first.Scalar();
    const std::string p = child_path("figures", key);
    const FigureEntry& figure = *figure_entry(key);  // expect_map refused any other key
    if (!figure.make) {  // its stage is not built, nor its file: its keys are not known either
      if (!skipped_with_stage(r, p, figure.stage, unbuilt_stages, spec)) {
        r.fail(item.first, p, fmt::format("this build cannot draw it (its stage '{}' is not built)", figure.stage));
      }
      continue;
    }
    if (!figure.sweep_key.empty()) {
      r.expect_map(item.second, p, {"planner", "scenario", figure.sweep_key});
    } else {
      r.expect_map(item.second, p, {"planner", "scenario"});
    }
    FigureCase c;
    const YAML::Node named = item.second["planner"];
    if (named && named.IsScalar() &&
        (registries.planners.unavailable_reason(named.Scalar()) ||
         std::count(spec.unbuilt_variants.begin(), spec.unbuilt_variants.end(), named.Scalar()))) {
      spec.skipped.push_back(fmt::format("{}: {}: skipped with its planner '{}'", r.file(), p, named.Scalar()));
      continue;
    }
    read_case(r, item.second, p, registries, spec, c.planner, c.scenario);
    if (!figure.sweep_key.empty()) {
      c.sweep = read_sweep(r, r.required(item.second, p, figure.sweep_key), child_path(p, figure.sweep_key));
    }
    if (!skipped_with_stage(r, p, figure.stage, unbuilt_stages, spec)) spec.figures[key] = c;
  }
}

// The driving factors (replan_every, stepping, stabilisers) mean nothing unless something drives
// the robot: refused then, or skipped with the driving stages this build lacks.
void require_driving(const YamlReader& r, const YAML::Node& root, const UnbuiltNames& unbuilt_stages,
                     ExperimentSpec& spec) {
  if (auto replan_every = r.optional(root, "", "replan_every"); replan_every && !spec.drives()) {
    if (!skipped_with_stage(r, "replan_every", "drive", unbuilt_stages, spec)) {
      r.fail(*replan_every, "replan_every", "no stage drives the robot online (drive-online, tick)");
    }
  }
  for (const char* key : {"stepping", "stabilisers"}) {
    const auto node = r.optional(root, "", key);
    if (!node || spec.drives() || spec.robustness) continue;
    if (!skipped_with_stage(r, key, "drive", unbuilt_stages, spec)) {
      r.fail(*node, key, "no stage drives the robot (drive, drive-online, tick) and there are no robustness trials");
    }
  }
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

ExperimentSpec load_experiment(const std::filesystem::path& path, const Registries& registries,
                               const std::vector<std::string>& stage_names, const UnbuiltNames& unbuilt_stages) {
  const YamlReader r = YamlReader::from_file(path);
  const YAML::Node& root = r.root();
  const std::filesystem::path folder = path.parent_path();
  ExperimentSpec spec;
  spec.file = path;
  spec.text = file_text(path);
  r.expect_map(root, "", {"name", "description", "planners", "scenarios", "stages", "stabilisers", "stepping",
                          "replan_every", "dt", "robot", "threads", "plugins", "variations", "figures", "study",
                          "robustness", "ensemble", "report"});
  spec.name = r.string(r.required(root, "", "name"), "name");
  if (auto d = r.optional(root, "", "description")) spec.description = r.string(*d, "description");
  if (auto plugins = r.optional(root, "", "plugins")) read_plugins(r, *plugins, folder, spec);
  spec.planners = read_planners(r, r.required(root, "", "planners"), registries, spec);
  if (spec.planners.empty()) r.fail(root["planners"], "planners", "none of the planners is in this build");
  read_scenarios(r, r.required(root, "", "scenarios"), folder, spec);
  read_stages(r, r.required(root, "", "stages"), stage_names, unbuilt_stages, spec);
  const auto stabilisers = r.optional(root, "", "stabilisers");
  spec.stabilisers = stabilisers ? read_stabilisers(r, *stabilisers, registries)
                                 : std::vector<StabiliserVariant>{{"none", "none", {}}};
  const auto stepping = r.optional(root, "", "stepping");
  spec.stepping = stepping ? read_stepping(r, *stepping, registries) : std::vector<SteppingVariant>{{"none", "none", {}}};
  if (auto replan_every = r.optional(root, "", "replan_every")) {
    spec.replan_every = read_replan_rates(r, *replan_every, "replan_every");
  }
  read_run_settings(r, root, folder, spec);
  if (auto variations = r.optional(root, "", "variations")) read_variations(r, *variations, registries, spec);
  if (auto figures = r.optional(root, "", "figures")) read_figures(r, *figures, registries, unbuilt_stages, spec);
  if (auto report = r.optional(root, "", "report")) read_report(r, *report, registries, unbuilt_stages, spec);
  if (auto study = r.optional(root, "", "study")) spec.study = read_study(r, *study, spec, registries);
  if (auto robustness = r.optional(root, "", "robustness")) {
    // The trials drive the robot as the drive stages do.
    RobustnessSpec trials = read_robustness(r, *robustness, spec, registries);
    if (!skipped_with_stage(r, "robustness", "drive", unbuilt_stages, spec)) spec.robustness = std::move(trials);
  }
  if (auto ensemble = r.optional(root, "", "ensemble")) {
    EnsembleSpec trials = read_ensemble(r, *ensemble);
    if (!skipped_with_stage(r, "ensemble", "drive", unbuilt_stages, spec)) {
      const auto has = [&](const char* stage) { return std::count(spec.stages.begin(), spec.stages.end(), stage) > 0; };
      if (!has("drive") && !has("drive-online")) r.fail(*ensemble, "ensemble", "no drive stage (drive, drive-online) to run as trials");
      spec.ensemble = std::move(trials);
    }
  }
  require_driving(r, root, unbuilt_stages, spec);
  return spec;
}

}  // namespace pedilab
