#pragma once
// A cross-validated study's answer (study: {folds: k}): over the scenarios each held out once, the
// choice its fold made on the other folds against the reference (the paper's weights, or the
// planner's defaults), paired by scenario. Per term (the objective first, then each of its
// columns): both means with t intervals, the mean paired difference with its 95 % t interval and
// the paired t-test's p; for an ensemble's fall rate also the trials pooled over the scenarios,
// paired trial by trial (trial i is the same draw for both), with the exact McNemar test. With an
// equivalence margin d, the two one-sided tests at 5 % (TOST: the 90 % interval of the objective's
// difference inside (-d, d)) say whether the reference is as good as tuning within d.

#include <optional>
#include <string>
#include <vector>

#include "reports/report/mean_interval.hpp"
#include "reports/study/study_outcome.hpp"

namespace pedilab {

struct HeldOutTerm {
  std::string name;                             // "objective" or the result column
  MeanInterval tuned, reference, difference;    // over scenarios where both are finite; difference = tuned - reference
  double p = 1.0;                               // paired t-test (1 below two pairs)
  // A fall-rate term: trials pooled over the scenarios with both outcomes recorded.
  int trials = 0, tuned_fell = 0, reference_fell = 0;
  int tuned_only_fell = 0, reference_only_fell = 0;
  std::optional<double> mcnemar_p;
};

struct HeldOutComparison {
  std::vector<HeldOutTerm> terms;       // objective first, then the objective's columns in order
  MeanInterval objective_difference90;  // the objective's difference, 90 % interval (TOST)
  std::optional<bool> equivalent;       // with a margin and two or more scenarios
};

HeldOutComparison compare_held_out(const StudyOutcome& study);

}  // namespace pedilab
