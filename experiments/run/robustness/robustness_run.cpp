#include "experiments/run/robustness/robustness_run.hpp"

#include <sstream>

#include <fmt/format.h>

#include "core/driver/model_perturbation.hpp"
#include "experiments/run/executor.hpp"
#include "experiments/run/robustness/trial_runner.hpp"

namespace pedilab {

namespace {

struct TrialJob {
  TrialCase c;
  int trial = 0;            // trial jobs
  double direction = 0.0;   // capacity jobs
};

std::vector<TrialCase> cases(const RobustnessSpec& r) {
  std::vector<TrialCase> out;
  for (const std::string& planner : r.planners) {
    for (const std::string& stabiliser : r.stabilisers) {
      for (const std::string& stepping : r.stepping) {
        for (const std::optional<double>& rate : r.replan_every) {
          for (const std::string& scenario : r.scenarios) {
            for (const std::string& mode : r.modes) {
              const DriveMode m = *parse_drive_mode(mode);
              if (rate && m == DriveMode::Playback) continue;  // plans made beforehand do not replan
              out.push_back({planner, stabiliser, stepping, scenario, m, rate});
            }
          }
        }
      }
    }
  }
  return out;
}

// A stepping layer other than none, then a replan rate, join the key after the stabiliser (the
// keys of runs before either existed, unchanged).
std::string case_key(const TrialCase& c) {
  std::string driving = c.stabiliser;
  if (c.stepping != "none") driving += "|stepping=" + c.stepping;
  if (c.replan_every) driving += "|replan=" + c.replan_label();
  return fmt::format("{}|{}|{}|{}", c.planner, driving, c.scenario, to_string(c.mode));
}

// Runs `jobs` through their journal (only those not done yet) and returns every row in job order.
ResultsTable run_table(const std::vector<std::string>& keys,
                       const std::vector<std::string>& columns, const std::filesystem::path& journal_path,
                       const std::string& fingerprint, const WorkerFactory& make_worker, int threads,
                       const MpiSession& mpi) {
  std::unique_ptr<Journal> journal;
  std::vector<std::string> pending;
  std::vector<std::size_t> pending_jobs;
  std::string failure;
  if (mpi.rank() == 0) {
    try {
      journal = std::make_unique<Journal>(journal_path, fingerprint, columns);
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!journal->done().count(keys[i])) pending.push_back(std::to_string(i));
      }
    } catch (const std::exception& e) {
      failure = e.what();
    }
  }
  if (!mpi.all_ok(failure.empty())) throw std::runtime_error(failure.empty() ? "another rank failed" : failure);
  // Every rank learns the pending job indices from rank 0.
  std::string list;
  for (const auto& p : pending) list += p + " ";
  std::stringstream in(mpi.broadcast(list));
  pending.clear();
  for (std::size_t i; in >> i;) {
    pending_jobs.push_back(i);
    pending.push_back(keys[i]);
  }
  const WorkerFactory pending_worker = [&]() -> std::unique_ptr<JobWorker> {
    struct Remap final : JobWorker {
      std::unique_ptr<JobWorker> inner;
      const std::vector<std::size_t>* jobs = nullptr;
      std::vector<std::string> run(std::size_t i) override { return inner->run((*jobs)[i]); }
    };
    auto w = std::make_unique<Remap>();
    w->inner = make_worker();
    w->jobs = &pending_jobs;
    return w;
  };
  std::unique_ptr<Progress> progress;
  if (mpi.rank() == 0 && !pending.empty()) {
    progress = std::make_unique<Progress>("pedilab run: " + journal_path.stem().string(), static_cast<long>(pending.size()));
  }
  run_jobs(pending, pending_worker, threads, mpi, journal.get(), progress.get());
  if (progress) progress->finish();
  ResultsTable table;
  table.header = columns;
  if (mpi.rank() == 0) {
    for (const std::string& key : keys) table.rows.push_back(journal->done().at(key));
  }
  return table;
}

}  // namespace

RobustnessTables run_robustness(const ExperimentSpec& spec, const EvaluationContext& context,
                                std::shared_ptr<const RobotModel> model, const std::filesystem::path& out,
                                int threads, const MpiSession& mpi, const std::string& fingerprint_text) {
  const RobustnessSpec& r = *spec.robustness;
  RobustnessTables tables;
  const int links = perturbed_link_count(*model);
  std::vector<TrialJob> trials;
  std::vector<std::string> trial_keys;
  for (const TrialCase& c : cases(r)) {
    for (int t = 0; t < r.trials; ++t) {
      trials.push_back({c, t, 0.0});
      trial_keys.push_back(fmt::format("{}|{}", case_key(c), t));
    }
  }
  struct TrialWorker final : JobWorker {
    TrialWorker(const EvaluationContext& context, std::shared_ptr<const RobotModel> model,
                const std::vector<TrialJob>& jobs, const RobustnessSpec& spec, int links)
        : runner_(context, std::move(model)), jobs_(jobs), spec_(spec), links_(links) {}
    std::vector<std::string> run(std::size_t i) override {
      return runner_.run_trial(jobs_[i].c, draw_trial(spec_, jobs_[i].trial, links_));
    }
    TrialRunner runner_;
    const std::vector<TrialJob>& jobs_;
    const RobustnessSpec& spec_;
    int links_;
  };
  const std::string fingerprint = fingerprint_of(fingerprint_text + "|robustness");
  tables.trials = run_table(trial_keys, trial_columns(), out / "robustness_journal.csv", fingerprint,
                            [&] { return std::make_unique<TrialWorker>(context, model, trials, r, links); }, threads,
                            mpi);
  if (r.capacity) {
    std::vector<TrialJob> jobs;
    std::vector<std::string> keys;
    for (const TrialCase& c : cases(r)) {
      for (int d = 0; d < r.capacity->directions; ++d) {
        const double direction = 360.0 * d / r.capacity->directions;
        jobs.push_back({c, 0, direction});
        keys.push_back(fmt::format("{}|capacity|{}", case_key(c), direction));
      }
    }
    struct CapacityWorker final : JobWorker {
      CapacityWorker(const EvaluationContext& context, std::shared_ptr<const RobotModel> model,
                     const std::vector<TrialJob>& jobs)
          : runner_(context, std::move(model)), jobs_(jobs) {}
      std::vector<std::string> run(std::size_t i) override { return runner_.run_capacity(jobs_[i].c, jobs_[i].direction); }
      TrialRunner runner_;
      const std::vector<TrialJob>& jobs_;
    };
    tables.capacity = run_table(keys, capacity_columns(), out / "capacity_journal.csv",
                                fingerprint_of(fingerprint_text + "|capacity"),
                                [&] { return std::make_unique<CapacityWorker>(context, model, jobs); }, threads, mpi);
  }
  return tables;
}

}  // namespace pedilab
