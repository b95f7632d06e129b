// The report's lead: the rounding of shown values, the headline table (at most ten columns, no
// cross-checks, best values in bold, tiny values as 0), the summary figure's points, the order of
// the rendered report, and the figures keys fig12 / fig15 of experiment files.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/report_columns.hpp"
#include "reports/report/headline_table.hpp"
#include "reports/report/report_writer.hpp"
#include "reports/report/significant.hpp"
#include "reports/report/summary_figure.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

TEST(FormatSignificant, RoundsToTheGivenSignificantDigits) {
  EXPECT_EQ(format_significant(1917.232), "1920");
  EXPECT_EQ(format_significant(0.0012345), "0.00123");
  EXPECT_EQ(format_significant(0.42649), "0.426");
  EXPECT_EQ(format_significant(-6.1549), "-6.15");
  EXPECT_EQ(format_significant(1.0), "1.00");  // trailing zeros show the precision
  EXPECT_EQ(format_significant(999.6), "1000");  // rounding carries into the next decade
  EXPECT_EQ(format_significant(39512.7), "39500");
  EXPECT_EQ(format_significant(1.2345e-7), "1.23e-07");
  EXPECT_EQ(format_significant(123456789.0), "1.23e+08");
  EXPECT_EQ(format_significant(3.14159, 5), "3.1416");
}

TEST(FormatSignificant, ShowsTinyValuesAsZeroAndNonNumbersAsWords) {
  EXPECT_EQ(format_significant(0.0), "0");
  EXPECT_EQ(format_significant(-9.342e-15), "0");
  EXPECT_EQ(format_significant(9.9e-10), "0");
  EXPECT_NE(format_significant(2e-9), "0");
  EXPECT_EQ(format_significant(std::nan("")), "n/a");
  EXPECT_EQ(format_significant(std::numeric_limits<double>::infinity()), "inf");
}

// planner, family, scenario, then one column per metric m0 ... m11.
ResultsTable table_of(const std::vector<std::vector<std::string>>& rows, int metrics) {
  ResultsTable t;
  t.header = {"planner", "family", "planner_options", "scenario"};
  for (int m = 0; m < metrics; ++m) t.header.push_back("m" + std::to_string(m));
  t.rows = rows;
  return t;
}

std::vector<TableColumn> columns_of(int metrics, Better better = Better::Lower) {
  std::vector<TableColumn> c;
  for (int m = 0; m < metrics; ++m) c.push_back({"m" + std::to_string(m), "metric " + std::to_string(m), Aggregate::Mean, 1.0, "", better});
  return c;
}

TEST(HeadlineTable, HasAtMostTenColumnsAndNoCrossCheckRows) {
  std::vector<std::string> bcr{"bcr", "paper", "", "walk"}, ldlt{"qp-ldlt", "cross-check", "", "walk"},
      mpc{"mpc", "mpc", "", "walk"};
  for (int m = 0; m < 12; ++m) {
    bcr.push_back("1");
    ldlt.push_back("0.5");
    mpc.push_back("2");
  }
  const HeadlineTable t = make_headline_table(table_of({bcr, ldlt, mpc}, 12), columns_of(12));
  EXPECT_EQ(t.header.size(), kHeadlineColumnsMax);
  EXPECT_EQ(t.header.front(), "planner");
  EXPECT_EQ(t.header.back(), "metric 8 [mean]");  // the first nine present columns
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], "bcr");
  EXPECT_EQ(t.rows[1][0], "mpc");
  // qp-ldlt's lower values do not take the best mark from bcr.
  EXPECT_EQ(t.rows[0][1], "**1.00**");
  EXPECT_EQ(t.rows[1][1], "2.00");
}

