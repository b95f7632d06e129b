// The report's table of each option variant against its planner's defaults
// (reports/report/against_defaults_table.hpp): which variant is paired with which, and the paired
// tests' values worked by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "reports/report/against_defaults_table.hpp"
#include "reports/report/fall_statistics.hpp"

namespace pedilab {
namespace {

// Two points of eight trials. bcr-tuned fails one trial of bcr's none; bcr-adaptive-tuned equals
// bcr-adaptive; dcm-tuned has no defaults in the run; qp-ldlt is a cross-check (left out).
ResultsTable tuned_ensemble() {
  ResultsTable t;
  t.header = {"planner", "family", "planner_options", "stabiliser", "scenario", "variation", "drive.trials",
              "drive.completed", "drive.standing_by_trial", "drive.capture_margin_p5"};
  const auto row = [](std::string p, std::string family, std::string options, std::string scenario,
                      std::string standing, std::string margin) {
    const int completed = static_cast<int>(std::count(standing.begin(), standing.end(), 'S'));
    return std::vector<std::string>{p, family, options, "dcm-tracking", scenario, "base", "8",
                                    std::to_string(completed), standing, margin};
  };
  t.rows = {row("bcr", "paper", "", "w", "SSSSSSSS", "-0.030"),
            row("bcr", "paper", "", "s", "SSSSSSSS", "-0.020"),
            row("bcr-adaptive", "paper", "", "w", "FSSSSSSS", "-0.030"),
            row("bcr-adaptive", "paper", "", "s", "SSSSSSSS", "-0.020"),
            row("bcr-tuned", "paper", "q=1", "w", "SSSFSSSS", "-0.025"),
            row("bcr-tuned", "paper", "q=1", "s", "FFFFFFFS", "-0.010"),
            row("bcr-adaptive-tuned", "paper", "t=2", "w", "FSSSSSSS", "-0.030"),
            row("bcr-adaptive-tuned", "paper", "t=2", "s", "SSSSSSSS", "-0.020"),
            row("dcm-tuned", "dcm", "d=0.3", "w", "SSSSSSSS", "-0.030"),
            row("qp-ldlt-tuned", "cross-check", "x=1", "w", "SSSSSSSS", "-0.030"),
            row("qp-ldlt", "cross-check", "", "w", "SSSSSSSS", "-0.030")};
  return t;
}

TEST(AgainstDefaults, PairsEachVariantWithTheLongestDefaultsNameOfItsFamily) {
  const std::vector<VariantPair> pairs = pair_with_defaults(tuned_ensemble());
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].variant, "bcr-tuned");
  EXPECT_EQ(pairs[0].defaults, "bcr");
  EXPECT_EQ(pairs[1].variant, "bcr-adaptive-tuned");
  EXPECT_EQ(pairs[1].defaults, "bcr-adaptive");  // not "bcr": the longer name
}

TEST(AgainstDefaults, CountsDiscordantTrialsAndTestsThemPairedWithHolm) {
  const HeadlineTable table = make_against_defaults_table(tuned_ensemble());
  ASSERT_EQ(table.rows.size(), 2u);
  ASSERT_EQ(table.header.size(), 5u);
  EXPECT_EQ(table.rows[0][2], "50.0 / 0 of 16");  // three significant digits, as the report shows them
  // bcr-tuned: 8 trials where only it fell, none the other way: exact McNemar p = 2 / 2^8; Holm
  // over the two rows (the other's p is 1) leaves it at 2 x 0.0078125.
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(8, 0), 0.0078125);
  EXPECT_EQ(table.rows[0][3], "**8 / 0, p = 0.00781 (Holm 0.0156)**");
  EXPECT_EQ(table.rows[1][3], "0 / 0, p = 1.00 (Holm 1.00)");
  // The margin: +5 and +10 mm at the two points, mean +7.5, t(0.975, 1) = 12.706 x 2.5 either side.
  EXPECT_EQ(table.rows[0][4].substr(0, 20), "+7.50 [-24.3, +39.3]");
  EXPECT_NE(table.rows[0][4].find("p = 0.205"), std::string::npos);
  EXPECT_EQ(table.rows[1][4].substr(0, 9), "0 [0, 0],");  // equal everywhere: no difference
}

TEST(AgainstDefaults, IsEmptyWithoutAVariantOrADriveStage) {
  ResultsTable t = tuned_ensemble();
  t.rows.erase(t.rows.begin() + 4, t.rows.begin() + 8);  // the two variants with defaults
  EXPECT_TRUE(make_against_defaults_table(t).rows.empty());
  ResultsTable plan;
  plan.header = {"planner", "family", "planner_options", "scenario", "lipm.zmp_margin_min"};
  plan.rows = {{"bcr", "paper", "", "w", "0.01"}, {"bcr-tuned", "paper", "q=1", "w", "0.02"}};
  EXPECT_TRUE(make_against_defaults_table(plan).rows.empty());
}

}  // namespace
}  // namespace pedilab
