#include "experiments/run/study/study_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "experiments/run/point_pool.hpp"
#include "experiments/run/study/sobol.hpp"
#include "experiments/run/study/study_points.hpp"

namespace pedilab {

namespace {

// Evaluates candidates on a scenario set through the pool, journaling every new row.
class CandidateEvaluator {
 public:
  CandidateEvaluator(const ExperimentSpec& spec, const EvaluationContext& context, Journal& journal, int threads,
                     std::vector<ExperimentPoint>& points)
      : spec_(spec), header_(context.header()), journal_(journal), pool_(context, threads), points_(points) {}

  StudyScore evaluate(const Candidate& candidate, const std::string& id, const std::vector<std::string>& scenarios,
                      StudyPhase phase) {
    return evaluate_all({{id, candidate}}, scenarios, phase).front();
  }

  // Several candidates at once (in parallel across candidates and scenarios).
  std::vector<StudyScore> evaluate_all(const std::vector<std::pair<std::string, Candidate>>& candidates,
                                       const std::vector<std::string>& scenarios, StudyPhase phase) {
    std::vector<ExperimentPoint> batch, pending;
    for (const auto& [id, candidate] : candidates) {
      for (ExperimentPoint& p : candidate_points(spec_, candidate, id, scenarios, phase,
                                                 static_cast<int>(points_.size() + batch.size()))) {
        batch.push_back(std::move(p));
      }
    }
    for (const ExperimentPoint& p : batch) {
      if (!journal_.done().count(p.key)) pending.push_back(p);
    }
    const auto rows = pool_.evaluate(pending);
    for (std::size_t i = 0; i < pending.size(); ++i) journal_.append(pending[i].key, rows[i]);
    std::vector<StudyScore> out;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      std::vector<StudyScore> per_scenario;
      for (std::size_t s = 0; s < scenarios.size(); ++s) {
        const ExperimentPoint& p = batch[c * scenarios.size() + s];
        per_scenario.push_back(score_row(*spec_.study, header_, journal_.done().at(p.key)));
      }
      out.push_back(mean_score(per_scenario));
    }
    points_.insert(points_.end(), batch.begin(), batch.end());
    return out;
  }

 private:
  const ExperimentSpec& spec_;
  std::vector<std::string> header_;
  Journal& journal_;
  PointPool pool_;
  std::vector<ExperimentPoint>& points_;
};

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "stop value reached";
    case nlopt::FTOL_REACHED: return "objective tolerance reached";
    case nlopt::XTOL_REACHED: return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time limit";
    default: return "failed";
  }
}

nlopt::algorithm algorithm_of(StudyMethod m) {
  switch (m) {
    case StudyMethod::Bobyqa: return nlopt::LN_BOBYQA;
    case StudyMethod::Sbplx: return nlopt::LN_SBPLX;
    case StudyMethod::Crs2: return nlopt::GN_CRS2_LM;
    case StudyMethod::Isres: return nlopt::GN_ISRES;
    case StudyMethod::DirectL: return nlopt::GN_DIRECT_L;
    case StudyMethod::Esch: return nlopt::GN_ESCH;
    case StudyMethod::Mlsl: return nlopt::G_MLSL_LDS;
    default: throw std::logic_error("not an optimiser");
  }
}

bool is_local(StudyMethod m) { return m == StudyMethod::Bobyqa || m == StudyMethod::Sbplx; }

// The optimiser over the unit cube of the study's variables, each evaluation a candidate on the
// training scenarios. Local methods restart (from the reference, then from Sobol points) while
// budget remains: one start per 100 evaluations.
std::string search(const StudySpec& study, CandidateEvaluator& evaluator, StudyRun& run) {
  const auto dims = static_cast<unsigned>(study.dimensions());
  int used = 0;
  auto objective = [&](const std::vector<double>& u) {
    if (used >= study.evaluations) throw nlopt::forced_stop();
    const Candidate c = candidate_at(study, u);
    const std::string id = fmt::format("e{}", ++used);
    const StudyScore score = evaluator.evaluate(c, id, study.train, StudyPhase::Search);
    run.candidates.emplace_back(id, c);
    run.train[id] = score;
    return score.objective;
  };
  using Objective = decltype(objective);
  const auto call = [](const std::vector<double>& u, std::vector<double>&, void* data) {
    return (*static_cast<Objective*>(data))(u);
  };
  nlopt::srand(study.seed);  // CRS2, ISRES, ESCH and MLSL draw from NLopt's generator
  const int starts = is_local(study.method) ? std::max(1, study.evaluations / 100) : 1;
  SobolSequence restarts(static_cast<int>(std::min<std::size_t>(dims, kMaxSobolDimensions)));
  restarts.next();
  std::string status = "no evaluation";
  for (int start = 0; start < starts && used < study.evaluations; ++start) {
    nlopt::opt opt(algorithm_of(study.method), dims);
    opt.set_lower_bounds(std::vector<double>(dims, 0.0));
    opt.set_upper_bounds(std::vector<double>(dims, 1.0));
    const int budget = start + 1 == starts ? study.evaluations - used : (study.evaluations - used) / (starts - start);
    opt.set_maxeval(budget);
    opt.set_xtol_rel(1e-4);
    if (study.method == StudyMethod::Mlsl) {
      nlopt::opt local(nlopt::LN_SBPLX, dims);
      local.set_xtol_rel(1e-3);
      local.set_maxeval(std::max(20, budget / 10));
      opt.set_local_optimizer(local);
    }
    opt.set_min_objective(call, &objective);
    std::vector<double> x(dims);
    if (start == 0) {
      x = unit_of(study, reference_candidate(study));
    } else {
      const auto& p = restarts.next();
      for (unsigned d = 0; d < dims; ++d) x[d] = d < p.size() ? p[d] : 0.5;
    }
    double best = 0.0;
    try {
      status = status_name(opt.optimize(x, best));
    } catch (const nlopt::forced_stop&) {
      status = "evaluation budget used";
    } catch (const nlopt::roundoff_limited&) {
      status = "roundoff limited";
    }
  }
  if (starts > 1) status += fmt::format(" ({} starts)", starts);
  return status;
}

