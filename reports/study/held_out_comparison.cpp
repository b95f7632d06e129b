#include "reports/study/held_out_comparison.hpp"

#include <cmath>

#include "reports/report/fall_statistics.hpp"

namespace pedilab {

namespace {

// One term's paired values; `at` picks the term from a scenario's scores.
template <typename Pick>
HeldOutTerm paired_term(const std::string& name, const std::vector<StudyHeldOutOutcome>& held_out, Pick at) {
  HeldOutTerm term;
  term.name = name;
  std::vector<double> tuned, reference, difference;
  for (const StudyHeldOutOutcome& h : held_out) {
    const double a = at(h.tuned_score), b = at(h.reference_score);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    tuned.push_back(a);
    reference.push_back(b);
    difference.push_back(a - b);
  }
  term.tuned = mean_interval(tuned);
  term.reference = mean_interval(reference);
  term.difference = mean_interval(difference);
  if (tuned.size() >= 2) term.p = paired_t_test_p(tuned, reference);
  return term;
}

// Trial pairs of a fall-rate term, over the scenarios where both recorded every trial.
void add_trial_pairs(HeldOutTerm& term, const std::vector<StudyHeldOutOutcome>& held_out, std::size_t t) {
  for (const StudyHeldOutOutcome& h : held_out) {
    if (t >= h.tuned_score.trials.size() || t >= h.reference_score.trials.size()) return;
    const std::string& a = h.tuned_score.trials[t];
    const std::string& b = h.reference_score.trials[t];
    if (a.empty() || a.size() != b.size()) continue;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const bool tuned_fell = a[i] == 'F', reference_fell = b[i] == 'F';
      ++term.trials;
      term.tuned_fell += tuned_fell;
      term.reference_fell += reference_fell;
      term.tuned_only_fell += tuned_fell && !reference_fell;
      term.reference_only_fell += reference_fell && !tuned_fell;
    }
  }
  if (term.trials > 0) term.mcnemar_p = mcnemar_exact_p(term.tuned_only_fell, term.reference_only_fell);
}

}  // namespace

HeldOutComparison compare_held_out(const StudyOutcome& study) {
  HeldOutComparison out;
  out.terms.push_back(paired_term("objective", study.held_out, [](const StudyScores& s) { return s.objective; }));
  for (std::size_t t = 0; t < study.objective.size(); ++t) {
    HeldOutTerm term = paired_term(study.objective[t].first, study.held_out,
                                   [t](const StudyScores& s) { return t < s.terms.size() ? s.terms[t] : NAN; });
    add_trial_pairs(term, study.held_out, t);
    out.terms.push_back(std::move(term));
  }
  std::vector<double> difference;
  for (const StudyHeldOutOutcome& h : study.held_out) {
    difference.push_back(h.tuned_score.objective - h.reference_score.objective);
  }
  out.objective_difference90 = mean_interval(difference, 0.90);
  if (study.equivalence_margin > 0.0 && difference.size() >= 2) {
    const double d = study.equivalence_margin;
    out.equivalent = out.objective_difference90.low > -d && out.objective_difference90.high < d;
  }
  return out;
}

}  // namespace pedilab
