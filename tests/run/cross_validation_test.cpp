// Cross-validated studies (study: {folds: k}): each fold's choice is made on the other folds only
// and scored on its own; the held-out comparison's paired statistics, the trial pairs of a fall
// rate and the equivalence test, on values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/run/study/study_run.hpp"
#include "reports/report/fall_statistics.hpp"
#include "reports/study/held_out_comparison.hpp"

namespace pedilab {
namespace {

StudyScore score(double objective, std::string trials = "") {
  StudyScore s;
  s.objective = objective;
  s.terms = {objective};
  s.trials = {std::move(trials)};
  return s;
}

TEST(CrossValidation, EachFoldChoosesOnTheOtherFoldsAndIsScoredOnItsOwn) {
  StudySpec study;
  study.train = {"a", "b", "c", "d"};  // folds: {a, c} and {b, d}
  study.folds = 2;
  const std::vector<std::pair<std::string, Candidate>> order{{"paper", {}}, {"s1", {}}, {"s2", {}}};
  // s1 is best on b and d (fold 2), s2 on a and c (fold 1); the paper in between everywhere.
  const std::map<std::string, std::vector<StudyScore>> by_scenario{
      {"paper", {score(2), score(2), score(2), score(2)}},
      {"s1", {score(5), score(1), score(5), score(1)}},
      {"s2", {score(1), score(5), score(1), score(5)}}};
  StudyRun run;
  cross_validate(study, order, by_scenario, run);
  ASSERT_EQ(run.folds.size(), 2u);
  EXPECT_EQ(run.folds[0].held_out, (std::vector<std::string>{"a", "c"}));
  // Fold 1 holds a and c out: chosen on b and d, where s1 is best; so it scores 5 held out.
  EXPECT_EQ(run.folds[0].best, "s1");
  EXPECT_DOUBLE_EQ(run.folds[0].train.objective, 1.0);
  EXPECT_EQ(run.folds[1].best, "s2");
  ASSERT_EQ(run.held_out.size(), 4u);
  for (const HeldOutScore& h : run.held_out) {
    EXPECT_DOUBLE_EQ(h.tuned_score.objective, 5.0) << h.scenario;  // the over-fitted choice, seen held out
    EXPECT_DOUBLE_EQ(h.reference_score.objective, 2.0) << h.scenario;
  }
  EXPECT_EQ(run.held_out[1].fold, 1);
  EXPECT_EQ(run.held_out[1].tuned, "s2");
}

TEST(CrossValidation, TiesKeepTheReference) {
  StudySpec study;
  study.train = {"a", "b"};
  study.folds = 2;
  const std::vector<std::pair<std::string, Candidate>> order{{"paper", {}}, {"s1", {}}};
  const std::map<std::string, std::vector<StudyScore>> by_scenario{{"paper", {score(1), score(1)}},
                                                                   {"s1", {score(1), score(1)}}};
  StudyRun run;
  cross_validate(study, order, by_scenario, run);
  EXPECT_EQ(run.folds[0].best, "paper");
  EXPECT_EQ(run.folds[1].best, "paper");
}

StudyHeldOutOutcome held(double tuned, double reference, std::string tuned_trials = "", std::string reference_trials = "") {
  StudyHeldOutOutcome h;
  h.tuned_score = {tuned, {tuned}, {}, {std::move(tuned_trials)}};
  h.reference_score = {reference, {reference}, {}, {std::move(reference_trials)}};
  return h;
}

TEST(HeldOutComparison, PairedDifferenceTrialPairsAndEquivalence) {
  StudyOutcome study;
  study.objective = {{"drive_online.fall_rate", 1.0}};
  // Differences -0.1, -0.2, -0.3: mean -0.2, sd 0.1; 95 % half width t(0.95, 2) 0.1 / sqrt 3.
  study.held_out = {held(0.1, 0.2, "SSFS", "SFFS"), held(0.2, 0.4, "SSSS", "FSSS"), held(0.3, 0.6, "FFSS", "FFSF")};
  study.equivalence_margin = 0.5;
  const HeldOutComparison c = compare_held_out(study);
  ASSERT_EQ(c.terms.size(), 2u);
  const HeldOutTerm& objective = c.terms[0];
  EXPECT_EQ(objective.name, "objective");
  EXPECT_NEAR(objective.difference.mean, -0.2, 1e-12);
  const double half95 = 4.302652729911275 * 0.1 / std::sqrt(3.0);
  EXPECT_NEAR(objective.difference.low, -0.2 - half95, 1e-9);
  EXPECT_NEAR(objective.difference.high, -0.2 + half95, 1e-9);
  // t = -0.2 / (0.1 / sqrt 3) = -2 sqrt 3; for df 2, P(|T| >= |t|) = 1 - |t| / sqrt(t^2 + 2).
  EXPECT_NEAR(objective.p, 1.0 - 2.0 * std::sqrt(3.0) / std::sqrt(14.0), 1e-9);
  // Equivalence: the 90 % interval, -0.2 -/+ t(0.90, 2) 0.1 / sqrt 3 = [-0.369, -0.031], inside +/-0.5.
  const double half90 = 2.919985580355516 * 0.1 / std::sqrt(3.0);
  EXPECT_NEAR(c.objective_difference90.low, -0.2 - half90, 1e-9);
  ASSERT_TRUE(c.equivalent.has_value());
  EXPECT_TRUE(*c.equivalent);
  // The fall rate's trials, pooled and paired: 12 pairs; tuned fell 1 + 0 + 2, reference 2 + 1 + 3;
  // only the tuned fell in none, only the reference in 3.
  const HeldOutTerm& falls = c.terms[1];
  EXPECT_EQ(falls.trials, 12);
  EXPECT_EQ(falls.tuned_fell, 3);
  EXPECT_EQ(falls.reference_fell, 6);
  EXPECT_EQ(falls.tuned_only_fell, 0);
  EXPECT_EQ(falls.reference_only_fell, 3);
  ASSERT_TRUE(falls.mcnemar_p.has_value());
  EXPECT_DOUBLE_EQ(*falls.mcnemar_p, mcnemar_exact_p(0, 3));
  // A narrower margin is not met.
  study.equivalence_margin = 0.3;
  EXPECT_FALSE(*compare_held_out(study).equivalent);
}

TEST(HeldOutComparison, AFailedTermIsLeftOutOfItsPairsButTheObjectiveKeepsThePenalty) {
  StudyOutcome study;
  study.objective = {{"drive_online.touchdown_error_mean", 10.0}};
  study.held_out = {held(1.0, 2.0), held(3.0, 1.0), held(1000.0, 1.0)};
  study.held_out[2].tuned_score.terms = {NAN};  // its point failed: the penalty is its objective
  const HeldOutComparison c = compare_held_out(study);
  EXPECT_EQ(c.terms[0].difference.count, 3);
  EXPECT_EQ(c.terms[1].difference.count, 2);
  EXPECT_NEAR(c.terms[1].difference.mean, 0.5, 1e-12);
  EXPECT_FALSE(c.terms[1].mcnemar_p.has_value());
  EXPECT_FALSE(c.equivalent.has_value());  // no margin given
}

}  // namespace
}  // namespace pedilab
