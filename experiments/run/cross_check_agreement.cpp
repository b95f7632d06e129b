#include "experiments/run/cross_check_agreement.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/lipm/relaxed_problem.hpp"
#include "core/planning/registry.hpp"

namespace pedilab {

namespace {

double difference(double other, double bcr) {
  const double d = std::abs(other - bcr);
  return std::abs(bcr) > 1.0 ? d / std::abs(bcr) : d;
}

// The relaxed cost of the boundary values a plan reached, under the problem it posed.
double relaxed_cost_of(const AxisPlan& axis) {
  RelaxedProblem problem;
  pose_relaxed_problem(axis.problem, problem);
  const BoundaryValues& b = axis.planned;
  return relaxed_cost(problem, Eigen::Vector4d(b.zmp_start, b.zmp_end, b.com_end, b.velocity_end / problem.omega));
}

std::string scientific(double v) { return std::isfinite(v) ? fmt::format("{:.2e}", v) : std::string("n/a"); }

}  // namespace

void accumulate_agreement(const PlanRun& bcr, const PlanRun& other, BoundaryAgreement& into) {
  into.same_intervals = into.same_intervals && bcr.plans.size() == other.plans.size();
  const std::size_t n = std::min(bcr.plans.size(), other.plans.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& want = bcr.plans[k].axes[a];
      const AxisPlan& got = other.plans[k].axes[a];
      const std::array<double, 4> d{difference(got.planned.zmp_start, want.planned.zmp_start),
                                    difference(got.planned.zmp_end, want.planned.zmp_end),
                                    difference(got.planned.com_end, want.planned.com_end),
                                    difference(got.planned.velocity_end, want.planned.velocity_end)};
      for (std::size_t i = 0; i < 4; ++i) into.max_difference[i] = std::max(into.max_difference[i], d[i]);
      into.cost_bcr += relaxed_cost_of(want);
      into.cost_other += relaxed_cost_of(got);
    }
  }
  into.intervals += n;
}

Document cross_check_agreement(const FigureContext& context) {
  Document doc;
  const Registries& registries = *context.evaluation->registries;
  const auto bcr_planner = registries.planners.create("bcr", context.settings);
  auto bcr_workspace = bcr_planner->make_workspace();
  std::vector<PlanRun> bcr_runs;
  for (const Scenario& s : context.spec->scenarios) bcr_runs.push_back(run_plan("bcr", *bcr_planner, *bcr_workspace, s));

  std::vector<std::vector<std::string>> rows;
  for (const PlannerVariant& v : context.spec->planners) {
    const PlannerTraits& traits = registries.planners.at(v.planner).traits;
    if (traits.family != kCrossCheckFamily) continue;
    BoundaryAgreement agreement;
    for (std::size_t i = 0; i < context.spec->scenarios.size(); ++i) {
      accumulate_agreement(bcr_runs[i], plan_case(context, v.name, context.spec->scenarios[i]), agreement);
    }
    const double worst = *std::max_element(agreement.max_difference.begin(), agreement.max_difference.end());
    const std::string within = !agreement.same_intervals ? "no (interval count differs)"
                               : traits.agreement_with_bcr ? (worst <= *traits.agreement_with_bcr ? "yes" : "no")
                                                           : "-";
    rows.push_back({v.name, scientific(agreement.max_difference[0]), scientific(agreement.max_difference[1]),
                    scientific(agreement.max_difference[2]), scientific(agreement.max_difference[3]),
                    agreement.cost_bcr > 0.0 ? fmt::format("{:+.2e}", agreement.cost_other / agreement.cost_bcr - 1.0) : "n/a",
                    traits.agreement_with_bcr ? scientific(*traits.agreement_with_bcr) : "-", within});
  }
  if (rows.empty()) return doc;
  std::vector<std::string> scenario_names;
  for (const Scenario& s : context.spec->scenarios) scenario_names.push_back(s.name);
  doc.paragraph(fmt::format(
      "Each cross-check solver poses bcr's relaxed problem (eq. (16)) and solves it with a generic solver, so it must "
      "reach bcr's boundary values. Both plan every scenario of the experiment at its defaults ({}); the largest "
      "difference over every interval and both axes, absolute below 1 m or 1 m/s and relative above (as the declared "
      "tolerance), and how far the ratio of the summed relaxed costs is from 1 (0: the same optimum). They are left out of the headline "
      "table, where they would repeat bcr's row with their own plan times (those are in the full tables).",
      fmt::join(scenario_names, ", ")));
  doc.table({"solver", "max |xZ0 - bcr| [m]", "max |xZT - bcr| [m]", "max |xGT - bcr| [m]", "max |vT - bcr| [m/s]",
             "cost / bcr's cost - 1", "declared tolerance", "within it"},
            rows);
  return doc;
}

}  // namespace pedilab
