#pragma once
// Planning the next interval ahead of time, as a robot whose planner does not fit one control
// period must: a second thread plans the next interval from the predicted state at the boundary
// (the current plan's end state) while the control loop runs on; at the boundary the loop picks
// the plan up. The handoff is one atomic phase word (C++20 atomic wait/notify): submitting and
// picking up neither lock nor allocate, and only a plan not ready at the boundary makes the loop
// wait for it (a deadline miss, counted by the caller).
//
// One request at a time; the thread lives as long as the PlanAhead. The planner, its workspace,
// the commands and the output plan must stay untouched by others until the request is picked up.

#include <atomic>
#include <span>
#include <string>
#include <thread>

#include "core/planning/planner.hpp"

namespace pedilab {

class PlanAhead {
 public:
  PlanAhead();
  ~PlanAhead();
  PlanAhead(const PlanAhead&) = delete;
  PlanAhead& operator=(const PlanAhead&) = delete;

  // Starts planning commands.front() from `predicted` into `out`. Only when idle (nothing
  // submitted, or the last result picked up); std::logic_error otherwise.
  void submit(const Planner& planner, PlannerWorkspace& workspace, const PlannerState& predicted,
              std::span<const StepCommand> commands, IntervalPlan& out);
  bool busy() const { return phase_.load(std::memory_order_acquire) != Phase::Idle; }
  // The submitted plan is done (pick it up without waiting).
  bool ready() const { return phase_.load(std::memory_order_acquire) == Phase::Done; }
  // Waits for the submitted plan (returns at once if ready()) and makes the PlanAhead idle. False
  // if the planner threw (error() has its message). seconds(): the planner's wall time.
  bool pick_up();
  const std::string& error() const { return error_; }
  double seconds() const { return seconds_; }

 private:
  enum Phase : int { Idle, Requested, Done, Stop };
  void work();

  std::atomic<int> phase_{Idle};
  // The request, written before phase_ becomes Requested, read by the worker after it sees it.
  const Planner* planner_ = nullptr;
  PlannerWorkspace* workspace_ = nullptr;
  PlannerState predicted_;
  std::span<const StepCommand> commands_;
  IntervalPlan* out_ = nullptr;
  // The result, written before phase_ becomes Done.
  bool failed_ = false;
  std::string error_;
  double seconds_ = 0.0;
  std::thread worker_;  // last: started once the members above exist
};

}  // namespace pedilab
