#pragma once
// The push that fells the robot half the time, from randomised trials rather than a bisection on
// the nominal robot: survival is not monotone in the push for a chaotic system, so the fall is
// modelled as a probability, fitted by Firth's logistic regression (reports/report/logistic_fit):
// - any direction: P(fall) = sigma(b0 + b1 J) in the impulse J [N s], the push's direction drawn
//   as the trials drew it; its 50 % impulse J50 = -b0 / b1;
// - per direction, with enough trials: P(fall) = sigma(b0 + b1 J + c cos t + s sin t) (one
//   harmonic of the direction t: forward against backward, left against right), J50(t) =
//   -(b0 + c cos t + s sin t) / b1 in 8 directions and its least over them.
// Each with a 95 % percentile interval from a bootstrap over the trials.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pedilab {

inline constexpr int kTrialCapacityDirections = 8;   // 0, 45, ..., 315 deg
inline constexpr int kTrialsForAnyDirection = 24;    // the pooled model's 2 coefficients
inline constexpr int kTrialsPerDirectionModel = 100;  // the directional model's 4, 25 trials each

struct HalfFallImpulse {
  double j50 = 0.0, low = 0.0, high = 0.0;  // [N s]; infinite: never reaches 50 %
};

struct DirectionalCapacity {
  std::vector<double> direction_deg;     // kTrialCapacityDirections of them
  std::vector<HalfFallImpulse> impulse;  // per direction
  HalfFallImpulse least;                 // the least over the directions, its own interval
  double least_direction_deg = 0.0;
};

struct TrialCapacity {
  // Empty when it could be fitted; else why not (too few trials, no falls, every trial fell, falls
  // not rising with the impulse).
  std::string unavailable;
  HalfFallImpulse any_direction;
  std::optional<DirectionalCapacity> by_direction;  // with kTrialsPerDirectionModel trials or more
};

// `impulse`, `direction_deg`, `fell`: one per trial. The bootstrap draws `resamples` sets of
// trial indices from `seed` and the number of trials alone, so combinations with the same
// trials are resampled alike (paired).
TrialCapacity trial_capacity(const std::vector<double>& impulse, const std::vector<double>& direction_deg,
                             const std::vector<bool>& fell, int resamples = 200, std::uint64_t seed = 1);

}  // namespace pedilab
