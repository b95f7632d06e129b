#include "experiments/run/point_pool.hpp"

#include <algorithm>

namespace pedilab {

PointPool::PointPool(const EvaluationContext& context, int threads) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this, &context] { work(context); });
}

PointPool::~PointPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

std::vector<std::vector<std::string>> PointPool::evaluate(std::span<const ExperimentPoint> points) {
  std::unique_lock lock(mutex_);
  batch_ = points;
  results_.assign(points.size(), {});
  next_ = done_ = 0;
  error_ = nullptr;
  ++generation_;
  wake_.notify_all();
  finished_.wait(lock, [&] { return done_ == batch_.size(); });
  batch_ = {};
  if (error_) std::rethrow_exception(error_);
  return std::move(results_);
}

void PointPool::work(const EvaluationContext& context) {
  PointEvaluator evaluator(context);
  std::size_t seen = 0;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && next_ < batch_.size()); });
    if (stopping_) return;
    while (next_ < batch_.size()) {
      const std::size_t i = next_++;
      lock.unlock();
      std::vector<std::string> cells;
      std::exception_ptr error;
      try {
        cells = evaluator.evaluate(batch_[i]);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      results_[i] = std::move(cells);
      if (error && !error_) error_ = error;
      if (++done_ == batch_.size()) finished_.notify_one();
    }
    seen = generation_;
  }
}

}  // namespace pedilab
