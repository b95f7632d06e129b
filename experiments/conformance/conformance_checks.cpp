#include "experiments/conformance/conformance_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "core/planning/trajectory_sampling.hpp"
#include "experiments/conformance/lipm_integration.hpp"

namespace pedilab {

namespace {

const char* axis_name(std::size_t a) { return a == 0 ? "x" : "y"; }

// Adds a failure unless |actual - expected| <= tolerance (a NaN fails).
void expect_near(CheckFailures& failures, double actual, double expected, double tolerance, const std::string& what) {
  if (!(std::abs(actual - expected) <= tolerance)) {
    failures.push_back(fmt::format("{}: {:.17g}, expected {:.17g} (tolerance {:g})", what, actual, expected, tolerance));
  }
}

}  // namespace

CheckFailures check_finite_and_solved(const PlanRun& run, const SoleGeometry& sole) {
  CheckFailures failures;
  std::vector<TimedSample> samples;
  sample_plans(run.plans, 0.002, sole, samples);
  for (const TimedSample& s : samples) {
    if (!(s.plan.com.allFinite() && s.plan.com_velocity.allFinite() && s.plan.zmp.allFinite() &&
          s.plan.feet.left.allFinite() && s.plan.feet.right.allFinite())) {
      failures.push_back(fmt::format("not finite at t = {}", s.t));
      break;
    }
  }
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const PlanDiagnostics& d = run.plans[k].diagnostics;
    if (d.status != SolveStatus::Solved) {
      failures.push_back(fmt::format("interval {}: {}", k, describe_outcome(d)));
    }
  }
  return failures;
}

CheckFailures check_initial_states(const Scenario& scenario, const PlanRun& run) {
  CheckFailures failures;
  PlannerState expected = scenario.initial;
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisSample s = plan.axes[a].trajectory.evaluate(0.0);
      const std::string where = fmt::format("interval {} axis {}", k, axis_name(a));
      const auto i = static_cast<Eigen::Index>(a);
      expect_near(failures, s.position, expected.com.position(i), 1e-12, where + " position at t = 0");
      expect_near(failures, s.velocity, expected.com.velocity(i), 1e-11, where + " velocity at t = 0");
    }
    expected = plan.end_state();
  }
  return failures;
}

CheckFailures check_lipm_solution(const PlanRun& run) {
  CheckFailures failures;
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisTrajectory& trajectory = plan.axes[a].trajectory;
      const auto i = static_cast<Eigen::Index>(a);
      const Integrated reached = integrate_lipm(trajectory, plan.start.com.position(i), plan.start.com.velocity(i));
      const AxisSample end = trajectory.evaluate(plan.T);
      const BoundaryValues& planned = plan.axes[a].planned;
      const std::string where = fmt::format("interval {} axis {}", k, axis_name(a));
      expect_near(failures, reached.position, end.position, 1e-7, where + " integrated position at T");
      expect_near(failures, reached.velocity, end.velocity, 1e-7, where + " integrated velocity at T");
      expect_near(failures, planned.com_end, end.position, 1e-12, where + " planned xGT");
      expect_near(failures, planned.velocity_end, end.velocity, 1e-12, where + " planned vT");
      expect_near(failures, planned.zmp_start, trajectory.zmp(0.0), 1e-12, where + " planned xZ0");
    }
  }
  return failures;
}

