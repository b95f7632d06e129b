#pragma once
// A pool of worker threads, each with its own PointEvaluator (and so its own planner and stage
// workspaces, made once), that evaluates batches of points in parallel: what a study's optimiser
// needs, one small batch (a candidate on its training scenarios) after another, without paying
// for new workspaces every time.

#include <condition_variable>
#include <exception>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "experiments/run/point_evaluator.hpp"

namespace pedilab {

class PointPool {
 public:
  PointPool(const EvaluationContext& context, int threads);
  ~PointPool();
  PointPool(const PointPool&) = delete;
  PointPool& operator=(const PointPool&) = delete;

  // The formatted cells of each point, in the order given; rethrows a worker's exception.
  std::vector<std::vector<std::string>> evaluate(std::span<const ExperimentPoint> points);

 private:
  void work(const EvaluationContext& context);

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::span<const ExperimentPoint> batch_;
  std::vector<std::vector<std::string>> results_;
  std::size_t next_ = 0, done_ = 0;
  std::size_t generation_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace pedilab
