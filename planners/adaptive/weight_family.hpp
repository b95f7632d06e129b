#pragma once
// The one-dimensional family of relaxation weights bcr-adaptive chooses from, per axis: the
// command's weights with the ZMP-end weights (q1, q2) scaled by log-spaced factors against the
// goal weights (q3, q4). The relaxed solution (21) depends on Q only up to a common factor, so
// this one ratio is the trade the paper describes: a smaller q1, q2 holds the ZMP ends nearer
// their desired values in the support region (feasibility), a larger one the COM goal state
// (accuracy; Appendix III's two limits). q3, q4 stay the command's, so every candidate's goal
// cost is measured in the same weighting.

#include <array>

#include "core/lipm/axis_types.hpp"
#include "planners/adaptive/adaptive_options.hpp"

namespace pedilab {

class WeightFamily {
 public:
  static constexpr int kMaxSize = 2 * kMaxCandidatesEachSide + 1;

  // Steps -n..n of 10^(span k / n); step 0 is exactly the command's weights.
  WeightFamily(double span_decades, int candidates_each_side);

  int size() const { return 2 * each_side_ + 1; }
  int each_side() const { return each_side_; }
  // The candidate at index i in [0, size()): step i - each_side(), from the most feasible (most
  // negative step) to the most accurate.
  int step(int index) const { return index - each_side_; }
  int centre_index() const { return each_side_; }
  double scale(int index) const { return scales_[static_cast<std::size_t>(index)]; }
  RelaxationWeights candidate(const RelaxationWeights& centre, int index) const;

 private:
  int each_side_ = 0;
  std::array<double, kMaxSize> scales_{};
};

// The relaxed objective's goal terms in the command's goal weights, both deviations in metres
// (vT scaled by 1/omega, as in xi): (xGT - dxGT)^2 / q3 + ((vT - dvT) / omega)^2 / q4.
double squared_goal_miss(const IntervalProblem& problem, const RelaxationWeights& goal_weights,
                         const BoundaryValues& planned);

}  // namespace pedilab
