#include "core/driver/plan_ahead.hpp"

#include <chrono>
#include <stdexcept>

namespace pedilab {

PlanAhead::PlanAhead() : worker_([this] { work(); }) {}

PlanAhead::~PlanAhead() {
  // A request in flight still uses the caller's planner and plan: let it finish first.
  for (int p = phase_.load(std::memory_order_acquire); p == Requested; p = phase_.load(std::memory_order_acquire)) {
    phase_.wait(p, std::memory_order_acquire);
  }
  phase_.store(Stop, std::memory_order_release);
  phase_.notify_all();
  worker_.join();
}

void PlanAhead::submit(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& predicted,
                       std::span<const StepCommand> commands, IntervalPlan& out) {
  if (phase_.load(std::memory_order_acquire) != Idle) throw std::logic_error("PlanAhead: a plan is already in flight");
  planner_ = &planner;
  workspace_ = &workspace;
  predicted_ = predicted;
  commands_ = commands;
  out_ = &out;
  phase_.store(Requested, std::memory_order_release);
  phase_.notify_one();
}

bool PlanAhead::pick_up() {
  for (int p = phase_.load(std::memory_order_acquire); p == Requested; p = phase_.load(std::memory_order_acquire)) {
    phase_.wait(p, std::memory_order_acquire);
  }
  if (phase_.load(std::memory_order_acquire) != Done) throw std::logic_error("PlanAhead: nothing was submitted");
  phase_.store(Idle, std::memory_order_release);
  return !failed_;
}

void PlanAhead::work() {
  for (;;) {
    int p = phase_.load(std::memory_order_acquire);
    while (p == Idle || p == Done) {
      phase_.wait(p, std::memory_order_acquire);
      p = phase_.load(std::memory_order_acquire);
    }
    if (p == Stop) return;
    const auto start = std::chrono::steady_clock::now();
    failed_ = false;
    try {
      planner_->plan({predicted_, commands_}, *workspace_, *out_);
    } catch (const std::exception& e) {  // InvalidCommand, NumericalError: the drive's result
      failed_ = true;
      error_ = e.what();
    }
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    phase_.store(Done, std::memory_order_release);
    phase_.notify_all();
  }
}

}  // namespace pedilab
