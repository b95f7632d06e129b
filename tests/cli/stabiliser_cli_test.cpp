// The stabilisers at the command line: `pedilab list` (text, --options, --json) lists them with
// their traits and options; a drive's stabiliser is --stabiliser's, else the robot's (robot.yaml
// `stabiliser:`), else none, and its options are the registered defaults, robot.yaml's for the
// same stabiliser, then --stabiliser-option's; bad input (an unknown stabiliser or option, a value
// out of range, in robot.yaml or on the command line) exits 2 with one line naming the file:line
// and key, or the flag, and nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config/robot_settings.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/registry/stabiliser_options.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The shipped robot.yaml with `section` appended (its model by absolute path), and the line the
// section starts at.
struct RobotFile {
  fs::path path;
  int first_line = 0;
};

RobotFile robot_with(const fs::path& dir, const std::string& name, const std::string& section) {
  std::string text = test::read_file(test::robot_yaml());
  const std::string model = "model: ut-mu2.xml";
  text.replace(text.find(model), model.size(),
               "model: " + (fs::path(test::robot_yaml()).parent_path() / "ut-mu2.xml").string());
  if (!text.ends_with("\n")) text += "\n";
  RobotFile f{dir / (name + ".yaml"), static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1};
  std::ofstream(f.path) << text << section;
  return f;
}

class StabiliserCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pedilab-stabiliser-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // `pedilab drive` of the forward walk into a fresh folder: its metrics.json (empty on failure).
  static nlohmann::json drive(const std::vector<std::string>& extra) {
    const fs::path out = dir_ / ("drive-" + std::to_string(drives_++));
    std::vector<std::string> args{"drive", (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                  "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return {};
    return nlohmann::json::parse(test::read_file(out / "metrics.json"));
  }

  static fs::path dir_;
  static int drives_;
};

fs::path StabiliserCli::dir_;
int StabiliserCli::drives_ = 0;

TEST_F(StabiliserCli, ListShowsTheStabilisersWithTraitsAndOptions) {
  const auto text = test::run_pedilab({"list"}, "");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("stabilisers (pedilab drive --stabiliser NAME"));
  EXPECT_THAT(text.out, HasSubstr("dcm-tracking"));
  EXPECT_THAT(text.out, HasSubstr("open loop"));
  const auto options = test::run_pedilab({"list", "--options"}, "");
  ASSERT_EQ(options.exit_code, 0) << options.err;
  EXPECT_THAT(options.out, HasSubstr("dcm_gain"));

  const auto json = test::run_pedilab({"list", "--json"}, "");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json listed = nlohmann::json::parse(json.out);
  for (const char* key : {"interval_solvers", "planners", "stabilisers"}) EXPECT_TRUE(listed.contains(key)) << key;
  std::vector<std::string> names;
  for (const nlohmann::json& e : listed["stabilisers"]) {
    names.push_back(e["name"]);
    EXPECT_TRUE(e["description"].is_string());
    EXPECT_TRUE(e["traits"]["reference"].is_string());
    EXPECT_TRUE(e["traits"]["feedback"].is_boolean());
    EXPECT_EQ(e["traits"]["feedback"].get<bool>(), e["name"] != "none") << e["name"];
    for (const nlohmann::json& o : e["options"]) {
      for (const char* key : {"key", "kind", "default", "range", "unit", "doc"}) EXPECT_TRUE(o.contains(key)) << key;
    }
  }
  EXPECT_THAT(names, ::testing::IsSupersetOf({"none", "dcm-tracking", "com-zmp"}));
  const auto dcm = std::find_if(listed["stabilisers"].begin(), listed["stabilisers"].end(),
                                [](const nlohmann::json& e) { return e["name"] == "dcm-tracking"; });
  ASSERT_NE(dcm, listed["stabilisers"].end());
  EXPECT_FALSE((*dcm)["options"].empty());
}

TEST_F(StabiliserCli, TheOptionsAreTheDefaultsThenTheRobotsForThatStabiliserThenTheChoices) {
  const RobotFile robot = robot_with(dir_, "dcm-robot", "stabiliser:\n  kind: dcm-tracking\n  options: {dcm_gain: 3}\n");
  const RobotSettings settings = load_robot_settings(robot.path);
  const Registries& registries = default_registries();
  // No name: the robot's stabiliser with its options.
  ResolvedStabiliser r = resolve_stabiliser({}, settings, registries);
  EXPECT_EQ(r.entry->name, "dcm-tracking");
  EXPECT_EQ(r.options.at("dcm_gain"), 3.0);
  // An assignment on top, then a value on top of that.
  r = resolve_stabiliser({"dcm-tracking", {"dcm_gain=4", "dcm_integral_gain=0.5"}, {}}, settings, registries);
  EXPECT_EQ(r.options.at("dcm_gain"), 4.0);
  EXPECT_EQ(r.options.at("dcm_integral_gain"), 0.5);
  r = resolve_stabiliser({"dcm-tracking", {"dcm_gain=4"}, OptionValues({{"dcm_gain", 5.0}})}, settings, registries);
  EXPECT_EQ(r.options.at("dcm_gain"), 5.0);
  // Another stabiliser gets none of the robot's options; none is explicitly open loop.
  const auto& com_zmp = registries.stabilisers.at("com-zmp");
  r = resolve_stabiliser({"com-zmp", {}, {}}, settings, registries);
  EXPECT_EQ(r.options, com_zmp.options.defaults());
  r = resolve_stabiliser({"none", {}, {}}, settings, registries);
  EXPECT_EQ(r.entry->name, "none");
  // A robot that names no stabiliser is driven by none.
  const RobotSettings shipped = load_robot_settings(test::robot_yaml());
  EXPECT_FALSE(shipped.stabiliser.has_value());
  EXPECT_EQ(resolve_stabiliser({}, shipped, registries).entry->name, "none");
  EXPECT_EQ(default_stabiliser(shipped), "none");
}

