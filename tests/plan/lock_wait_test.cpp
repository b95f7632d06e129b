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
  // The wait expected is from this thread's lock call to the holder's release, both timed here,
  // so that a loaded machine (which may wake either thread late) cannot fail the test.
  using Clock = std::chrono::steady_clock;
  std::atomic<bool> holding{false};
  Clock::time_point released;
  std::thread holder([&] {
    std::unique_lock hold(m);
    holding = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    released = Clock::now();
    hold.unlock();
  });
  while (!holding) std::this_thread::yield();
  const auto asked = Clock::now();
  { const auto lock = lock_excluding_wait(m); }
  const auto got = Clock::now();
  holder.join();
  const double waited = lock_wait_seconds() - before;
  const double expected = std::chrono::duration<double>(released - asked).count();
  EXPECT_GE(waited, expected - 1e-3);
  EXPECT_LE(waited, std::chrono::duration<double>(got - asked).count() + 1e-3);
  // Another thread's waits are its own.
  double other = -1.0;
  std::thread([&] { other = lock_wait_seconds(); }).join();
  EXPECT_EQ(other, 0.0);
}

}  // namespace
}  // namespace pedilab
