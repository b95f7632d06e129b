#pragma once
// Time this thread spent waiting for locks that serialise a library that is not thread-safe
// (Ipopt's MUMPS): a planner's measured plan time excludes it, so a planner on one thread is not
// charged for another thread's solve (run_plan subtracts it). Taking such a lock costs one clock
// read on each side when it is free.

#include <chrono>
#include <mutex>

namespace pedilab {

// Seconds this thread has waited in lock_excluding_wait since it started (monotone).
double lock_wait_seconds();

namespace detail {
void add_lock_wait(double seconds);
}  // namespace detail

template <class Mutex>
std::unique_lock<Mutex> lock_excluding_wait(Mutex& mutex) {
  std::unique_lock<Mutex> lock(mutex, std::try_to_lock);
  if (lock.owns_lock()) return lock;
  const auto start = std::chrono::steady_clock::now();
  lock.lock();
  detail::add_lock_wait(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return lock;
}

}  // namespace pedilab
