#pragma once
// The controller's share of one control period ("tick"), on a monotonic clock: resumed and paused
// around the controller's parts (the estimate of the measurement just taken, at an interval
// boundary the plan, the IK step, the joint references), so that the robot's own step (the
// simulator) is never in it. No allocation.

#include <chrono>

namespace pedilab {

class TickClock {
 public:
  using Clock = std::chrono::steady_clock;

  void resume() { started_ = Clock::now(); }
  void pause() { elapsed_ += Clock::now() - started_; }
  // Pauses and returns the tick's time [s]; the next tick starts from zero.
  double finish() {
    pause();
    const double seconds = std::chrono::duration<double>(elapsed_).count();
    elapsed_ = Clock::duration::zero();
    return seconds;
  }
  void reset() { elapsed_ = Clock::duration::zero(); }

 private:
  Clock::time_point started_{};
  Clock::duration elapsed_{};
};

}  // namespace pedilab
