#include "core/lipm/interval_problem_check.hpp"

#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace pedilab {

namespace {

std::optional<FieldError> check_finite(const char* key, double value) {
  if (!std::isfinite(value)) return FieldError{key, fmt::format("must be a finite number, got {}", value)};
  return std::nullopt;
}

std::optional<FieldError> check_positive(const char* key, double value) {
  if (auto e = check_finite(key, value)) return e;
  if (!(value > 0.0)) return FieldError{key, fmt::format("must be > 0, got {}", value)};
  return std::nullopt;
}

}  // namespace

std::optional<FieldError> check_interval_problem(const IntervalProblem& p) {
  const std::array<std::pair<const char*, double>, 3> positive{
      {{"omega", p.omega}, {"T", p.T}, {"beta", p.beta}}};
  for (const auto& [key, value] : positive) {
    if (auto e = check_positive(key, value)) return e;
  }
  const std::array<std::pair<const char*, double>, 6> finite{{{"x0", p.initial.position},
                                                              {"v0", p.initial.velocity},
                                                              {"dxZ0", p.desired.zmp_start},
                                                              {"dxZT", p.desired.zmp_end},
                                                              {"dxGT", p.desired.com_end},
                                                              {"dvT", p.desired.velocity_end}}};
  for (const auto& [key, value] : finite) {
    if (auto e = check_finite(key, value)) return e;
  }
  const std::array<double, 4> q{p.weights.q1, p.weights.q2, p.weights.q3, p.weights.q4};
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i]) || !(q[i] > 0.0)) {
      return FieldError{"q", fmt::format("q{} must be a finite number > 0, got {}", i + 1, q[i])};
    }
  }
  return std::nullopt;
}

}  // namespace pedilab
