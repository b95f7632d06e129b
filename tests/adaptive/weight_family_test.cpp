// The weight family and the score's pieces: the centre is the command's weights bit for bit, the
// steps are log-spaced and symmetric, only q1 and q2 move; the goal miss and the score as written
// in candidate_score.hpp; the options schema's defaults and ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/planning/options.hpp"
#include "planners/adaptive/adaptive_options.hpp"
#include "planners/adaptive/adaptive_planner.hpp"
#include "planners/adaptive/candidate_score.hpp"
#include "planners/adaptive/weight_family.hpp"

namespace pedilab {
namespace {

const RelaxationWeights kPaper{10.0, 0.1, 1.0, 20.0};

TEST(WeightFamily, CentresOnTheCommandsWeightsExactly) {
  for (int n : {0, 1, 2, 4}) {
    const WeightFamily family(1.3, n);
    ASSERT_EQ(family.size(), 2 * n + 1);
    const RelaxationWeights c = family.candidate(kPaper, family.centre_index());
    EXPECT_EQ(c.q1, kPaper.q1);
    EXPECT_EQ(c.q2, kPaper.q2);
    EXPECT_EQ(c.q3, kPaper.q3);
    EXPECT_EQ(c.q4, kPaper.q4);
    EXPECT_EQ(family.step(family.centre_index()), 0);
  }
}

TEST(WeightFamily, ScalesTheZmpEndWeightsLogSpacedAndSymmetric) {
  const WeightFamily family(kMaxSpanDecades, 4);
  for (int i = 0; i < family.size(); ++i) {
    const int k = family.step(i);
    EXPECT_NEAR(std::log10(family.scale(i)), kMaxSpanDecades * k / 4.0, 1e-15);
    EXPECT_NEAR(family.scale(i) * family.scale(family.size() - 1 - i), 1.0, 1e-14);
    const RelaxationWeights c = family.candidate(kPaper, i);
    EXPECT_DOUBLE_EQ(c.q1 / kPaper.q1, family.scale(i));
    EXPECT_DOUBLE_EQ(c.q2 / kPaper.q2, family.scale(i));
    EXPECT_EQ(c.q3, kPaper.q3) << "the goal weights are the command's";
    EXPECT_EQ(c.q4, kPaper.q4);
  }
  EXPECT_LT(family.scale(0), family.scale(family.size() - 1)) << "index order: feasibility to accuracy";
}

TEST(WeightFamily, OfSpanZeroIsTheCommandsWeightsOnly) {
  const WeightFamily family(0.0, 3);
  for (int i = 0; i < family.size(); ++i) EXPECT_EQ(family.scale(i), 1.0);
}

TEST(WeightFamily, RefusesSizesOutsideItsStorage) {
  EXPECT_THROW(WeightFamily(1.0, kMaxCandidatesEachSide + 1), std::invalid_argument);
  EXPECT_THROW(WeightFamily(1.0, -1), std::invalid_argument);
  EXPECT_THROW(WeightFamily(std::nan(""), 2), std::invalid_argument);
}

TEST(SquaredGoalMiss, IsTheGoalTermsInTheGivenWeights) {
  IntervalProblem p;
  p.omega = 5.0;
  p.desired = {0.0, 0.0, 0.10, 0.20};
  const BoundaryValues planned{0.3, -0.3, 0.103, 0.25};  // ZMP ends play no part
  // (3 mm)^2 / 2 + (0.05 / 5 m)^2 / 4
  EXPECT_NEAR(squared_goal_miss(p, {1.0, 1.0, 2.0, 4.0}, planned), 9e-6 / 2.0 + 1e-4 / 4.0, 1e-18);
}

TEST(ScoreCandidate, PaysTheTradeOffForTheShortfallOnly) {
  AdaptiveOptions o;
  o.required_margin = 0.005;
  o.tradeoff = 10.0;
  EXPECT_DOUBLE_EQ(score_candidate(0.002, 0.008, o).value, 0.002);
  EXPECT_DOUBLE_EQ(score_candidate(0.002, 0.004, o).value, 0.002 + 10.0 * 0.001);
  EXPECT_DOUBLE_EQ(score_candidate(0.002, -0.001, o).value, 0.002 + 10.0 * 0.006);
  const CandidateScore s = score_candidate(0.002, 0.003, o);
  EXPECT_EQ(s.goal_cost, 0.002);
  EXPECT_EQ(s.margin, 0.003);
}

TEST(AdaptiveOptions, SchemaDefaultsAreTheStructsAndRangesRefuse) {
  const OptionDescriptors d = adaptive_options_schema().descriptors();
  const AdaptiveOptions built = adaptive_options_schema().build(d.defaults());
  const AdaptiveOptions defaults;
  EXPECT_EQ(built.span_decades, defaults.span_decades);
  EXPECT_EQ(built.candidates_each_side, defaults.candidates_each_side);
  EXPECT_EQ(built.required_margin, defaults.required_margin);
  EXPECT_EQ(built.tradeoff, defaults.tradeoff);
  EXPECT_THROW(d.resolve(OptionValues({{"candidates_each_side", kMaxCandidatesEachSide + 1.0}})), OptionError);
  EXPECT_THROW(d.resolve(OptionValues({{"candidates_each_side", 1.5}})), OptionError);
  EXPECT_THROW(d.resolve(OptionValues({{"span_decades", -0.1}})), OptionError);
  EXPECT_THROW(d.resolve(OptionValues({{"required_margin", -0.001}})), OptionError);
  EXPECT_THROW(d.resolve(OptionValues({{"tradeoff", -1.0}})), OptionError);
}

TEST(CandidateStepsLabel, NamesBothAxesSteps) {
  EXPECT_STREQ(candidate_steps_label(-1, 2), "steps x-1 y+2");
  EXPECT_STREQ(candidate_steps_label(0, 0), "steps x+0 y+0");
  EXPECT_EQ(std::string(candidate_steps_label(kMaxCandidatesEachSide, -kMaxCandidatesEachSide)),
            fmt::format("steps x+{0} y-{0}", kMaxCandidatesEachSide));
  EXPECT_THROW(candidate_steps_label(kMaxCandidatesEachSide + 1, 0), std::out_of_range);
}

}  // namespace
}  // namespace pedilab
