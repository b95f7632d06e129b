#pragma once
// Cases for bcr-adaptive's tests: the shipped scenarios with their own weights and with random
// ones (as a study varies them), planned by bcr or by bcr-adaptive through the registry.

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab::test {

struct ScenarioCase {
  std::string label;  // "walk-forward" or "walk-forward, weights 3"
  PlannerState initial;
  std::vector<StepCommand> steps;
};

// Log-uniform bounds of q1..q4 for random weights; the default study's by default.
using WeightBounds = std::array<std::pair<double, double>, 4>;
inline constexpr WeightBounds kStudyBounds{{{1.0, 100.0}, {0.01, 1.0}, {0.1, 10.0}, {1.0, 100.0}}};

// Every shipped scenario with its own weights, then `random_variants` copies of each with random
// log-uniform weights per axis within `bounds`, the same for every step of a copy as a study sets them.
inline std::vector<ScenarioCase> scenario_cases(int random_variants, const WeightBounds& bounds = kStudyBounds,
                                                unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  const auto log_uniform = [&](const std::pair<double, double>& b) {
    return std::exp(std::uniform_real_distribution<double>(std::log(b.first), std::log(b.second))(rng));
  };
  std::vector<ScenarioCase> out;
  for (const auto& path : shipped_scenarios()) {
    const Scenario s = load_scenario(path);
    out.push_back({s.name, s.initial, s.steps});
    for (int v = 0; v < random_variants; ++v) {
      ScenarioCase c{s.name + ", weights " + std::to_string(v), s.initial, s.steps};
      std::array<RelaxationWeights, 2> w;
      for (auto& q : w) {
        q = {log_uniform(bounds[0]), log_uniform(bounds[1]), log_uniform(bounds[2]), log_uniform(bounds[3])};
      }
      for (StepCommand& step : c.steps) step.weights = w;
      out.push_back(std::move(c));
    }
  }
  return out;
}

inline std::unique_ptr<const Planner> make_planner(const std::string& name, const OptionValues& options = {}) {
  return default_registries().planners.create(name, robot_planner_settings(), options);
}

inline std::vector<IntervalPlan> plan_case(const Planner& planner, const ScenarioCase& c) {
  auto workspace = planner.make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(planner, *workspace, c.initial, c.steps, plans);
  return plans;
}

// The interval `plan` was asked for, planned again by `planner` from the same state and command
// with the given weights.
inline IntervalPlan replan(const Planner& planner, const IntervalPlan& plan,
                           const std::array<RelaxationWeights, 2>& weights) {
  StepCommand command = plan.command;
  command.weights = weights;
  auto workspace = planner.make_workspace();
  IntervalPlan out;
  planner.plan({plan.start, std::span<const StepCommand>(&command, 1)}, *workspace, out);
  return out;
}

}  // namespace pedilab::test
