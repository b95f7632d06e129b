// Stage columns as rows (experiments/run/column_table.hpp): every stage this build has declares
// each of its columns once, with a unit and a meaning, in the order of the cells it writes; the
// table fills its rows in order and finds one by name; a results table labels a column with the
// unit its writer declared.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/column_table.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "reports/report/results_table.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab {
namespace {

// The units results.csv uses (docs/metrics.md "Metrics"): "" for words, "1" for ratios.
const std::set<std::string> kUnits = {"", "1", "count", "s", "m", "m/s", "m/s^2", "m/s^3", "mm s", "us", "N", "N m",
                                      "m g", "deg"};

void expect_well_declared(const std::vector<ColumnSpec>& specs, const std::string& of) {
  std::set<std::string> seen;
  for (const ColumnSpec& c : specs) {
    EXPECT_TRUE(seen.insert(c.name).second) << of << ": " << c.name << " declared twice";
    EXPECT_FALSE(c.meaning.empty()) << of << ": " << c.name << " has no meaning";
    EXPECT_TRUE(kUnits.count(c.unit)) << of << ": " << c.name << " has the unit '" << c.unit << "'";
    if (c.name.ends_with("_us")) {
      EXPECT_EQ(c.unit, "us") << c.name;
    }
  }
}

TEST(StageColumns, EveryStageDeclaresEachColumnOnceWithAUnitAndAMeaning) {
  const LoadedRobot robot = load_robot(test::robot_yaml());
  const StageSettings settings{0.005, robot.planner, robot.model, std::nullopt};
  std::set<std::string> unbuilt;
  for (const auto& [name, why] : default_stages().unavailable()) unbuilt.insert(name);
  std::set<std::string> all;
  expect_well_declared(point_column_specs(), "the point's columns");
  for (const ColumnSpec& c : point_column_specs()) all.insert(c.name);
  for (const std::string& name : default_stages().names()) {
    if (unbuilt.count(name)) continue;
    const auto stage = default_stages().create(name, settings);
    const std::vector<ColumnSpec>& specs = stage->column_specs();
    ASSERT_EQ(stage->columns().size(), specs.size()) << name;
    ASSERT_FALSE(specs.empty()) << name;
    for (std::size_t i = 0; i < specs.size(); ++i) EXPECT_EQ(stage->columns()[i], specs[i].name) << name;
    expect_well_declared(specs, name);
    // No two stages (nor the point's own columns) share a name.
    for (const ColumnSpec& c : specs) EXPECT_TRUE(all.insert(c.name).second) << c.name << " of " << name;
  }
}

struct Pair {
  double a = 0.0;
  std::string word;
};

TEST(ColumnTable, FillsEveryRowInOrderAndFindsARowByName) {
  ColumnTable<Pair> t("s.");
  t.add("a", "m", "a length", [](const Pair& p) -> Cell { return p.a; });
  t.add("word", "", "a word", [](const Pair& p) -> Cell { return p.word; });
  t.add("a_mm", "mm s", "the same, scaled", [](const Pair& p) -> Cell { return 1e3 * p.a; });
  ASSERT_EQ(t.specs().size(), 3u);
  EXPECT_EQ(t.specs()[0].name, "s.a");
  EXPECT_EQ(t.specs()[2].unit, "mm s");
  std::vector<Cell> cells(3);
  t.fill({0.25, "ok"}, cells);
  EXPECT_EQ(std::get<double>(cells[0]), 0.25);
  EXPECT_EQ(std::get<std::string>(cells[1]), "ok");
  EXPECT_EQ(std::get<double>(cells[2]), 250.0);
  EXPECT_EQ(t.index("word"), 1u);
  EXPECT_EQ(t.index("a_mm"), 2u);
  EXPECT_EQ(t.index("a"), 0u);  // the whole name, not a suffix of "s.a_mm"
  EXPECT_THROW(t.index("m"), std::logic_error);
}

TEST(ResultsTable, LabelsAColumnWithTheUnitItsWriterDeclared) {
  ResultsTable t;
  t.header = {"planner", "wb.zmp_violation_integral", "lipm.duration"};
  t.units = {"", "mm s", "s"};
  EXPECT_EQ(t.label("wb.zmp_violation_integral"), "wb.zmp_violation_integral [mm s]");
  EXPECT_EQ(t.label("lipm.duration"), "lipm.duration [s]");
  EXPECT_EQ(t.label("planner"), "planner");
  t.units.clear();  // read back from a CSV: no units
  EXPECT_EQ(t.label("lipm.duration"), "lipm.duration");
}

}  // namespace
}  // namespace pedilab
