#include "planners/adaptive/weight_family.hpp"

#include <cmath>
#include <stdexcept>

namespace pedilab {

WeightFamily::WeightFamily(double span_decades, int candidates_each_side) : each_side_(candidates_each_side) {
  if (candidates_each_side < 0 || candidates_each_side > kMaxCandidatesEachSide || !(span_decades >= 0.0)) {
    throw std::invalid_argument("WeightFamily: candidates_each_side or span_decades out of range");
  }
  for (int i = 0; i < size(); ++i) {
    const int k = step(i);
    // Step 0 is 10^0 = 1 exactly: the centre candidate is the command's weights bit for bit.
    scales_[static_cast<std::size_t>(i)] = k == 0 ? 1.0 : std::pow(10.0, span_decades * k / each_side_);
  }
}

RelaxationWeights WeightFamily::candidate(const RelaxationWeights& centre, int index) const {
  const double s = scale(index);
  return {centre.q1 * s, centre.q2 * s, centre.q3, centre.q4};
}

double squared_goal_miss(const IntervalProblem& problem, const RelaxationWeights& goal_weights,
                         const BoundaryValues& planned) {
  const double position = planned.com_end - problem.desired.com_end;
  const double velocity = (planned.velocity_end - problem.desired.velocity_end) / problem.omega;
  return position * position / goal_weights.q3 + velocity * velocity / goal_weights.q4;
}

}  // namespace pedilab
