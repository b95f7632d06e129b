#include "experiments/run/points.hpp"

#include <numeric>
#include <tuple>

#include <fmt/format.h>

#include "experiments/run/replan_every.hpp"
#include "experiments/run/study/study_points.hpp"

namespace pedilab {

namespace {

IntervalOverrides merged(IntervalOverrides a, const IntervalOverrides& b) {
  if (b.T) a.T = b.T;
  if (b.beta) a.beta = b.beta;
  if (b.lift) a.lift = b.lift;
  if (b.com_height) a.com_height = b.com_height;
  if (b.alpha) a.alpha = b.alpha;
  for (std::size_t i = 0; i < 2; ++i) {
    if (b.weights[i]) a.weights[i] = b.weights[i];
  }
  return a;
}

}  // namespace

std::string ExperimentPoint::planner_instance() const {
  std::string out = planner;
  for (const auto& [option, value] : options.entries()) out += fmt::format(" {}={}", option, value);
  return out;
}

std::string point_key(const ExperimentPoint& p, const std::string& scenario) {
  if (p.stabiliser.empty()) return fmt::format("{}|{}|{}", p.planner, scenario, p.label);
  std::string driving = p.stabiliser;
  if (!p.stepping.empty() && p.stepping != "none") driving += "|stepping=" + p.stepping;
  if (p.replan_every) driving += "|replan=" + replan_every_label(p.replan_every);
  return fmt::format("{}|{}|{}|{}", p.planner, driving, scenario, p.label);
}

std::string first_stabiliser(const ExperimentSpec& spec) { return spec.drives() ? spec.stabilisers.front().name : ""; }

std::string first_stepping(const ExperimentSpec& spec) { return spec.drives() ? spec.stepping.front().name : ""; }

std::vector<ExperimentPoint> expand_points(const ExperimentSpec& spec) {
  // The driving factors: each stabiliser x each stepping layer x each replan rate.
  std::vector<std::tuple<std::string, std::string, std::optional<double>>> driving;
  if (spec.drives()) {
    for (const StabiliserVariant& v : spec.stabilisers) {
      for (const SteppingVariant& w : spec.stepping) {
        for (const std::optional<double>& rate : spec.replan_every) driving.emplace_back(v.name, w.name, rate);
      }
    }
  } else {
    driving.emplace_back();  // not driven
  }
  std::vector<ExperimentPoint> points;
  for (const PlannerVariant& variant : spec.planners) {
    // The axes that vary this variant's points, in file order.
    std::vector<const VariationAxis*> axes;
    for (const VariationAxis& axis : spec.variations) {
      if (axis.applies_to(variant.name)) axes.push_back(&axis);
    }
    const std::size_t combinations = std::accumulate(axes.begin(), axes.end(), std::size_t{1},
                                                     [](std::size_t n, const VariationAxis* a) { return n * a->size(); });
    for (const auto& [stabiliser, stepping, replan_every] : driving) {
      for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
        for (std::size_t c = 0; c < combinations; ++c) {
          ExperimentPoint p;
          p.index = static_cast<int>(points.size());
          p.planner = variant.name;
          p.registered = variant.planner;
          p.options = variant.options;
          p.stabiliser = stabiliser;
          p.stepping = stepping;
          p.replan_every = replan_every;
          p.scenario = static_cast<int>(s);
          // Mixed-radix digits of c, the last axis fastest.
          std::size_t rest = c;
          std::string label;
          for (std::size_t a = axes.size(); a-- > 0;) {
            const VariationAxis& axis = *axes[a];
            const std::size_t digit = rest % axis.size();
            rest /= axis.size();
            if (axis.variant.empty()) {
              p.variation = merged(p.variation, axis.values[digit]);
            } else {
              for (const auto& [key, value] : axis.options[digit].entries()) p.options.set(key, value);
            }
            label = axis.labels[digit] + (label.empty() ? "" : " " + label);
          }
          p.label = label.empty() ? "base" : label;
          p.key = point_key(p, spec.scenarios[s].name);
          points.push_back(p);
        }
      }
    }
  }
  if (spec.study) {
    for (ExperimentPoint& p : initial_study_points(spec, static_cast<int>(points.size()))) points.push_back(std::move(p));
  }
  return points;
}

}  // namespace pedilab
