// Scenario files: the shipped ones load, and every kind of bad file is refused by `pedilab plan`
// with `file:line: key: reason`, exit status 2, and no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/cli_runner.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioFile, ShippedScenariosLoadWithTheirCommands) {
  const auto paths = test::shipped_scenarios();
  ASSERT_GE(paths.size(), 4u);
  for (const auto& p : paths) {
    const Scenario s = load_scenario(p);
    EXPECT_FALSE(s.name.empty()) << p;
    EXPECT_FALSE(s.steps.empty()) << p;
    for (const auto& c : s.steps) EXPECT_FALSE(check_step_command(c).has_value()) << p;
    // Each file is documented in its first line.
    std::ifstream in(p);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << p << " has no comment line";
  }
}

TEST(ScenarioFile, DefaultsAndPerStepOverrides) {
  const Scenario s = parse_scenario(R"(name: t
initial: {right_foot: [0, -0.05, 0], left_foot: [0, 0.05, 0], com: [0, 0, 0.3]}
weights: {x: [1, 2, 3, 4], y: [5, 6, 7, 8]}
defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 0.5], com_height: 0.29}
steps:
  - {foot: L, target: [0.05, 0.05, 0.0]}
  - {foot: S, target: [0.05, 0.0], T: 0.2, beta: 1.5, alpha: [0, 0], weights: {y: [1, 1, 1, 1]}}
)", "inline.yaml");
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[0].foot, StepFoot::Left);
  EXPECT_DOUBLE_EQ(s.steps[0].T, 0.7);
  EXPECT_DOUBLE_EQ(s.steps[0].alpha.y(), 0.5);
  EXPECT_DOUBLE_EQ(s.steps[0].weights[1].q3, 7.0);
  EXPECT_EQ(s.steps[1].foot, StepFoot::Stay);
  EXPECT_DOUBLE_EQ(s.steps[1].T, 0.2);
  EXPECT_DOUBLE_EQ(s.steps[1].beta, 1.5);
  EXPECT_DOUBLE_EQ(s.steps[1].weights[0].q1, 1.0);  // x kept from the defaults
  EXPECT_DOUBLE_EQ(s.steps[1].weights[1].q4, 1.0);  // y overridden
  EXPECT_DOUBLE_EQ(s.steps[1].target.z(), 0.0);
  EXPECT_DOUBLE_EQ(s.initial.com.position.z(), 0.3);
}

struct BadFile {
  std::string name;
  std::string text;
  std::string where;  // "line: key" that the message must hold after the file name
  std::string why;    // part of the reason
};

void PrintTo(const BadFile& f, std::ostream* os) { *os << f.name; }

// A valid file, line by line, so each bad case changes one line and knows its number.
const char* kLines[] = {
    "name: bad",                                                                         // 1
    "initial:",                                                                          // 2
    "  right_foot: [0.0, -0.047, 0.0]",                                                  // 3
    "  left_foot: [0.0, 0.047, 0.0]",                                                    // 4
    "  com: [0.0, 0.0, 0.29]",                                                           // 5
    "weights:",                                                                          // 6
    "  x: [16, 0.1, 2, 18]",                                                             // 7
    "  y: [20, 0.12, 1, 20]",                                                            // 8
    "defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}",    // 9
    "steps:",                                                                            // 10
    "  - {foot: L, target: [0.05, 0.047, 0.0]}",                                         // 11
    "  - {foot: S, target: [0.05, 0.0], alpha: [0.0, 0.0]}",                             // 12
};

std::string with_line(int line, const std::string& replacement) {
  std::string text;
  for (int i = 1; i <= 12; ++i) text += (i == line ? replacement : std::string(kLines[i - 1])) + "\n";
  return text;
}

std::string lines(int from, int to) {
  std::string text;
  for (int i = from; i <= to; ++i) text += std::string(kLines[i - 1]) + "\n";
  return text;
}