CheckFailures check_deterministic(const Planner& planner, PlannerWorkspace& used_workspace, const Scenario& scenario,
                                  const PlanRun& run) {
  // The experiment runner reuses workspaces across points: the same request must give the same
  // plan whatever the workspace planned before.
  CheckFailures failures;
  const PlanRun again = run_plan(run.planner, planner, used_workspace, scenario);
  if (again.plans.size() != run.plans.size()) {
    return {fmt::format("{} intervals planned again, {} before", again.plans.size(), run.plans.size())};
  }
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    for (std::size_t a = 0; a < 2; ++a) {
      for (double t : {0.0, 0.3 * run.plans[k].T, run.plans[k].T}) {
        const AxisSample x = run.plans[k].axes[a].trajectory.evaluate(t);
        const AxisSample y = again.plans[k].axes[a].trajectory.evaluate(t);
        if (x.position != y.position || x.velocity != y.velocity || x.zmp != y.zmp) {
          failures.push_back(fmt::format("interval {} axis {} at t = {}: (x, v, zmp) = ({:.17g}, {:.17g}, {:.17g}) "
                                         "then ({:.17g}, {:.17g}, {:.17g})",
                                         k, axis_name(a), t, x.position, x.velocity, x.zmp, y.position, y.velocity,
                                         y.zmp));
        }
      }
    }
    if (run.plans[k].lift_off_time != again.plans[k].lift_off_time) {
      failures.push_back(fmt::format("interval {}: lift-off at {:.17g}, then {:.17g}", k, run.plans[k].lift_off_time,
                                     again.plans[k].lift_off_time));
    }
  }
  return failures;
}

CheckFailures check_bad_commands_refused(const Planner& planner, const Scenario& scenario) {
  CheckFailures failures;
  auto workspace = planner.make_workspace();
  IntervalPlan out;
  std::vector<StepCommand> commands = scenario.steps;
  const auto expect_refused = [&](const PlannerState& state, const std::string& key, const std::string& what) {
    std::string refused = "(accepted)";
    try {
      planner.plan({state, commands}, *workspace, out);
    } catch (const InvalidCommand& e) {
      refused = e.key();
    }
    if (refused != key) failures.push_back(fmt::format("{}: refused as '{}', expected '{}'", what, refused, key));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  commands[0].T = -0.5;
  expect_refused(scenario.initial, "T", "T = -0.5");
  commands[0] = scenario.steps[0];
  commands[0].beta = nan;
  expect_refused(scenario.initial, "beta", "beta = nan");
  commands[0] = scenario.steps[0];
  commands[0].weights[1].q2 = 0.0;
  expect_refused(scenario.initial, "weights.y", "weights.y.q2 = 0");
  commands[0] = scenario.steps[0];
  PlannerState nan_state = scenario.initial;
  nan_state.com.velocity.x() = nan;
  expect_refused(nan_state, "com", "a COM velocity of nan");
  PlannerState underground = scenario.initial;
  underground.com.position.z() = -0.1;
  expect_refused(underground, "com", "a COM below the ground");
  commands.clear();
  expect_refused(scenario.initial, "steps", "no command");
  return failures;
}

// Longer than 60 lines: one check per landing property, each a few lines, read in the order the
// contract states them.
CheckFailures check_landings(const PlannerTraits& traits, const Planner& planner, const PlanRun& run) {
  // Everything downstream (whole-body targets, the drive, the metrics) reads the plan's feet: they
  // must be the command's, or where a planner that chooses them may put them.
  CheckFailures failures;
  bool region_without_trait = false;  // reported once, not per interval
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    const StepCommand& c = plan.command;
    if (c.foot == StepFoot::Stay) {
      if (plan.feet_end.left != plan.start.feet.left || plan.feet_end.right != plan.start.feet.right ||
          plan.feet_end.left_yaw != plan.start.feet.left_yaw || plan.feet_end.right_yaw != plan.start.feet.right_yaw) {
        failures.push_back(fmt::format("interval {}: a stay interval moves or turns a foot", k));
      }
      continue;
    }
    const Eigen::Vector3d& landing = plan.feet_end.of(c.foot);
    const Eigen::Vector2d support = plan.start.feet.of(other_foot(c.foot)).head<2>();
    if (plan.feet_end.of(other_foot(c.foot)) != plan.start.feet.of(other_foot(c.foot)) ||
        plan.feet_end.yaw_of(other_foot(c.foot)) != plan.start.feet.yaw_of(other_foot(c.foot))) {
      failures.push_back(fmt::format("interval {}: the support foot moves or turns", k));
    }
    // Every planner lands the foot at the commanded heading, and the swing turns it there.
    if (plan.feet_end.yaw_of(c.foot) != c.yaw || plan.swing.target_yaw != c.yaw ||
        plan.swing.start_yaw != plan.start.feet.yaw_of(c.foot)) {
      failures.push_back(fmt::format("interval {}: the foot lands at yaw {:.6g} rad (swing {:.6g} -> {:.6g}), commanded {:.6g}",
                                     k, plan.feet_end.yaw_of(c.foot), plan.swing.start_yaw, plan.swing.target_yaw, c.yaw));
    }
    if (plan.swing.target != landing) {
      failures.push_back(fmt::format("interval {}: the swing ends at ({:.6g}, {:.6g}), the plan's feet at ({:.6g}, "
                                     "{:.6g})",
                                     k, plan.swing.target.x(), plan.swing.target.y(), landing.x(), landing.y()));
    }
    const std::optional<SupportRegion> region = planner.landing_region(c.foot, support);
    if (!traits.chooses_footsteps) {
      if (landing != c.target) {
        failures.push_back(fmt::format("interval {}: lands at ({:.17g}, {:.17g}), commanded ({:.17g}, {:.17g})", k,
                                       landing.x(), landing.y(), c.target.x(), c.target.y()));
      }
      if (region && !region_without_trait) {
        failures.push_back(fmt::format("interval {}: the planner gives a landing region, but the traits do not declare "
                                       "chooses_footsteps",
                                       k));
        region_without_trait = true;
      }
      continue;
    }
    if (!region) {
      failures.push_back(
          fmt::format("interval {}: the traits declare chooses_footsteps, the planner gives no landing region", k));
      continue;
    }
    const double depth = region->signed_distance(landing.head<2>());
    if (!(depth >= -1e-9)) {
      failures.push_back(fmt::format("interval {}: lands at ({:.6g}, {:.6g}), {:.3g} m outside its landing region", k,
                                     landing.x(), landing.y(), -depth));
    }
    if (landing.z() != c.target.z()) {
      failures.push_back(fmt::format("interval {}: lands at height {}, commanded {}", k, landing.z(), c.target.z()));
    }
  }
  return failures;
}

