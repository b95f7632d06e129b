// The control tick as the drive measures it: the nearest-rank statistics; the timed section
// leaves out the robot's own step (a driver whose step busy-waits 2 ms); planning ahead in a
// second thread gives the same plans as planning at the boundary when the prediction is exact (a
// driver that tracks the plan perfectly), counts a plan not ready at its boundary, and (like the
// boundary tick) allocates nothing in a second drive, for every planner declaring itself
// allocation-free.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numeric>

#include <Eigen/Core>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/tick_statistics.hpp"
#include "core/planning/plan_sequence.hpp"
#include "tests/drive/allocation_check.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

TEST(TickStatistics, NearestRankQuantilesAndDeadlineMisses) {
  std::vector<double> t(1000);
  std::iota(t.begin(), t.end(), 1.0);  // 1 ... 1000, shuffled below
  std::swap(t[0], t[999]);
  const TickStatistics s = tick_statistics(t, 990.0);
  EXPECT_EQ(s.count, 1000u);
  EXPECT_EQ(s.p50, 500.0);
  EXPECT_EQ(s.p99, 990.0);
  EXPECT_EQ(s.p999, 999.0);
  EXPECT_EQ(s.max, 1000.0);
  EXPECT_EQ(s.mean, 500.5);
  EXPECT_EQ(s.over_deadline, 10u);
  EXPECT_EQ(tick_statistics({}, 1.0).count, 0u);
}

// A robot whose own step takes `delay` of wall time (busy-waiting: a slow simulator or bus).
class SlowDriver final : public RobotDriver {
 public:
  SlowDriver(RobotDriver& inner, std::chrono::microseconds delay) : inner_(inner), delay_(delay) {}
  const RobotModel& model() const override { return inner_.model(); }
  double control_period() const override { return inner_.control_period(); }
  double ground_height() const override { return inner_.ground_height(); }
  double contact_threshold() const override { return inner_.contact_threshold(); }
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q) override { inner_.reset(q); }
  void command(const Eigen::Ref<const Eigen::VectorXd>& p, const Eigen::Ref<const Eigen::VectorXd>& v) override {
    inner_.command(p, v);
  }
  void set_external_force(const Eigen::Vector3d& f) override { inner_.set_external_force(f); }
  void step() override {
    const auto until = std::chrono::steady_clock::now() + delay_;
    while (std::chrono::steady_clock::now() < until) {
    }
    inner_.step();
  }
  const RobotMeasurement& measurement() const override { return inner_.measurement(); }

 private:
  RobotDriver& inner_;
  std::chrono::microseconds delay_;
};

TEST(Tick, TheTimedSectionLeavesOutTheRobotsStep) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  MujocoRobot robot(model);
  SlowDriver slow(robot, std::chrono::microseconds(2000));
  Drive drive(model, slow);
  DriveSettings settings;
  settings.settle_time = 0.05;
  settings.hold_time = 0.0;
  const DriveResult& r = drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps,
                                      settings);
  ASSERT_EQ(r.end, DriveEnd::Completed);
  // One tick per control period of the motion, each far below the 2 ms step it alternates with.
  std::size_t motion_steps = 0;
  for (const IntervalRecord& i : r.intervals) motion_steps += static_cast<std::size_t>(std::lround(i.T / r.control_period));
  ASSERT_EQ(r.tick_seconds.size(), motion_steps);
  EXPECT_GT(r.timing.simulation, 0.002 * static_cast<double>(motion_steps));
  const TickStatistics s = tick_statistics(r.tick_seconds, r.control_period);
  EXPECT_LT(s.p50, 0.0005) << "the median tick holds the 2 ms step";
  EXPECT_LT(s.p99, 0.002);
  EXPECT_GT(s.p50, 0.0);
  EXPECT_EQ(r.plan_ahead_late, 0);
}

// A robot that tracks the plan perfectly: its measured COM and soles are the plan's (`plans`,
// one control period after another from the motion's start), at each interval's end exactly the
// plan's end state. Nothing is simulated.
class PlanFollowingDriver final : public RobotDriver {
 public:
  PlanFollowingDriver(const RobotModel& model, std::span<const IntervalPlan> plans, int settle_steps)
      : model_(model), plans_(plans), settle_steps_(settle_steps) {
    const auto n = static_cast<Eigen::Index>(model.joints().size());
    m_.joint_positions.setZero(n);
    m_.joint_velocities.setZero(n);
    m_.joint_torques.setZero(n);
  }
  const RobotModel& model() const override { return model_; }
  double control_period() const override { return 0.001; }
  double ground_height() const override { return 0.0; }
  double contact_threshold() const override { return 1.0; }
  void reset(const Eigen::Ref<const Eigen::VectorXd>&) override {
    steps_ = 0;
    measure();
  }
  void command(const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&) override {}
  void set_external_force(const Eigen::Vector3d&) override {}
  void step() override {
    ++steps_;
    measure();
  }
  const RobotMeasurement& measurement() const override { return m_; }

