// Plan time excludes waiting for a lock that serialises a library (Ipopt's MUMPS lock): a lock
// held by another thread for a known time is recorded as this thread's wait, and a free lock
// records none.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "core/metrics/lock_wait.hpp"

namespace pedilab {
namespace {

TEST(LockWait, CountsTheTimeSpentWaitingForAnotherThreadOnly) {
  std::mutex m;
  const double before = lock_wait_seconds();
  { const auto free_lock = lock_excluding_wait(m); }
  EXPECT_EQ(lock_wait_seconds(), before);
  std::atomic<bool> holding{false};
  std::thread holder([&] {
    const std::lock_guard hold(m);
    holding = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  });
  while (!holding) std::this_thread::yield();
  { const auto lock = lock_excluding_wait(m); }
  holder.join();
  EXPECT_GE(lock_wait_seconds() - before, 0.045);  // the sleep, less clock granularity
  // Another thread's waits are its own.
  double other = -1.0;
  std::thread([&] { other = lock_wait_seconds(); }).join();
  EXPECT_EQ(other, 0.0);
}

}  // namespace
}  // namespace pedilab