CheckFailures check_zmp_in_support(const ZmpConstraintTrait& trait, const PlanRun& run, const SoleGeometry& sole) {
  // Every 0.1 ms, far finer than any formulation's constraint samples (33 per interval for the
  // spline planners, 2 ms apart at the shortest), so a crossing between them shows.
  CheckFailures failures;
  constexpr double kDense = 1e-4;
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    const auto steps = static_cast<int>(std::ceil(plan.T / kDense));
    double least = std::numeric_limits<double>::infinity(), least_t = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double t = plan.T * i / steps;
      const double m = plan.support_region(t, sole).signed_distance(plan.sample(t).zmp);
      if (m < least) least = m, least_t = t;
    }
    if (!(least >= -trait.between_samples - 1e-9)) {
      failures.push_back(fmt::format("interval {}: ZMP margin {:.6g} m at t = {} (allowed down to {:g})", k, least,
                                     least_t, -trait.between_samples));
    }
    // The formulation's end constraint: the ZMP ends the interval `margin` inside its region.
    const double end = plan.support_region(plan.T, sole).signed_distance(plan.sample(plan.T).zmp);
    if (!(end >= trait.margin - trait.between_samples - 1e-9)) {
      failures.push_back(fmt::format("interval {}: ZMP margin {:.6g} m at T, declared {:g}", k, end, trait.margin));
    }
  }
  return failures;
}