TEST(HeadlineTable, AggregatesOverScenariosMarksTheBestAndShowsTinyValuesAsZero) {
  const ResultsTable results = table_of({{"bcr", "paper", "", "walk", "0.2", "5", "1e-12"},
                                         {"bcr", "paper", "", "side", "0.4", "7", "3e-13"},
                                         {"dcm", "dcm", "", "walk", "0.9", "1", "0.004"},
                                         {"dcm", "dcm", "", "side", "1.1", "2", "0.006"}},
                                        3);
  std::vector<TableColumn> columns = columns_of(3);
  columns[1].better = Better::Higher;
  columns[1].aggregate = Aggregate::Max;
  columns.push_back({"not-in-results", "absent", Aggregate::Max, 1.0, "", Better::Lower});
  const HeadlineTable t = make_headline_table(results, columns);
  ASSERT_EQ(t.header.size(), 4u);  // the absent column is skipped
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "**0.300**");  // bcr's mean plan time, the lowest
  EXPECT_EQ(t.rows[1][1], "1.00");
  EXPECT_EQ(t.rows[0][2], "**7.00**");   // higher is better here: bcr's max
  EXPECT_EQ(t.rows[1][2], "2.00");
  EXPECT_EQ(t.rows[0][3], "**0**");      // 6.5e-13 shows as 0, and 0 is the lowest
  EXPECT_EQ(t.rows[1][3], "0.00500");
}

TEST(HeadlineTable, MarksNothingWhereEveryRowShowsTheSameValue) {
  const ResultsTable results = table_of({{"bcr", "paper", "", "walk", "0"}, {"dcm", "dcm", "", "walk", "1e-15"}}, 1);
  const HeadlineTable t = make_headline_table(results, columns_of(1));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "0");
  EXPECT_EQ(t.rows[1][1], "0");
}

TEST(HeadlineTable, TheRunsColumnsFitTheLimit) {
  EXPECT_LE(headline_columns().size() + 1, kHeadlineColumnsMax);
  for (const TableColumn& c : headline_columns()) EXPECT_NE(c.better, Better::None) << c.column;
}

TEST(SummaryPoints, OnePerVariantWithMeansAndFallsFromEitherDrive) {
  ResultsTable t;
  t.header = {"planner", "family", "lipm.plan_time_median_us", "wb.zmp_violation_integral", "drive.unfinished",
              "drive_online.unfinished"};
  t.rows = {{"bcr", "paper", "1", "0.5", "0", "0"},
            {"bcr", "paper", "3", "1.5", "0", "1"},
            {"mpc", "mpc", "20", "0", "0", "0"},
            {"preview", "preview", "30", "2", "1", ""}};
  const auto points = summary_points(t);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].planner, "bcr");
  EXPECT_DOUBLE_EQ(points[0].plan_time_us, 2.0);
  EXPECT_DOUBLE_EQ(points[0].violation, 1.0);
  EXPECT_TRUE(points[0].fell);  // online
  EXPECT_FALSE(points[1].fell);
  EXPECT_TRUE(points[2].fell);  // playback
  EXPECT_EQ(summary_violation_column(t), "wb.zmp_violation_integral");
}

// An ensemble's point is ringed when some trial did not end standing (S.trials - S.completed).
TEST(SummaryPoints, AnEnsemblesTrialThatDidNotEndStandingCountsLikeAFall) {
  ResultsTable t;
  t.header = {"planner", "family", "lipm.plan_time_median_us", "wb.zmp_violation_integral", "drive_online.trials",
              "drive_online.completed"};
  t.rows = {{"bcr", "paper", "1", "0", "8", "7"}, {"dcm", "dcm", "1", "0", "8", "8"}};
  const auto points = summary_points(t);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].fell);
  EXPECT_FALSE(points[1].fell);
}

TEST(SummaryPoints, ARunStoppedByTheIkCountsLikeAFall) {
  ResultsTable t;
  t.header = {"planner", "family", "lipm.plan_time_median_us", "wb.zmp_violation_integral", "drive.fell",
              "drive_online.fell", "drive.unfinished", "drive_online.unfinished"};
  t.rows = {{"mpc", "mpc", "20", "0", "0", "0", "0", "1"}, {"dcm", "dcm", "1", "0", "0", "0", "0", "0"}};
  const auto points = summary_points(t);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].fell) << "stopped online (ik_failed) without falling";
  EXPECT_FALSE(points[1].fell);
}

