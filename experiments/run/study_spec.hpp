#pragma once
// The weight-tuning study section of an experiment file:
//
//   study:
//     planner: bcr
//     scenario: walk-forward          # a scenario's `name` among the experiment's scenarios
//     axis: y                         # whose q1..q4 vary: x or y
//     method: lhs                     # grid | random | lhs | bobyqa | sbplx
//     bounds: {q1: [1, 100], q2: [0.01, 1], q3: [0.1, 10], q4: [1, 100]}   # sampled log-uniformly
//     count: 200                      # grid: values per q (count^4 points); random, lhs: samples
//     seed: 1                         # random, lhs
//     evaluations: 150                # bobyqa, sbplx: the optimiser's budget
//     objective: {lipm.zmp_violation_integral: 1.0, lipm.y.com_goal_gap_max: 10.0}
//                                     # a weighted sum of results.csv columns, minimised
//     pareto: [lipm.zmp_violation_integral, lipm.y.com_goal_gap_max]   # feasibility vs accuracy
//
// The paper's weights (10, 0.1, 1, 20) are always evaluated too, as the reference.

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace pedilab {

enum class StudyMethod { Grid, Random, LatinHypercube, Bobyqa, Sbplx };

struct StudySpec {
  std::string planner;
  std::string scenario;
  int axis = 1;  // 0 = x, 1 = y
  StudyMethod method = StudyMethod::LatinHypercube;
  std::array<std::pair<double, double>, 4> bounds{};  // per q_i, lower < upper, both > 0
  int count = 0;
  unsigned seed = 1;
  int evaluations = 0;
  std::vector<std::pair<std::string, double>> objective;  // column, weight
  std::array<std::string, 2> pareto;                      // columns minimised jointly
};

const char* to_string(StudyMethod method);

}  // namespace pedilab
