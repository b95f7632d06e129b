#pragma once
// Runs jobs (experiment points, robustness trials) on all cores (each thread its own worker and
// workspaces) and, under mpirun, across ranks: rank r takes every size-th pending job, rows
// travel to rank 0, which appends each to the journal as it arrives.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "experiments/run/journal.hpp"
#include "experiments/run/mpi_session.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "experiments/run/progress.hpp"

namespace pedilab {

// One thread's worker: evaluates job `index` of the pending list into its formatted cells.
class JobWorker {
 public:
  virtual ~JobWorker() = default;
  virtual std::vector<std::string> run(std::size_t index) = 0;
};
using WorkerFactory = std::function<std::unique_ptr<JobWorker>()>;

// `keys`: the journal keys of the pending jobs, identical on every rank. On rank 0 `journal` and
// `progress` are used; on the other ranks they may be null.
void run_jobs(const std::vector<std::string>& keys, const WorkerFactory& make_worker, int threads,
              const MpiSession& mpi, Journal* journal, Progress* progress);

// The experiment's points: run_jobs with a PointEvaluator per thread.
void run_points(const EvaluationContext& context, const std::vector<ExperimentPoint>& pending,
                int threads, const MpiSession& mpi, Journal* journal, Progress* progress);

int thread_count(int requested);  // 0: all cores

}  // namespace pedilab
