#include "experiments/run/study/study_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/run/study/sobol.hpp"

namespace pedilab {

namespace {

// The variable and its dimension behind flat dimension i.
std::pair<const StudyVariable*, std::size_t> dimension(const StudySpec& s, std::size_t i) {
  for (const StudyVariable& v : s.variables) {
    if (i < v.dimensions()) return {&v, i};
    i -= v.dimensions();
  }
  throw std::out_of_range("study dimension");
}

double from_unit(const StudyVariable& v, std::size_t d, double u) {
  const auto [lo, hi] = v.bounds[d];
  const double x = v.scale == VariableScale::Log ? std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)))
                                                 : lo + u * (hi - lo);
  return v.integer ? std::clamp(std::round(x), std::ceil(lo), std::floor(hi)) : std::clamp(x, lo, hi);
}

double to_unit(const StudyVariable& v, std::size_t d, double x) {
  const auto [lo, hi] = v.bounds[d];
  const double u = v.scale == VariableScale::Log ? (std::log(x) - std::log(lo)) / (std::log(hi) - std::log(lo))
                                                 : (x - lo) / (hi - lo);
  return std::clamp(u, 0.0, 1.0);
}

}  // namespace

Candidate candidate_at(const StudySpec& study, std::span<const double> unit) {
  Candidate c(study.dimensions());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto [v, d] = dimension(study, i);
    c[i] = from_unit(*v, d, unit[i]);
  }
  return c;
}

std::vector<double> unit_of(const StudySpec& study, const Candidate& candidate) {
  std::vector<double> u(candidate.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto [v, d] = dimension(study, i);
    u[i] = std::isnan(candidate[i]) ? 0.5 : to_unit(*v, d, candidate[i]);
  }
  return u;
}

Candidate reference_candidate(const StudySpec& study) {
  Candidate c;
  for (const StudyVariable& v : study.variables) {
    for (std::size_t d = 0; d < v.dimensions(); ++d) {
      c.push_back(v.reference.empty() ? std::nan("") : v.reference[d]);
    }
  }
  return c;
}

std::vector<Candidate> sampled_candidates(const StudySpec& study) {
  const std::size_t dims = study.dimensions();
  std::vector<Candidate> out;
  std::mt19937_64 rng(study.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> u(dims);
  switch (study.method) {
    case StudyMethod::Grid: {
      const auto n = static_cast<std::size_t>(study.count);
      std::size_t total = 1;
      for (std::size_t d = 0; d < dims; ++d) total *= n;
      for (std::size_t i = 0; i < total; ++i) {
        std::size_t rest = i;
        for (std::size_t d = dims; d-- > 0;) {  // the last dimension fastest
          u[d] = static_cast<double>(rest % n) / static_cast<double>(n - 1);
          rest /= n;
        }
        out.push_back(candidate_at(study, u));
      }
      break;
    }
    case StudyMethod::Random:
      for (int i = 0; i < study.evaluations; ++i) {
        for (double& x : u) x = uniform(rng);
        out.push_back(candidate_at(study, u));
      }
      break;
    case StudyMethod::LatinHypercube: {
      // One sample per stratum in every dimension, strata shuffled independently.
      std::vector<std::vector<int>> strata(dims);
      for (auto& column : strata) {
        column.resize(static_cast<std::size_t>(study.evaluations));
        std::iota(column.begin(), column.end(), 0);
        std::shuffle(column.begin(), column.end(), rng);
      }
      for (int i = 0; i < study.evaluations; ++i) {
        for (std::size_t d = 0; d < dims; ++d) {
          u[d] = (strata[d][static_cast<std::size_t>(i)] + uniform(rng)) / study.evaluations;
        }
        out.push_back(candidate_at(study, u));
      }
      break;
    }
    case StudyMethod::Sobol: {
      SobolSequence sobol(static_cast<int>(dims));
      sobol.next();  // the origin: every variable at its lower bound
      // A seed skips ahead, so studies with different seeds see different (still balanced) points.
      for (unsigned i = 0; i < study.seed; ++i) sobol.next();
      for (int i = 0; i < study.evaluations; ++i) out.push_back(candidate_at(study, sobol.next()));
      break;
    }
    default:
      break;  // the optimisers choose their points as they go (study_search.cpp)
  }
  return out;
}

std::string describe_candidate(const StudySpec& study, const Candidate& candidate) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  for (const StudyVariable& v : study.variables) {
    std::vector<std::string> values;
    for (std::size_t d = 0; d < v.dimensions(); ++d, ++i) {
      values.push_back(std::isnan(candidate[i]) ? std::string("scenario") : fmt::format("{}", candidate[i]));
    }
    parts.push_back(v.dimensions() > 1 ? fmt::format("{}=[{}]", v.key, fmt::join(values, " "))
                                       : fmt::format("{}={}", v.key, values.front()));
  }
  return fmt::format("{}", fmt::join(parts, " "));
}

void apply_candidate(const StudySpec& study, const Candidate& candidate, ExperimentPoint& point) {
  std::size_t i = 0;
  for (const StudyVariable& v : study.variables) {
    const double x = candidate[i];
    switch (v.target) {
      case VariableTarget::Weights: {
        if (!std::isnan(x)) {
          point.variation.weights[static_cast<std::size_t>(v.axis)] =
              RelaxationWeights{candidate[i], candidate[i + 1], candidate[i + 2], candidate[i + 3]};
        }
        break;
      }
      case VariableTarget::IntervalSetting:
        if (!std::isnan(x)) point.variation.*v.setting = x;
        break;
      case VariableTarget::PlannerOption:
        if (!std::isnan(x)) point.options.set(v.key, x);
        break;
    }
    i += v.dimensions();
  }
}

}  // namespace pedilab
