#pragma once
// The study's derivative-free optimiser (NLopt BOBYQA or Sbplx) over log q1..q4 within the
// bounds, started from the paper's (10, 0.1, 1, 20) clamped into them. Each evaluation is an
// experiment point: journaled like any other, so a resumed run replays the same path.

#include <vector>

#include "experiments/run/journal.hpp"
#include "experiments/run/point_evaluator.hpp"

namespace pedilab {

struct OptimiserOutcome {
  int evaluations = 0;
  const char* status = "";
};

// Appends the evaluated points to `points` (indices continue from points.size()).
OptimiserOutcome run_study_optimiser(const ExperimentSpec& spec, const EvaluationContext& context,
                                     Journal& journal, std::vector<ExperimentPoint>& points);

}  // namespace pedilab
