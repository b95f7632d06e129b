#pragma once
// Every horizon QP the mpc planner solves in a plan, copied out through its observer hook
// (HorizonQpObserver), for the tests and the Mpc/qp_solve benchmarks.

#include <span>
#include <vector>

#include "baselines/mpc/mpc_planner.hpp"
#include "tests/mpc/random_qp.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab::test {

// Every horizon QP of a plan, kept for checks after the plan.
struct RecordedQp {
  int interval = 0;
  int period = 0;
  test::Qp qp;
  Eigen::VectorXd solution, multipliers;
  SolveStatus status = SolveStatus::Solved;
  int iterations = 0;
  std::vector<int> warm_rows;
  std::vector<double> sample_depth;  // of the predicted ZMP in each sample's polygon
  std::vector<double> sample_time;
  Eigen::Vector2d first_zmp;        // predicted at the first sample
  HalfPlanes first_polygon;         // the first sample's, at the end of the applied period
  double period_length = 0.0;
};

class Recorder final : public HorizonQpObserver {
 public:
  int interval = 0;
  std::vector<RecordedQp> qps;
  void solved(const HorizonQp& h, std::span<const SupportSample> samples, int period,
              std::span<const int> warm_rows) override {
    RecordedQp r;
    r.interval = interval;
    r.period = period;
    r.qp.H = h.hessian();
    r.qp.g = h.gradient();
    r.qp.A_eq.resize(0, r.qp.g.size());
    r.qp.b_eq.resize(0);
    r.qp.A_in = h.rows();
    r.qp.b_in = h.bounds();
    r.solution = h.solver().solution();
    r.multipliers = h.solver().inequality_multipliers();
    r.status = h.solver().status();
    r.iterations = h.solver().iterations();
    r.warm_rows.assign(warm_rows.begin(), warm_rows.end());
    for (int k = 0; k < h.steps(); ++k) {
      r.sample_depth.push_back(samples[static_cast<std::size_t>(k)].polygon.depth(h.predicted_zmp(k)));
      r.sample_time.push_back(samples[static_cast<std::size_t>(k)].time);
    }
    r.first_zmp = h.predicted_zmp(0);
    r.first_polygon = samples.front().polygon;
    r.period_length = h.prediction().period;
    qps.push_back(std::move(r));
  }
};

struct RecordedPlan {
  std::vector<IntervalPlan> plans;
  std::vector<RecordedQp> qps;
};

inline RecordedPlan plan_recorded(const MpcOptions& options, const PlannerState& start,
                                  std::span<const StepCommand> commands) {
  const MpcPlanner planner(robot_planner_settings(), options);
  auto workspace = planner.make_workspace();
  Recorder recorder;
  static_cast<MpcWorkspace&>(*workspace).observer = &recorder;
  RecordedPlan out;
  out.plans.resize(commands.size());
  PlannerState state = start;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    recorder.interval = static_cast<int>(k);
    planner.plan({state, commands.subspan(k)}, *workspace, out.plans[k]);
    state = out.plans[k].end_state();
  }
  out.qps = std::move(recorder.qps);
  return out;
}

}  // namespace pedilab::test
