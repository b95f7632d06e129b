#pragma once
// Runs experiment points on all cores (each thread its own workspaces) and, under mpirun, across
// ranks: rank r takes every size-th pending point, rows travel to rank 0, which appends each to
// the journal as it arrives.

#include <functional>
#include <vector>

#include "experiments/run/journal.hpp"
#include "experiments/run/mpi_session.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "experiments/run/progress.hpp"

namespace pedilab {

// `pending`: the points not in the journal, identical on every rank. On rank 0 `journal` and
// `progress` are used; on the other ranks they may be null.
void run_points(const EvaluationContext& context, const std::vector<ExperimentPoint>& pending,
                int threads, const MpiSession& mpi, Journal* journal, Progress* progress);

int thread_count(int requested);  // 0: all cores

}  // namespace pedilab
