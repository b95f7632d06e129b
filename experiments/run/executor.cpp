#include "experiments/run/executor.hpp"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace pedilab {

namespace {

// Rows finished by the workers, waiting for the main thread (the only one that writes or calls MPI).
class RowQueue {
 public:
  void push(std::string key, std::vector<std::string> cells) {
    {
      std::lock_guard lock(mutex_);
      rows_.emplace_back(std::move(key), std::move(cells));
    }
    ready_.notify_one();
  }
  void fail(std::exception_ptr error) {
    {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = error;
    }
    ready_.notify_one();
  }
  void worker_done() {
    {
      std::lock_guard lock(mutex_);
      ++finished_workers_;
    }
    ready_.notify_one();
  }
  // Waits briefly for rows; returns what is there.
  std::deque<std::pair<std::string, std::vector<std::string>>> take(int& finished_workers,
                                                                     std::exception_ptr& error) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, std::chrono::milliseconds(2), [&] { return !rows_.empty() || error_; });
    finished_workers = finished_workers_;
    error = error_;
    return std::exchange(rows_, {});
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<std::string, std::vector<std::string>>> rows_;
  int finished_workers_ = 0;
  std::exception_ptr error_;
};

std::string joined_row(const std::string& key, const std::vector<std::string>& cells) {
  std::string out = key;
  for (const auto& c : cells) out += "," + c;
  return out;
}

std::pair<std::string, std::vector<std::string>> split_row(const std::string& row) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = row.find(',', start);
    fields.push_back(row.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::string key = fields.front();
  fields.erase(fields.begin());
  return {key, fields};
}

}  // namespace

int thread_count(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

void run_points(const EvaluationContext& context, const std::vector<ExperimentPoint>& pending,
                int threads, const MpiSession& mpi, Journal* journal, Progress* progress) {
  struct PointWorker final : JobWorker {
    PointWorker(const EvaluationContext& context, const std::vector<ExperimentPoint>& points)
        : evaluator_(context), points_(points) {}
    std::vector<std::string> run(std::size_t index) override { return evaluator_.evaluate(points_[index]); }
    PointEvaluator evaluator_;
    const std::vector<ExperimentPoint>& points_;
  };
  std::vector<std::string> keys;
  for (const ExperimentPoint& p : pending) keys.push_back(p.key);
  run_jobs(keys, [&] { return std::make_unique<PointWorker>(context, pending); }, threads, mpi, journal, progress);
}

// Longer than 60 lines: the worker threads and the rank-0 collection loop share the queue, the
// stop flag and the error; kept in one function so that their hand-over is read in one place.
void run_jobs(const std::vector<std::string>& keys, const WorkerFactory& make_worker, int threads,
              const MpiSession& mpi, Journal* journal, Progress* progress) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(mpi.size())) == mpi.rank()) mine.push_back(i);
  }
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(mine.size())));
  RowQueue queue;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::vector<std::thread> pool;
  for (int w = 0; w < (mine.empty() ? 0 : workers); ++w) {
    pool.emplace_back([&] {
      try {
        const std::unique_ptr<JobWorker> worker = make_worker();
        for (std::size_t i = next++; i < mine.size() && !stop; i = next++) {
          queue.push(keys[mine[i]], worker->run(mine[i]));
        }
      } catch (...) {
        queue.fail(std::current_exception());
      }
      queue.worker_done();
    });
  }
  const int started = static_cast<int>(pool.size());
  long written = 0;
  int ranks_done = 0;
  std::exception_ptr error;
  auto record = [&](const std::string& key, const std::vector<std::string>& cells) {
    journal->append(key, cells);
    ++written;
    if (progress) progress->advance(written);
  };
  while (true) {
    int finished = 0;
    auto rows = queue.take(finished, error);
    if (error) break;
    for (auto& [key, cells] : rows) {
      if (mpi.rank() == 0) {
        record(key, cells);
      } else {
        mpi.send_row(joined_row(key, cells));
      }
    }
    if (mpi.rank() == 0) {
      while (auto message = mpi.poll()) {
        if (message->done) {
          ++ranks_done;
        } else {
          const auto [key, cells] = split_row(message->row);
          record(key, cells);
        }
      }
    }
    const bool local_done = finished == started;
    if (local_done && (mpi.rank() != 0 || ranks_done == mpi.size() - 1)) {
      // Drain rows pushed between take() and the last worker's exit.
      int ignored = 0;
      auto rest = queue.take(ignored, error);
      for (auto& [key, cells] : rest) {
        if (mpi.rank() == 0) record(key, cells); else mpi.send_row(joined_row(key, cells));
      }
      break;
    }
  }
  stop = true;
  for (auto& t : pool) t.join();
  if (mpi.rank() != 0) mpi.send_done();
  if (error) std::rethrow_exception(error);
}

}  // namespace pedilab