 private:
  void measure() {
    m_.time = steps_ * control_period();
    const int motion_step = steps_ - settle_steps_;
    PlannerState state = plans_.front().start;
    int end = 0;
    for (const IntervalPlan& p : plans_) {
      const int begin = end;
      end += static_cast<int>(std::lround(p.T / control_period()));
      if (motion_step <= begin) break;
      if (motion_step >= end) {
        state = p.end_state();
        continue;
      }
      const PlanSample s = p.sample((motion_step - begin) * control_period());
      state.com = {s.com, s.com_velocity};
      state.feet = s.feet;
      break;
    }
    m_.com = state.com;
    m_.left.sole_centre = state.feet.left;
    m_.right.sole_centre = state.feet.right;
  }

  const RobotModel& model_;
  std::span<const IntervalPlan> plans_;
  int settle_steps_;
  int steps_ = 0;
  RobotMeasurement m_;
};

void expect_same_plans(std::span<const IntervalPlan> a, std::span<const IntervalPlan> b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE(what + ", interval " + std::to_string(k));
    EXPECT_LT((a[k].start.com.position - b[k].start.com.position).norm(), 1e-12);
    EXPECT_LT((a[k].start.com.velocity - b[k].start.com.velocity).norm(), 1e-12);
    for (double t : {0.0, 0.3 * a[k].T, 0.7 * a[k].T, a[k].T}) {
      const PlanSample x = a[k].sample(t), y = b[k].sample(t);
      EXPECT_LT((x.com - y.com).norm(), 1e-12) << "t = " << t;
      EXPECT_LT((x.zmp - y.zmp).norm(), 1e-12) << "t = " << t;
    }
  }
}

TEST(PlanAhead, GivesTheBoundaryPlansWhenThePredictionIsExact) {
  const auto model = test::shipped_robot();
  for (const char* planner : {"bcr", "dcm"}) {
    test::PlannedScenario walk = test::planned("walk-forward", planner);
    DriveSettings settings;
    settings.hold_time = 0.0;
    PlanFollowingDriver robot(*model, walk.run.plans, static_cast<int>(std::lround(settings.settle_time / 0.001)));
    Drive drive(model, robot);
    const auto online = [&] {
      const DriveResult& r =
          drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
      EXPECT_EQ(r.end, DriveEnd::Completed) << r.failure;
      return std::vector<IntervalPlan>(r.plans.begin(), r.plans.end());
    };
    const std::vector<IntervalPlan> at_boundary = online();
    expect_same_plans(at_boundary, walk.run.plans, std::string(planner) + ": boundary against played back");
    settings.plan_ahead = PlanAheadSettings{0.05};
    const std::vector<IntervalPlan> ahead = online();
    expect_same_plans(ahead, at_boundary, std::string(planner) + ": ahead against boundary");
    for (std::size_t k = 1; k < drive.result().intervals.size(); ++k) EXPECT_TRUE(drive.result().intervals[k].planned_ahead);
  }
}

TEST(PlanAhead, APlanNotReadyAtItsBoundaryIsWaitedForAndCounted) {
  // nlp-ipopt takes milliseconds an interval: one control period of lead cannot hide it.
  PEDILAB_SKIP_UNLESS_PLANNER_BUILT("nlp-ipopt");
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward", "nlp-ipopt");
  SimulatedDrive sim(model);
  DriveSettings settings;
  settings.plan_ahead = PlanAheadSettings{0.001};
  const DriveResult& r = sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps,
                                          settings);
  ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
  EXPECT_GE(r.plan_ahead_late, 1);
  const TickStatistics s = tick_statistics(r.tick_seconds, r.control_period);
  EXPECT_GE(s.over_deadline, static_cast<std::size_t>(r.plan_ahead_late) / 2) << "a late plan is a long tick";
  // Whether a longer lead hides the plan depends on the machine's load (the loop is not paced to
  // wall time): that is the benchmark's to measure, not a test's.
}

TEST(PlanAhead, RefusesANonPositiveLead) {
  DriveSettings settings;
  settings.plan_ahead = PlanAheadSettings{0.0};
  EXPECT_THROW(check_drive_settings(settings), std::invalid_argument);
}

// Every allocation-free planner (its registry traits): a second online drive, planning at the
// boundary and ahead, allocates nothing, the second thread's planning included.
TEST(TickAllocation, ASecondOnlineDriveOfEveryAllocationFreePlannerAllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  const auto model = test::shipped_robot();
  SimulatedDrive sim(model);
  int planners = 0;
  for (const auto& name : default_registries().planners.names()) {
    if (!default_registries().planners.at(name).traits.allocation_free_when_warm) continue;
    ++planners;
    test::PlannedScenario walk = test::planned("walk-forward", name);
    for (const bool ahead : {false, true}) {
      SCOPED_TRACE(name + (ahead ? " planning ahead" : " at the boundary"));
      DriveSettings settings;
      if (ahead) settings.plan_ahead = PlanAheadSettings{0.05};
      test::expect_second_online_drive_allocates_nothing(sim, walk, settings);
    }
  }
  EXPECT_GE(planners, 1);
}

}  // namespace
}  // namespace pedilab
