#include "experiments/run/points.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <fmt/format.h>

namespace pedilab {

namespace {

IntervalOverrides merged(IntervalOverrides a, const IntervalOverrides& b) {
  if (b.T) a.T = b.T;
  if (b.beta) a.beta = b.beta;
  if (b.lift) a.lift = b.lift;
  if (b.com_height) a.com_height = b.com_height;
  if (b.alpha) a.alpha = b.alpha;
  for (std::size_t i = 0; i < 2; ++i) {
    if (b.weights[i]) a.weights[i] = b.weights[i];
  }
  return a;
}

int scenario_index(const ExperimentSpec& spec, const std::string& name) {
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    if (spec.scenarios[i].name == name) return static_cast<int>(i);
  }
  return 0;
}

double log_interpolate(const std::pair<double, double>& bounds, double u) {
  return std::exp(std::log(bounds.first) + u * (std::log(bounds.second) - std::log(bounds.first)));
}

RelaxationWeights weights_at(const StudySpec& s, const std::array<double, 4>& u) {
  return {log_interpolate(s.bounds[0], u[0]), log_interpolate(s.bounds[1], u[1]),
          log_interpolate(s.bounds[2], u[2]), log_interpolate(s.bounds[3], u[3])};
}

}  // namespace

std::string weights_label(const RelaxationWeights& q) {
  return fmt::format("[{} {} {} {}]", q.q1, q.q2, q.q3, q.q4);
}

std::vector<ExperimentPoint> expand_points(const ExperimentSpec& spec) {
  std::vector<ExperimentPoint> points;
  std::vector<std::size_t> counter(spec.variations.size(), 0);
  const std::size_t combinations = std::accumulate(
      spec.variations.begin(), spec.variations.end(), std::size_t{1},
      [](std::size_t n, const VariationAxis& a) { return n * a.values.size(); });
  for (const std::string& planner : spec.planners) {
    for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
      for (std::size_t c = 0; c < combinations; ++c) {
        // Mixed-radix digits of c, the last axis fastest.
        std::size_t rest = c;
        IntervalOverrides variation;
        std::string label;
        for (std::size_t a = spec.variations.size(); a-- > 0;) {
          const VariationAxis& axis = spec.variations[a];
          const std::size_t digit = rest % axis.values.size();
          rest /= axis.values.size();
          variation = merged(variation, axis.values[digit]);
          label = axis.labels[digit] + (label.empty() ? "" : " " + label);
        }
        ExperimentPoint p;
        p.index = static_cast<int>(points.size());
        p.planner = planner;
        p.scenario = static_cast<int>(s);
        p.variation = variation;
        p.label = label.empty() ? "base" : label;
        p.key = fmt::format("{}|{}|{}", planner, spec.scenarios[s].name, p.label);
        points.push_back(p);
      }
    }
  }
  if (spec.study) {
    const auto samples = study_samples(*spec.study);
    for (const RelaxationWeights& q : samples) {
      points.push_back(study_point(spec, q, static_cast<int>(points.size()), "study"));
    }
  }
  return points;
}

ExperimentPoint study_point(const ExperimentSpec& spec, const RelaxationWeights& q, int index,
                            const std::string& tag) {
  const StudySpec& study = *spec.study;
  ExperimentPoint p;
  p.index = index;
  p.planner = study.planner;
  p.scenario = scenario_index(spec, study.scenario);
  p.variation.weights[static_cast<std::size_t>(study.axis)] = q;
  p.label = fmt::format("{} weights.{}={}", tag, study.axis == 0 ? "x" : "y", weights_label(q));
  p.key = fmt::format("{}|{}|{}", p.planner, study.scenario, p.label);
  return p;
}

std::vector<RelaxationWeights> study_samples(const StudySpec& s) {
  std::vector<RelaxationWeights> out;
  // The paper's "applicable to most motions" weights, always evaluated as the reference.
  out.push_back({10.0, 0.1, 1.0, 20.0});
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  switch (s.method) {
    case StudyMethod::Grid: {
      const int n = s.count;
      for (int i = 0; i < n * n * n * n; ++i) {
        std::array<double, 4> u{};
        int rest = i;
        for (int d = 3; d >= 0; --d) {
          u[static_cast<std::size_t>(d)] = static_cast<double>(rest % n) / (n - 1);
          rest /= n;
        }
        out.push_back(weights_at(s, u));
      }
      break;
    }
    case StudyMethod::Random:
      for (int i = 0; i < s.count; ++i) {
        out.push_back(weights_at(s, {uniform(rng), uniform(rng), uniform(rng), uniform(rng)}));
      }
      break;
    case StudyMethod::LatinHypercube: {
      // One sample per stratum in every dimension, strata shuffled independently.
      std::array<std::vector<int>, 4> strata;
      for (auto& column : strata) {
        column.resize(static_cast<std::size_t>(s.count));
        std::iota(column.begin(), column.end(), 0);
        std::shuffle(column.begin(), column.end(), rng);
      }
      for (int i = 0; i < s.count; ++i) {
        std::array<double, 4> u{};
        for (std::size_t d = 0; d < 4; ++d) {
          u[d] = (strata[d][static_cast<std::size_t>(i)] + uniform(rng)) / s.count;
        }
        out.push_back(weights_at(s, u));
      }
      break;
    }
    case StudyMethod::Bobyqa:
    case StudyMethod::Sbplx:
      break;  // the optimiser chooses its points as it goes (study_optimiser.cpp)
  }
  return out;
}

}  // namespace pedilab
