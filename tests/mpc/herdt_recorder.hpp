#pragma once
// Every horizon QP the mpc-herdt planner solves in a plan, copied out through its observer hook
// (HerdtQpObserver), for the tests.

#include <span>
#include <vector>

#include "baselines/mpc/herdt_planner.hpp"
#include "tests/mpc/random_qp.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab::test {

struct RecordedHerdtQp {
  int interval = 0;
  int period = 0;
  test::Qp qp;
  Eigen::VectorXd solution, multipliers;
  SolveStatus status = SolveStatus::Solved;
  std::vector<double> sample_depth;    // of the predicted ZMP in each sample's region (a sliding
                                       // sole around the solution's feet centre)
  std::vector<double> guard_depth;     // of the predicted ZMP in each sample's entry guard (inf: none)
  std::vector<double> landing_depth;   // of each footstep variable in its kinematic polygon
  std::vector<Eigen::Vector2d> footsteps;  // the variables' positions
  std::vector<int> footstep_commands;      // the command (index in the interval's queue) of each
  Eigen::Vector2d first_zmp = Eigen::Vector2d::Zero();
  int active_kinematic_rows = 0;
};

class HerdtRecorder final : public HerdtQpObserver {
 public:
  explicit HerdtRecorder(const HerdtPlanner& planner) : planner_(planner) {}
  int interval = 0;
  std::vector<RecordedHerdtQp> qps;
  void solved(const HerdtQp& h, std::span<const FootstepSample> window, std::span<const Landing> landings, int period,
              std::span<const int>) override {
    RecordedHerdtQp r;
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
    for (int k = 0; k < h.steps(); ++k) {
      const FootstepSample& s = window[static_cast<std::size_t>(k)];
      const Eigen::Vector2d zmp = h.predicted_zmp(k);
      r.sample_depth.push_back(s.polygon.depth(s.fixed_region ? zmp : Eigen::Vector2d(zmp - h.feet_centre(k))));
      r.guard_depth.push_back(s.entry_guard.depth(zmp));
    }
    for (int v = 0; v < h.footsteps(); ++v) {
      const Landing& l = landings[static_cast<std::size_t>(h.landing_of(v))];
      const int support = h.variable_of(l.support.landing);
      const Eigen::Vector2d at = support >= 0 ? h.footstep(support) : l.support.fixed;
      r.landing_depth.push_back(planner_.landing_region(l.foot, at)->signed_distance(h.footstep(v)));
      r.footsteps.push_back(h.footstep(v));
      r.footstep_commands.push_back(static_cast<int>(l.command));
    }
    for (const int row : h.solver().active_inequalities()) r.active_kinematic_rows += h.row_variable(row) >= 0;
    r.first_zmp = h.predicted_zmp(0);
    qps.push_back(std::move(r));
  }

 private:
  const HerdtPlanner& planner_;
};

struct RecordedHerdtPlan {
  std::vector<IntervalPlan> plans;
  std::vector<RecordedHerdtQp> qps;
};

inline RecordedHerdtPlan plan_herdt_recorded(const HerdtOptions& options, const PlannerState& start,
                                             std::span<const StepCommand> commands,
                                             const VelocityReference* velocity = nullptr) {
  const HerdtPlanner planner(robot_planner_settings(), options);
  auto workspace = planner.make_workspace();
  HerdtRecorder recorder(planner);
  static_cast<HerdtWorkspace&>(*workspace).observer = &recorder;
  RecordedHerdtPlan out;
  out.plans.resize(commands.size());
  PlannerState state = start;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    recorder.interval = static_cast<int>(k);
    planner.plan({state, commands.subspan(k), velocity}, *workspace, out.plans[k]);
    state = out.plans[k].end_state();
  }
  out.qps = std::move(recorder.qps);
  return out;
}

}  // namespace pedilab::test