std::vector<BadFile> bad_files() {
  return {
      {"unknown_top_key", with_line(1, "name: bad\nnmae: typo"), "2: nmae", "unknown key"},
      {"unknown_step_key", with_line(11, "  - {foot: L, target: [0.05, 0.047, 0.0], Tt: 0.5}"),
       "11: steps[0].Tt", "unknown key"},
      {"missing_target", with_line(11, "  - {foot: L}"), "11: steps[0].target", "missing"},
      {"bad_foot", with_line(11, "  - {foot: X, target: [0.05, 0.047, 0.0]}"), "11: steps[0].foot",
       "must be L, R or S"},
      {"lowercase_foot", with_line(11, "  - {foot: l, target: [0.05, 0.047, 0.0]}"),
       "11: steps[0].foot", "must be L, R or S"},
      {"T_zero", with_line(9, "defaults: {T: 0, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}"),
       "9: defaults.T", "must be > 0"},
      {"T_negative_step", with_line(12, "  - {foot: S, target: [0.05, 0.0], T: -0.2}"), "12: steps[1].T",
       "must be > 0"},
      {"beta_zero", with_line(9, "defaults: {T: 0.7, beta: 0, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}"),
       "9: defaults.beta", "must be > 0"},
      {"beta_negative_step", with_line(11, "  - {foot: L, target: [0.05, 0.047, 0.0], beta: -1}"),
       "11: steps[0].beta", "must be > 0"},
      {"weights_three", with_line(7, "  x: [16, 0.1, 2]"), "7: weights.x", "list of 4 numbers"},
      {"weights_negative", with_line(8, "  y: [20, -0.12, 1, 20]"), "8: weights.y", "four numbers > 0"},
      {"weights_zero", with_line(8, "  y: [20, 0.12, 0, 20]"), "8: weights.y", "four numbers > 0"},
      {"weights_text", with_line(7, "  x: [16, a, 2, 18]"), "7: weights.x[1]", "must be a number"},
      {"weights_step_override", with_line(11, "  - {foot: L, target: [0.05, 0.047, 0.0], weights: {x: [1, 2]}}"),
       "11: steps[0].weights.x", "list of 4 numbers"},
      {"weights_missing_axis", with_line(8, ""), "7: weights.y", "missing"},
      {"com_two", with_line(5, "  com: [0.0, 0.29]"), "5: initial.com", "list of 3 numbers"},
      {"com_below_ground", with_line(5, "  com: [0.0, 0.0, -0.1]"), "5: initial.com", "above the ground"},
      {"foot_four", with_line(3, "  right_foot: [0.0, -0.047, 0.0, 1.0]"), "3: initial.right_foot",
       "list of 3 numbers"},
      {"target_two_for_step", with_line(11, "  - {foot: L, target: [0.05, 0.047]}"), "11: steps[0].target",
       "list of 3 numbers"},
      {"target_four_for_stay", with_line(12, "  - {foot: S, target: [0.05, 0.0, 0.0, 0.0]}"),
       "12: steps[1].target", "horizontal COM target"},
      {"alpha_one", with_line(12, "  - {foot: S, target: [0.05, 0.0], alpha: [0.0]}"), "12: steps[1].alpha",
       "list of 2 numbers"},
      {"alpha_negative", with_line(12, "  - {foot: S, target: [0.05, 0.0], alpha: [-1.0, 0.0]}"),
       "12: steps[1].alpha", ">= 0"},
      {"lift_negative", with_line(11, "  - {foot: L, target: [0.05, 0.047, 0.0], lift: -0.01}"),
       "11: steps[0].lift", ">= 0"},
      {"defaults_missing_key", with_line(9, "defaults: {T: 0.7, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0]}"),
       "9: defaults.com_height", "missing"},
      {"not_a_number", with_line(9, "defaults: {T: fast, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}"),
       "9: defaults.T", "must be a number"},
      {"nan", with_line(9, "defaults: {T: .nan, beta: 0.5, lift: 0.02, alpha: [1.0, 1.0], com_height: 0.29}"),
       "9: defaults.T", "finite"},
      {"duplicate_key", with_line(1, "name: bad\nname: again"), "2: name", "given twice"},
      {"no_steps", lines(1, 9) + "steps: []\n", "10: steps", "non-empty list"},
      {"missing_initial", lines(1, 1) + lines(6, 12), "1: initial", "missing"},
      {"not_yaml", "name: [unclosed\n", "2: (file)", "not valid YAML"},
      {"not_a_map", "- 1\n- 2\n", "1: (file)", "must be a YAML map"},
  };
}

class ScenarioFileBad : public ::testing::TestWithParam<BadFile> {};

TEST_P(ScenarioFileBad, IsRefusedWithFileLineKeyAndNothingIsWritten) {
  const BadFile& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("pedilab-bad-" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "scenario.yaml";
  { std::ofstream(file) << c.text; }
  const fs::path out = dir / "out";
  const auto r = test::run_pedilab({"plan", file.string(), "--planner", "bcr", "--out", out.string()}, "");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":" + c.where + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.why), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  std::size_t leftovers = 0;
  for (const auto& e : fs::directory_iterator(dir)) leftovers += e.path() != file ? 1 : 0;
  EXPECT_EQ(leftovers, 0u) << "something was written beside the scenario";
  fs::remove_all(dir);
}

std::string bad_file_name(const ::testing::TestParamInfo<BadFile>& param_info) {
  return param_info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Table, ScenarioFileBad, ::testing::ValuesIn(bad_files()), bad_file_name);

TEST(ScenarioFile, MissingFileIsRefused) {
  const fs::path out = fs::temp_directory_path() / "pedilab-missing-out";
  fs::remove_all(out);
  const auto r = test::run_pedilab({"plan", "no-such-file.yaml", "--out", out.string()}, "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-file.yaml:0: (file): cannot be read"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace pedilab
