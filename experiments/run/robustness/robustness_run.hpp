#pragma once
// Runs an experiment's robustness section: every planner x stabiliser x scenario x mode x trial
// (and, with `capacity:`, every direction's push-capacity bisection) as journaled jobs on all
// cores and MPI ranks, resumable like the points. Rank 0 gets the tables in job order.

#include <filesystem>
#include <memory>
#include <optional>

#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/mpi_session.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "reports/robustness/robustness_results.hpp"  // RobustnessTables

namespace pedilab {

// Every rank calls it; the tables are filled on rank 0 only. Throws on I/O errors and on a
// journal of another experiment.
RobustnessTables run_robustness(const ExperimentSpec& spec, const EvaluationContext& context,
                                std::shared_ptr<const RobotModel> model, const std::filesystem::path& out,
                                int threads, const MpiSession& mpi, const std::string& fingerprint_text);

}  // namespace pedilab