TEST(RenderReport, LeadsWithTheSummaryHeadlineAgreementAndVariantsThenFiguresThenFullTables) {
  ReportInput in;
  in.title = "t";
  in.results = table_of({{"bcr", "paper", "", "walk", "1"}, {"nlp-qp", "spline-nlp", "smoothness=0.01", "walk", "2"},
                         {"ipopt", "cross-check", "", "walk", "1"}},
                        1);
  in.summary.paragraph("SUMMARY-BODY");
  in.headline = columns_of(1);
  in.agreement.paragraph("AGREEMENT-BODY");
  ReportSection figure{"Fig. 12: loci", {}};
  figure.body.paragraph("FIGURE-BODY");
  in.figures.push_back(std::move(figure));
  in.comparison = columns_of(1);
  const RenderedReport r = render_report(fs::temp_directory_path(), in);
  std::size_t previous = 0;
  for (const char* s : {"SUMMARY-BODY", "## Headline comparison", "AGREEMENT-BODY", "## Planner variants",
                        "- bcr (paper): the registered defaults", "- nlp-qp (spline-nlp): smoothness=0.01",
                        "## Fig. 12: loci", "## Comparison: full tables", "## Reproducing this run"}) {
    const std::size_t at = r.markdown.find(s, previous);
    ASSERT_NE(at, std::string::npos) << s << " missing or out of order";
    previous = at;
  }
  // The headline table leaves ipopt out; the full tables keep it.
  const std::string headline = r.markdown.substr(0, r.markdown.find("## Planner variants"));
  EXPECT_EQ(headline.find("| ipopt |"), std::string::npos);
  EXPECT_NE(r.markdown.find("| ipopt |"), std::string::npos);
  EXPECT_NE(r.html.find("<td><strong>1.00</strong></td>"), std::string::npos);
}

class FigureKeys : public ::testing::Test {
 protected:
  fs::path write(const std::string& figures) {
    const fs::path p = fs::temp_directory_path() / ("pedilab-report-test-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(p) << "name: f\nplanners: [bcr]\nscenarios: [" << (test::scenario_folder() / "walk-forward.yaml").string()
                     << ", " << (test::scenario_folder() / "step-variation.yaml").string()
                     << "]\nstages: [lipm]\nfigures:\n" << figures;
    path_ = p;
    return p;
  }
  void TearDown() override { fs::remove(path_); }
  fs::path path_;
};

TEST_F(FigureKeys, Fig12AndFig15ParseAndTakeTheirPlaceInThePapersOrder) {
  if (const char* why = robot_layer_unbuilt_reason()) GTEST_SKIP() << "fig15 (whole-body): " << why;
  const ExperimentSpec spec = load_experiment(write("  fig16: {planner: bcr, scenario: walk-forward, beta: [1.0]}\n"
                                                    "  fig15: {planner: bcr, scenario: step-variation}\n"
                                                    "  fig6: {planner: bcr, scenario: walk-forward}\n"
                                                    "  fig12: {planner: bcr, scenario: step-variation}\n"),
                                              default_registries(), default_stages().names());
  std::vector<std::string> keys;
  for (const auto& [key, figure] : spec.figures) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"fig6", "fig12", "fig15", "fig16"}));
  EXPECT_EQ(spec.figures.at("fig12").scenario, "step-variation");
  EXPECT_EQ(spec.figures.at("fig15").planner, "bcr");
  EXPECT_TRUE(spec.figures.at("fig15").sweep.empty());
}

// Without the robot layer fig15 is refused whatever its keys (its stage is not built).
TEST_F(FigureKeys, Fig15TakesNoSweepAndUnknownFiguresAreRefused) {
  EXPECT_THROW(load_experiment(write("  fig15: {planner: bcr, scenario: step-variation, T: [0.6]}\n"),
                               default_registries(), default_stages().names()),
               ConfigError);
  EXPECT_THROW(load_experiment(write("  fig13: {planner: bcr, scenario: step-variation}\n"), default_registries(),
                               default_stages().names()),
               ConfigError);
}

}  // namespace
}  // namespace pedilab
