#include "experiments/run/study/study_optimiser.hpp"

#include <algorithm>
#include <cmath>

#include <nlopt.hpp>

#include "experiments/run/study/study_objective.hpp"

namespace pedilab {

namespace {

// A failed point (the plan could not be made) is worse than any feasible one.
constexpr double kFailedObjective = 1e6;

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time limit";
    default: return "failed";
  }
}

}  // namespace

OptimiserOutcome run_study_optimiser(const ExperimentSpec& spec, const EvaluationContext& context,
                                     Journal& journal, std::vector<ExperimentPoint>& points) {
  const StudySpec& study = *spec.study;
  const std::vector<std::string> header = context.header();
  PointEvaluator evaluator(context);
  OptimiserOutcome outcome;
  auto objective = [&](const std::vector<double>& u) {
    const RelaxationWeights q{std::exp(u[0]), std::exp(u[1]), std::exp(u[2]), std::exp(u[3])};
    ExperimentPoint p = study_point(spec, q, static_cast<int>(points.size()), "study-opt");
    const auto known = journal.done().find(p.key);
    std::vector<std::string> cells;
    if (known != journal.done().end()) {
      cells = known->second;
      p.index = static_cast<int>(std::strtol(cells[0].c_str(), nullptr, 10));
    } else {
      cells = evaluator.evaluate(p);
      journal.append(p.key, cells);
    }
    points.push_back(p);
    ++outcome.evaluations;
    return study_objective(study, header, cells).value_or(kFailedObjective);
  };
  const nlopt::algorithm algorithm = study.method == StudyMethod::Bobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX;
  nlopt::opt opt(algorithm, 4);
  std::vector<double> lower(4), upper(4), x(4);
  const double paper[4] = {10.0, 0.1, 1.0, 20.0};
  for (std::size_t i = 0; i < 4; ++i) {
    lower[i] = std::log(study.bounds[i].first);
    upper[i] = std::log(study.bounds[i].second);
    x[i] = std::clamp(std::log(paper[i]), lower[i], upper[i]);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_maxeval(study.evaluations);
  opt.set_xtol_rel(1e-4);
  opt.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* data) {
        return (*static_cast<decltype(objective)*>(data))(u);
      },
      &objective);
  double best = 0.0;
  try {
    outcome.status = status_name(opt.optimize(x, best));
  } catch (const nlopt::roundoff_limited&) {
    outcome.status = "roundoff limited";
  }
  return outcome;
}

}  // namespace pedilab
