#pragma once
// Name -> factory registries for interval solvers and planners. Everything that picks a planner
// or a solver by name (the CLI, the experiment runner, the conformance suite) goes through these:
// no dispatch on names anywhere else. Each entry declares its traits (planner_traits.hpp) and its
// options (options.hpp); the suites and the report read them from here.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/planning/interval_solver.hpp"
#include "core/planning/options.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/planner_traits.hpp"
#include "core/stabiliser/stabiliser.hpp"
#include "core/stabiliser/stabiliser_traits.hpp"
#include "core/stepping/stepping_layer.hpp"
#include "core/stepping/stepping_traits.hpp"

namespace pedilab {

class UnknownName : public std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

template <class Product, class Settings, class Traits = PlannerTraits>
class Registry {
 public:
  // Receives the entry's options resolved: every key present, each value checked.
  using Factory = std::function<std::unique_ptr<const Product>(const Settings&, const OptionValues&)>;
  struct Entry {
    std::string name;
    std::string description;  // one line, shown by `pedilab list`
    Traits traits;
    OptionDescriptors options;
    Factory factory;

    // Throws OptionError for a bad override, std::invalid_argument for bad settings.
    std::unique_ptr<const Product> create(const Settings& settings, const OptionValues& overrides = {}) const {
      return factory(settings, options.resolve(overrides));
    }
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void add(Entry entry) {
    if (find(entry.name)) throw std::logic_error(fmt::format("{} '{}' registered twice", kind_, entry.name));
    entries_.push_back(std::move(entry));
  }
  // An entry without traits or options (the runner's stages).
  template <class Make>
  void add(std::string name, std::string description, Make make) {
    add(Entry{std::move(name), std::move(description), {}, {},
              [make = std::move(make)](const Settings& s, const OptionValues&) { return make(s); }});
  }

  // A name this build knows but does not have (its backend is configured out), and why: looking
  // it up says so instead of "unknown", and an experiment naming it skips it with that reason.
  void add_unavailable(std::string name, std::string reason) {
    if (find(name) || unavailable_reason(name)) throw std::logic_error(fmt::format("{} '{}' registered twice", kind_, name));
    unavailable_.push_back({std::move(name), std::move(reason)});
  }
  const std::string* unavailable_reason(std::string_view name) const {
    for (const auto& [known, reason] : unavailable_) {
      if (known == name) return &reason;
    }
    return nullptr;
  }
  const std::vector<std::pair<std::string, std::string>>& unavailable() const { return unavailable_; }

  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  const Entry& at(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    if (const std::string* reason = unavailable_reason(name)) {
      throw UnknownName(fmt::format("{} '{}' is not in this build: {}", kind_, name, *reason));
    }
    throw UnknownName(fmt::format("unknown {} '{}' (known: {})", kind_, name, fmt::join(names(), ", ")));
  }

  std::unique_ptr<const Product> create(std::string_view name, const Settings& settings,
                                        const OptionValues& overrides = {}) const {
    return at(name).create(settings, overrides);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::string>> unavailable_;
};

using IntervalSolverRegistry = Registry<IntervalSolver, SolverSettings>;
using PlannerRegistry = Registry<Planner, PlannerSettings>;
using StabiliserRegistry = Registry<Stabiliser, StabiliserSettings, StabiliserTraits>;
using SteppingRegistry = Registry<SteppingLayer, SteppingSettings, SteppingTraits>;

// The registries every front end is built on.
struct Registries {
  IntervalSolverRegistry solvers{"interval solver"};
  PlannerRegistry planners{"planner"};
  StabiliserRegistry stabilisers{"stabiliser"};
  SteppingRegistry stepping{"stepping layer"};
};

// A factory for a class constructed as Concrete(settings, options) with its schema's typed options.
template <class Concrete, class Options>
auto typed_factory(OptionsSchema<Options> schema) {
  return [schema = std::move(schema)](const auto& settings, const OptionValues& values) {
    return std::make_unique<Concrete>(settings, schema.build(values));
  };
}

// A factory for a class constructed as Concrete(settings) (no options).
template <class Concrete>
auto plain_factory() {
  return [](const auto& settings, const OptionValues&) { return std::make_unique<Concrete>(settings); };
}

}  // namespace pedilab