CheckFailures check_settings_refused(const PlannerRegistry::Entry& entry, const PlannerSettings& good) {
  // The sole is the robot's: a planner configured without one refuses at construction, naming the
  // setting, instead of planning against a zero-size support region.
  CheckFailures failures;
  const auto refusal = [&](const PlannerSettings& settings) -> std::string {
    try {
      entry.create(settings);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const auto expect_refused = [&](const PlannerSettings& settings, const std::string& key) {
    const std::string why = refusal(settings);
    if (why.find(key) == std::string::npos) {
      failures.push_back(fmt::format("settings with a bad {}: '{}', expected a refusal naming it", key, why));
    }
  };
  expect_refused(PlannerSettings{}, "sole.length");
  PlannerSettings narrow = good;
  narrow.sole.width = -0.01;
  expect_refused(narrow, "sole.width");
  PlannerSettings no_gravity = good;
  no_gravity.gravity = std::numeric_limits<double>::quiet_NaN();
  expect_refused(no_gravity, "gravity");
  if (const std::string why = refusal(good); why != "(accepted)") {
    failures.push_back(fmt::format("the robot's settings refused: {}", why));
  }
  return failures;
}

CheckFailures check_turning_refused(const Planner& planner, PlannerWorkspace& workspace, const Scenario& scenario) {
  // The first turning step, planned from the initial state: a planner that does not turn must say so.
  const auto turning = std::find_if(scenario.steps.begin(), scenario.steps.end(),
                                    [](const StepCommand& c) { return c.foot != StepFoot::Stay && c.yaw != 0.0; });
  if (turning == scenario.steps.end()) return {};
  IntervalPlan out;
  try {
    planner.plan({scenario.initial, std::span<const StepCommand>(&*turning, scenario.steps.end() - turning)}, workspace, out);
  } catch (const InvalidCommand& e) {
    if (e.key() == "yaw_deg") return {};
    return {fmt::format("a turning step refused naming '{}', expected 'yaw_deg': {}", e.key(), e.what())};
  }
  return {"the traits say the planner does not turn, but it planned a turning step"};
}

bool turns(const Scenario& scenario) {
  return std::any_of(scenario.steps.begin(), scenario.steps.end(),
                     [](const StepCommand& c) { return c.foot != StepFoot::Stay && c.yaw != 0.0; });
}

ConformanceReport check_planner_conformance(const PlannerRegistry::Entry& entry, const PlannerSettings& settings,
                                            std::span<const std::filesystem::path> scenarios) {
  ConformanceReport report;
  report.planner = entry.name;
  report.checks = {"finite", "initial_state", "lipm", "deterministic", "bad_commands", "landing"};
  if (entry.traits.zmp_constraint) report.checks.push_back("zmp_support");
  if (!entry.traits.turns) report.checks.push_back("turning");
  report.checks.push_back("settings");
  const auto add = [&](const std::string& check, const std::string& scenario, const CheckFailures& failures) {
    for (const std::string& message : failures) report.failures.push_back({check, scenario, message});
  };
  add("settings", "", check_settings_refused(entry, settings));
  for (const std::filesystem::path& file : scenarios) {
    const Scenario scenario = load_scenario(file);
    report.scenarios.push_back(scenario.name);
    try {
      const std::unique_ptr<const Planner> planner = entry.create(settings);
      const std::unique_ptr<PlannerWorkspace> workspace = planner->make_workspace();
      if (!entry.traits.turns && turns(scenario)) {
        add("turning", scenario.name, check_turning_refused(*planner, *workspace, scenario));
        continue;
      }
      const PlanRun run = run_plan(entry.name, *planner, *workspace, scenario);
      add("finite", scenario.name, check_finite_and_solved(run, settings.sole));
      add("initial_state", scenario.name, check_initial_states(scenario, run));
      add("lipm", scenario.name, check_lipm_solution(run));
      add("deterministic", scenario.name, check_deterministic(*planner, *workspace, scenario, run));
      add("bad_commands", scenario.name, check_bad_commands_refused(*planner, scenario));
      add("landing", scenario.name, check_landings(entry.traits, *planner, run));
      if (entry.traits.zmp_constraint) {
        add("zmp_support", scenario.name, check_zmp_in_support(*entry.traits.zmp_constraint, run, settings.sole));
      }
    } catch (const std::exception& e) {  // a planner that cannot plan the scenario fails on it
      add("finite", scenario.name, {fmt::format("planning failed: {}", e.what())});
    }
  }
  return report;
}

}  // namespace pedilab