TEST_F(StabiliserCli, DriveUsesTheRobotsStabiliserUnlessOneIsNamed) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const RobotFile robot =
      robot_with(dir_, "dcm-robot-drive", "stabiliser:\n  kind: dcm-tracking\n  options: {dcm_gain: 3}\n");
  const nlohmann::json by_robot = drive({"--robot", robot.path.string(), "--stabiliser-option", "dcm_integral_gain=0.5"});
  ASSERT_FALSE(by_robot.empty());
  EXPECT_EQ(by_robot["schema_version"], 6);  // metrics 6: the task error
  EXPECT_EQ(by_robot["stabiliser"], "dcm-tracking");
  EXPECT_EQ(by_robot["stabiliser_options"]["dcm_gain"], 3.0);
  EXPECT_EQ(by_robot["stabiliser_options"]["dcm_integral_gain"], 0.5);
  const nlohmann::json open_loop = drive({"--robot", robot.path.string(), "--stabiliser", "none"});
  ASSERT_FALSE(open_loop.empty());
  EXPECT_EQ(open_loop["stabiliser"], "none");
  EXPECT_TRUE(open_loop["stabiliser_options"].empty());
  const nlohmann::json shipped = drive({});
  ASSERT_FALSE(shipped.empty());
  EXPECT_EQ(shipped["stabiliser"], "none") << "the shipped robot names no stabiliser";
}

struct Refusal {
  std::vector<std::string> args;
  std::string robot_section;  // appended to the shipped robot.yaml (used when not empty)
  int line_offset = 0;         // the line named: the section's first line + this
  std::string words;           // after "file:line: " when robot_section is given
};

TEST_F(StabiliserCli, BadInputExitsTwoWithOneLineNamingThePlaceAndKey) {
  PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();  // without it `pedilab drive` is refused before anything is read
  const std::vector<Refusal> refusals{
      {{"--stabiliser", "nope"}, "", 0, "--stabiliser: unknown stabiliser 'nope' (known: none, dcm-tracking, com-zmp"},
      {{"--stabiliser", "dcm-tracking", "--stabiliser-option", "nope=1"}, "", 0,
       "--stabiliser-option: nope: unknown option"},
      {{"--stabiliser", "dcm-tracking", "--stabiliser-option", "dcm_gain=1e9"}, "", 0,
       "--stabiliser-option: dcm_gain:"},
      {{"--stabiliser", "dcm-tracking", "--stabiliser-option", "dcm_gain"}, "", 0,
       "--stabiliser-option: dcm_gain: must be key=value"},
      {{}, "stabiliser:\n  kind: nope\n", 1, "stabiliser.kind: unknown stabiliser 'nope'"},
      {{}, "stabiliser:\n  kind: dcm-tracking\n  options:\n    dcm_gain: 0.5\n", 3, "stabiliser.options.dcm_gain:"},
      {{}, "stabiliser:\n  kind: dcm-tracking\n  options:\n    gain: 2\n", 3, "stabiliser.options.gain: unknown option"},
      {{}, "stabiliser:\n  kind: dcm-tracking\n  gains: {}\n", 2, "stabiliser.gains: unknown key"},
      {{"--stabiliser", "none"}, "stabiliser:\n  kind: nope\n", 1, "stabiliser.kind: unknown stabiliser 'nope'"},
  };
  int i = 0;
  for (const Refusal& c : refusals) {
    const fs::path out = dir_ / "refused";
    std::vector<std::string> args{"drive", (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                  "--out", out.string()};
    std::string expected = c.words;
    if (!c.robot_section.empty()) {
      const RobotFile robot = robot_with(dir_, "bad-robot-" + std::to_string(i), c.robot_section);
      args.insert(args.end(), {"--robot", robot.path.string()});
      expected = robot.path.string() + ":" + std::to_string(robot.first_line + c.line_offset) + ": " + c.words;
    }
    args.insert(args.end(), c.args.begin(), c.args.end());
    ++i;
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("pedilab drive: ", 0), 0u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_FALSE(fs::exists(out)) << "nothing is written for refused input";
  }
}

}  // namespace
}  // namespace pedilab