// Non-dominated candidates in the two Pareto columns (both minimised), failures excluded; at most
// kMaxTestedFront of them, evenly spread along the front.
std::vector<std::string> pareto_front(const std::map<std::string, StudyScore>& scores,
                                      const std::vector<std::pair<std::string, Candidate>>& order) {
  std::vector<std::pair<std::string, std::array<double, 2>>> valid;
  for (const auto& [id, candidate] : order) {
    const StudyScore& s = scores.at(id);
    if (s.failures == 0 && std::isfinite(s.pareto[0]) && std::isfinite(s.pareto[1])) valid.emplace_back(id, s.pareto);
  }
  std::vector<std::pair<std::string, std::array<double, 2>>> front;
  for (const auto& entry : valid) {
    const std::array<double, 2>& p = entry.second;  // not a structured binding: clang 14 cannot capture those
    const bool dominated = std::any_of(valid.begin(), valid.end(), [&](const auto& o) {
      return o.second[0] <= p[0] && o.second[1] <= p[1] && (o.second[0] < p[0] || o.second[1] < p[1]);
    });
    const bool repeated = std::any_of(front.begin(), front.end(), [&](const auto& f) { return f.second == p; });
    if (!dominated && !repeated) front.emplace_back(entry.first, p);
  }
  std::sort(front.begin(), front.end(), [](const auto& a, const auto& b) { return a.second[0] < b.second[0]; });
  std::vector<std::string> out;
  const std::size_t n = std::min(front.size(), kMaxTestedFront);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = n == 1 ? 0 : i * (front.size() - 1) / (n - 1);
    out.push_back(front[at].first);
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, Candidate>> initial_candidates(const StudySpec& study) {
  std::vector<std::pair<std::string, Candidate>> out{{"paper", reference_candidate(study)}};
  const std::vector<Candidate> sampled = sampled_candidates(study);
  for (std::size_t i = 0; i < sampled.size(); ++i) out.emplace_back(fmt::format("s{}", i + 1), sampled[i]);
  return out;
}

StudyRun run_study(const ExperimentSpec& spec, const EvaluationContext& context, Journal& journal, int threads,
                   std::vector<ExperimentPoint>& points) {
  const StudySpec& study = *spec.study;
  StudyRun run;
  run.candidates = initial_candidates(study);
  CandidateEvaluator evaluator(spec, context, journal, threads, points);
  // The initial candidates ran with the experiment's points: their rows are in the journal, so
  // this only scores them (and appends their points again: drop those copies).
  const std::size_t before = points.size();
  const auto scores = evaluator.evaluate_all(run.candidates, study.train, StudyPhase::Search);
  points.resize(before);
  for (std::size_t i = 0; i < run.candidates.size(); ++i) run.train[run.candidates[i].first] = scores[i];
  run.search_evaluations = static_cast<int>(run.candidates.size()) - 1;
  if (is_sampler(study.method)) {
    run.search_status = fmt::format("{} candidates sampled", run.search_evaluations);
  } else {
    run.search_status = search(study, evaluator, run);
    run.search_evaluations = static_cast<int>(run.candidates.size()) - 1;
  }
  run.best = std::min_element(run.candidates.begin(), run.candidates.end(), [&](const auto& a, const auto& b) {
               return run.train.at(a.first).objective < run.train.at(b.first).objective;
             })->first;
  run.front = pareto_front(run.train, run.candidates);
  if (!study.test.empty()) {
    std::vector<std::pair<std::string, Candidate>> finals;
    auto add = [&](const std::string& id) {
      if (std::none_of(finals.begin(), finals.end(), [&](const auto& f) { return f.first == id; })) {
        finals.emplace_back(id, std::find_if(run.candidates.begin(), run.candidates.end(),
                                             [&](const auto& c) { return c.first == id; })->second);
      }
    };
    add(run.best);
    add("paper");
    for (const std::string& id : run.front) add(id);
    const auto test_scores = evaluator.evaluate_all(finals, study.test, StudyPhase::Test);
    for (std::size_t i = 0; i < finals.size(); ++i) run.test[finals[i].first] = test_scores[i];
  }
  return run;
}

}  // namespace pedilab
