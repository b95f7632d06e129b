#include "experiments/run/study/study_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "experiments/run/point_pool.hpp"
#include "experiments/run/study/optimiser_search.hpp"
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

  // Several candidates at once (in parallel across candidates and scenarios): each one's mean.
  std::vector<StudyScore> evaluate_all(const std::vector<std::pair<std::string, Candidate>>& candidates,
                                       const std::vector<std::string>& scenarios, StudyPhase phase) {
    std::vector<StudyScore> out;
    for (const auto& per_scenario : evaluate_each(candidates, scenarios, phase)) out.push_back(mean_score(per_scenario));
    return out;
  }

  // Each candidate's score on each scenario.
  std::vector<std::vector<StudyScore>> evaluate_each(const std::vector<std::pair<std::string, Candidate>>& candidates,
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
    std::vector<std::vector<StudyScore>> out;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      std::vector<StudyScore>& per_scenario = out.emplace_back();
      for (std::size_t s = 0; s < scenarios.size(); ++s) {
        const ExperimentPoint& p = batch[c * scenarios.size() + s];
        per_scenario.push_back(score_row(*spec_.study, header_, journal_.done().at(p.key)));
      }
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

// The optimiser's search, each evaluation a candidate on the training scenarios.
std::string search(const StudySpec& study, CandidateEvaluator& evaluator, StudyRun& run) {
  int used = 0;
  return optimiser_search(study, [&](const std::vector<double>& u) {
    const Candidate c = candidate_at(study, u);
    const std::string id = fmt::format("e{}", ++used);
    const StudyScore score = evaluator.evaluate(c, id, study.train, StudyPhase::Search);
    run.candidates.emplace_back(id, c);
    run.train[id] = score;
    return score.objective;
  });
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

void cross_validate(const StudySpec& study, const std::vector<std::pair<std::string, Candidate>>& order,
                    const std::map<std::string, std::vector<StudyScore>>& by_scenario, StudyRun& run) {
  run.folds.assign(static_cast<std::size_t>(study.folds), StudyFold{});
  for (std::size_t i = 0; i < study.train.size(); ++i) {
    run.folds[static_cast<std::size_t>(study.fold_of(i))].held_out.push_back(study.train[i]);
  }
  for (int f = 0; f < study.folds; ++f) {
    StudyFold& fold = run.folds[static_cast<std::size_t>(f)];
    double least = std::numeric_limits<double>::infinity();
    for (const auto& [id, candidate] : order) {  // ties keep the earlier candidate ("paper" first)
      std::vector<StudyScore> others;
      const std::vector<StudyScore>& scores = by_scenario.at(id);
      for (std::size_t i = 0; i < scores.size(); ++i) {
        if (study.fold_of(i) != f) others.push_back(scores[i]);
      }
      const StudyScore mean = mean_score(others);
      if (mean.objective < least) {
        least = mean.objective;
        fold.best = id;
        fold.train = mean;
      }
    }
  }
  run.held_out.clear();
  for (std::size_t i = 0; i < study.train.size(); ++i) {
    const int f = study.fold_of(i);
    const std::string& tuned = run.folds[static_cast<std::size_t>(f)].best;
    run.held_out.push_back({study.train[i], f, tuned, by_scenario.at(tuned)[i], by_scenario.at("paper")[i]});
  }
}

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
  const auto scores = evaluator.evaluate_each(run.candidates, study.train, StudyPhase::Search);
  points.resize(before);
  std::map<std::string, std::vector<StudyScore>> by_scenario;
  for (std::size_t i = 0; i < run.candidates.size(); ++i) {
    run.train[run.candidates[i].first] = mean_score(scores[i]);
    by_scenario[run.candidates[i].first] = scores[i];
  }
  // Cross-validation re-uses these rows: a sampler's candidates are the same for every fold.
  if (study.folds > 0) cross_validate(study, run.candidates, by_scenario, run);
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
