// The report's sections are listed from their files (reports/sections/), in rank order, and the
// report writer shows each that has something to show after the full tables. The
// driven ZMP margin section: per planner and driven stage, the falls and the least and median of
// the points' least margins, from results.csv's columns alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "reports/report/report_sections.hpp"
#include "reports/report/report_writer.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

const ReportSectionEntry& entry_named(const std::string& name) {
  for (const ReportSectionEntry& e : report_section_entries()) {
    if (e.name == name) return e;
  }
  throw std::out_of_range(name);
}

ResultsTable driven_results() {
  ResultsTable t;
  t.header = {"planner", "stabiliser", "scenario", "drive.zmp_margin_min", "drive.unfinished"};
  t.rows = {{"bcr", "none", "a", "-0.010", "0"}, {"bcr", "none", "b", "-0.030", "0"}, {"bcr", "none", "c", "0.002", "1"},
            {"dcm", "none", "a", "0.004", "0"}, {"dcm", "none", "b", "", ""}};  // dcm on b: diverged, unmeasured
  return t;
}

fs::path scratch_folder() {
  const fs::path folder = fs::temp_directory_path() / ("pedilab-sections-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

TEST(ReportSections, AreListedFromTheirFilesByRank) {
  std::vector<std::string> names;
  for (const ReportSectionEntry& e : report_section_entries()) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"driven_margin", "tick_latency", "robustness", "study"}));
}

TEST(ReportSections, ShowNothingWithoutTheirInputs) {
  ResultsTable plan_only;
  plan_only.header = {"planner", "scenario", "lipm.zmp_margin_min"};
  plan_only.rows = {{"bcr", "a", "0.01"}};
  for (const ReportSectionEntry& e : report_section_entries()) {
    EXPECT_FALSE(e.make({plan_only, fs::temp_directory_path()})) << e.name;
  }
}

TEST(DrivenMarginSection, CountsFallsAndTakesTheLeastAndMedianPerPlanner) {
  const fs::path folder = scratch_folder();
  const ResultsTable results = driven_results();
  const std::optional<ReportSection> s = entry_named("driven_margin").make({results, folder});
  ASSERT_TRUE(s);
  const std::string md = s->body.markdown();
  // bcr: three points, one fell; least -30 mm, median -10 mm. dcm: its one measured point.
  EXPECT_NE(md.find("| bcr | 1 / 3 | -30.0 / -10.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| dcm | 0 / 1 | 4.00 / 4.00 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(folder / "figures" / "driven_margin" / "drive_zmp_margin.png"));
  fs::remove_all(folder);
}

TEST(DrivenMarginSection, FollowsTheFullTablesInTheReport) {
  const fs::path folder = scratch_folder();
  ReportInput in;
  in.title = "t";
  in.results = driven_results();
  const RenderedReport r = render_report(folder, in);
  const std::size_t tables = r.markdown.find("## Comparison: full tables");
  const std::size_t section = r.markdown.find("## Driven ZMP margin per planner");
  ASSERT_NE(section, std::string::npos);
  EXPECT_LT(tables, section);
  EXPECT_LT(section, r.markdown.find("## Reproducing this run"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace pedilab
