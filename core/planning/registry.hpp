#pragma once
// Name -> factory registries for interval solvers and planners. Everything that picks a planner
// or a solver by name (the CLI, the experiment runner, the conformance suite) goes through these:
// no dispatch on names anywhere else.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/planning/interval_solver.hpp"
#include "core/planning/planner.hpp"

namespace pedilab {

class UnknownName : public std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

template <class Product, class Settings>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<const Product>(const Settings&)>;
  struct Entry {
    std::string name;
    std::string description;  // one line, shown by `pedilab list`
    Factory factory;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void add(std::string name, std::string description, Factory factory) {
    if (find(name)) throw std::logic_error(fmt::format("{} '{}' registered twice", kind_, name));
    entries_.push_back({std::move(name), std::move(description), std::move(factory)});
  }

  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  const Entry& at(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    throw UnknownName(fmt::format("unknown {} '{}' (known: {})", kind_, name,
                                  fmt::join(names(), ", ")));
  }

  std::unique_ptr<const Product> create(std::string_view name, const Settings& settings) const {
    return at(name).factory(settings);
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
};

using IntervalSolverRegistry = Registry<IntervalSolver, SolverSettings>;
using PlannerRegistry = Registry<Planner, PlannerSettings>;

// The two registries every front end is built on.
struct Registries {
  IntervalSolverRegistry solvers{"interval solver"};
  PlannerRegistry planners{"planner"};
};

}  // namespace pedilab
