#include "experiments/run/study/describe_study.hpp"

#include <map>

#include "experiments/run/study/study_candidates.hpp"
#include "experiments/run/study/study_objective.hpp"
#include "experiments/run/study/study_points.hpp"

namespace pedilab {

namespace {

// Each study search row's objective, by candidate id and scenario.
std::map<std::string, std::map<std::string, double>> objectives_by_scenario(const StudySpec& study,
                                                                          const ResultsTable& results) {
  std::map<std::string, std::map<std::string, double>> out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    StudyPhase phase{};
    std::string id;
    if (!parse_study_label(results.text(r, "variation"), phase, id) || phase != StudyPhase::Search) continue;
    out[id][results.text(r, "scenario")] = score_row(study, results.header, results.rows[r]).objective;
  }
  return out;
}

StudyScores scores_of(const StudyScore& s) { return {s.objective, s.terms, s.pareto, s.trials}; }

}  // namespace

StudyOutcome study_outcome(const StudySpec& study, const StudyRun& run, const ResultsTable& results) {
  StudyOutcome o;
  o.planner = study.planner;
  o.method = to_string(study.method);
  o.train = study.train;
  o.test = study.test;
  o.objective = study.objective;
  for (const auto& [column, weight] : study.objective) o.objective_labels.push_back(results.label(column));
  o.pareto = study.pareto;
  o.pareto_labels = {results.label(study.pareto[0]), results.label(study.pareto[1])};
  o.failure_penalty = study.failure_penalty;
  o.dimensions = study.dimension_names();
  for (const StudyVariable& v : study.variables) {
    for (std::size_t d = 0; d < v.dimensions(); ++d) o.log_scale.push_back(v.scale == VariableScale::Log);
  }
  const auto per_scenario = objectives_by_scenario(study, results);
  for (const auto& [id, candidate] : run.candidates) {
    StudyCandidateOutcome c;
    c.id = id;
    c.values = candidate;
    c.description = describe_candidate(study, candidate);
    for (const std::string& s : study.train) c.train_by_scenario.push_back(per_scenario.at(id).at(s));
    c.train = scores_of(run.train.at(id));
    if (const auto test = run.test.find(id); test != run.test.end()) c.test = scores_of(test->second);
    o.candidates.push_back(std::move(c));
  }
  o.best = run.best;
  o.front = run.front;
  o.search_status = run.search_status;
  o.search_evaluations = run.search_evaluations;
  for (const StudyFold& f : run.folds) o.folds.push_back({f.held_out, f.best, f.train.objective});
  for (const HeldOutScore& h : run.held_out) {
    o.held_out.push_back({h.scenario, h.tuned, h.fold, scores_of(h.tuned_score), scores_of(h.reference_score)});
  }
  o.equivalence_margin = study.equivalence_margin;
  return o;
}

}  // namespace pedilab
