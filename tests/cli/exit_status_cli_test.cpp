// Every command of the real executable against a table of bad inputs: missing, unreadable and
// malformed files of every kind (scenario, experiment, robot.yaml, planner options, solve's JSON),
// a robot.yaml naming an absent body, bad URDFs (a revolute joint without <limit>, no link for
// robot.yaml's foot, malformed XML, a xacro file), settings the model cannot give (a joint without a
// torque limit and no rated_torque, a timestep that does not divide the control period, soles whose
// friction differs or is none), an option out of range, an output folder that cannot be created,
// CLI11's usage errors. Each must end with its exit status (2: refused input) and exactly one line
// on stderr, never in std::terminate or a signal.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/skip_unless_built.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

struct BadCall {
  std::string name;
  std::vector<std::string> args;  // {D}: the folder of the prepared files; {S}: a good scenario
  std::string input;              // stdin
  int status = 2;
  bool unreadable = false;        // relies on chmod 000 (skipped as root, who reads anyway)
  bool one_line = true;
  std::vector<std::string> mentions = {};  // what the line must name (the file, the element)
  bool robot_layer = false;       // needs the robot layer: the model behind robot.yaml, the driver
};

void PrintTo(const BadCall& c, std::ostream* os) { *os << c.name; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

class BadInputs : public ::testing::TestWithParam<BadCall> {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pedilab-bad-inputs-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path good_scenario = test::scenario_folder() / "walk-forward.yaml";
    write(dir_ / "bad-scenario.yaml", "name: broken\nsteps: [{foot: L, target: [0.05\n");
    write(dir_ / "wrong-scenario.yaml", "name: wrong\nstepz: []\n");
    fs::copy_file(good_scenario, dir_ / "locked-scenario.yaml");
    write(dir_ / "bad-experiment.yaml", "name: broken\nplanners: [bcr\n");
    fs::copy_file(good_scenario, dir_ / "locked-experiment.yaml");
    write(dir_ / "bad-robot.yaml", "model: ut-mu2.xml\ntrunk: [body\n");
    fs::copy_file(test::robot_yaml(), dir_ / "locked-robot.yaml");
    fs::create_directories(dir_ / "absent-body");
    std::string robot = test::read_file(test::robot_yaml());
    robot = replace_all(robot, "body: left_foot", "body: no_such_foot");
    write(dir_ / "absent-body" / "robot.yaml", robot);
    fs::copy_file(fs::path(test::robot_yaml()).parent_path() / "ut-mu2.xml", dir_ / "absent-body" / "ut-mu2.xml");
    // MJCF actuators the driver refuses: a joint without one, a velocity servo.
    const std::string mjcf = test::read_file(fs::path(test::robot_yaml()).parent_path() / "ut-mu2.xml");
    const std::string knee_motor = R"(<motor name="left_knee_flexion" joint="left_knee_flexion")";
    const std::size_t motor = mjcf.find(knee_motor);
    const std::size_t motor_end = mjcf.find("/>", motor) + 2;
    const auto mjcf_robot = [&](const std::string& name, const std::string& text) {
      fs::create_directories(dir_ / name);
      write(dir_ / name / "ut-mu2.xml", text);
      write(dir_ / name / "robot.yaml", test::read_file(test::robot_yaml()));
    };
    mjcf_robot("no-actuator", mjcf.substr(0, motor) + mjcf.substr(motor_end));
    mjcf_robot("velocity-servo", mjcf.substr(0, motor) +
                                     R"(<velocity name="left_knee_flexion" joint="left_knee_flexion" kv="1"/>)" +
                                     mjcf.substr(motor_end));
    // Settings the model cannot give: a knee motor without a limit and no rated_torque, a timestep
    // that does not divide the 1 ms control period, soles whose friction with the floor differs or
    // is none (robot.yaml without the contact keys).
    const auto yaml_without = [&](std::string text, const std::vector<std::string>& keys) {
      for (const std::string& key : keys) {
        const std::size_t at = text.find("\n" + key + ":");
        text.erase(at, text.find('\n', at + 1) - at);
      }
      return text;
    };
    const auto variant = [&](const std::string& name, const std::string& model, const std::string& settings) {
      fs::create_directories(dir_ / name);
      write(dir_ / name / "ut-mu2.xml", model);
      write(dir_ / name / "robot.yaml", settings);
    };
    const std::string shipped = test::read_file(test::robot_yaml());
    variant("no-torque-limit", mjcf.substr(0, motor) + R"(<motor name="left_knee_flexion" joint="left_knee_flexion"/>)" +
                                   mjcf.substr(motor_end),
            yaml_without(shipped, {"rated_torque"}));
    variant("odd-timestep", mjcf, yaml_without(replace_all(shipped, "  timestep: 0.0005 ", "  timestep: 0.0003 "),
                                               {"  substeps"}));
    const std::string no_contact = yaml_without(shipped, {"  friction", "  torsional_friction", "  contact_time_constant"});
    const auto with_geoms = [&](const std::string& sole, const std::string& floor) {
      return replace_all(replace_all(mjcf, "<geom name=\"left_sole\"", "<geom name=\"left_sole\" " + sole),
                         "<geom name=\"floor\"", "<geom name=\"floor\" " + floor);
    };
    variant("soles-differ", with_geoms(R"(friction="0.8 0.005 0.0001")", R"(friction="0.5 0.005 0.0001")"), no_contact);
    variant("frictionless", replace_all(with_geoms(R"(condim="1")", R"(condim="1")"), "<geom name=\"right_sole\"",
                                        "<geom name=\"right_sole\" condim=\"1\""),
            no_contact);
    // URDF robots: the shipped robot (extends) from a broken copy of the shipped URDF.
    const std::string urdf = test::read_file(fs::path(test::robot_yaml()).parent_path() / "ut-mu2.urdf");
    const auto urdf_robot = [&](const std::string& name, const std::string& text) {
      write(dir_ / (name + ".urdf"), text);
      write(dir_ / (name + ".yaml"), "extends: " + test::robot_yaml() + "\nmodel: " + name + ".urdf\n");
    };
    const std::size_t limit = urdf.find("<limit ");
    urdf_robot("urdf-no-limit", urdf.substr(0, limit) + urdf.substr(urdf.find("/>", limit) + 2));
    urdf_robot("urdf-no-foot", replace_all(urdf, "\"left_foot\"", "\"left_toe\""));
    urdf_robot("urdf-malformed", urdf.substr(0, urdf.size() / 2));
    // A xacro file (by its extension), and a URDF that still uses xacro.
    write(dir_ / "robot.urdf.xacro", urdf);
    write(dir_ / "urdf-xacro-file.yaml", "extends: " + test::robot_yaml() + "\nmodel: robot.urdf.xacro\n");
    urdf_robot("urdf-uses-xacro", replace_all(urdf, "<robot name=\"ut-mu2\">",
                                              "<robot name=\"ut-mu2\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"));
    write(dir_ / "bad-options.yaml", "weights.x.q1: [1, 2\n");
    write(dir_ / "range-options.yaml", "weights.x.q1: -5\n");
    write(dir_ / "locked-options.yaml", "weights.x.q1: 5\n");
    write(dir_ / "a-file", "not a folder\n");
    const std::string tiny = "name: tiny\nplanners: [bcr]\nscenarios: [" + good_scenario.string() + "]\nstages: [lipm]\n";
    write(dir_ / "experiment-bad-robot.yaml", tiny + "robot: bad-robot.yaml\n");
    write(dir_ / "experiment-absent-body.yaml", tiny + "robot: absent-body/robot.yaml\n");
    write(dir_ / "experiment-bad-scenario.yaml",
          "name: tiny\nplanners: [bcr]\nscenarios: [bad-scenario.yaml]\nstages: [lipm]\n");
    write(dir_ / "experiment-range.yaml",
          "name: tiny\nplanners: [{name: b, planner: bcr, options: {weights.x.q1: -5}}]\nscenarios: [" +
              good_scenario.string() + "]\nstages: [lipm]\n");
    write(dir_ / "good-experiment.yaml", tiny);
    for (const char* f : {"locked-scenario.yaml", "locked-experiment.yaml", "locked-robot.yaml", "locked-options.yaml"}) {
      fs::permissions(dir_ / f, fs::perms::none);
    }
  }
  static void TearDownTestSuite() {
    for (const char* f : {"locked-scenario.yaml", "locked-experiment.yaml", "locked-robot.yaml", "locked-options.yaml"}) {
      std::error_code ignored;
      fs::permissions(dir_ / f, fs::perms::owner_all, ignored);
    }
    fs::remove_all(dir_);
  }
  static fs::path dir_;
};

fs::path BadInputs::dir_;

TEST_P(BadInputs, ExitWithTheirStatusAndOneLine) {
  const BadCall& c = GetParam();
  if (c.unreadable && ::geteuid() == 0) GTEST_SKIP() << "running as root: chmod 000 does not deny reading";
  if (c.robot_layer) PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT();
  const std::string scenario = (test::scenario_folder() / "walk-forward.yaml").string();
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(replace_all(replace_all(a, "{D}", dir_.string()), "{S}", scenario));
  const auto r = test::run_pedilab(args, c.input);
  EXPECT_EQ(r.exit_code, c.status) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  if (c.one_line) {
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("pedilab", 0), 0u) << "the line names the program: " << r.err;
  } else {
    EXPECT_FALSE(r.err.empty());
  }
  for (const std::string& m : c.mentions) {
    const std::string mention = replace_all(m, "{D}", dir_.string());
    EXPECT_NE(r.err.find(mention), std::string::npos) << mention << " in " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing is written for refused input";
  EXPECT_FALSE(fs::exists(dir_ / "a-file" / "out"));
}

std::vector<BadCall> bad_calls() {
  const std::string out = "{D}/out";
  const std::vector<std::string> plan = {"plan", "--no-plots", "--out", out};
  const std::vector<std::string> drive = {"drive", "--no-plots", "--out", out};
  const auto with = [](std::vector<std::string> base, std::initializer_list<std::string> extra) {
    base.insert(base.end(), extra);
    return base;
  };
  std::vector<BadCall> calls = {
      // pedilab plan
      {"PlanMissingScenario", with(plan, {"{D}/none.yaml"}), "", 2},
      {"PlanUnreadableScenario", with(plan, {"{D}/locked-scenario.yaml"}), "", 2, true},
      {"PlanScenarioIsAFolder", with(plan, {"{D}"}), "", 2},
      {"PlanMalformedScenario", with(plan, {"{D}/bad-scenario.yaml"}), "", 2},
      {"PlanScenarioWithUnknownKey", with(plan, {"{D}/wrong-scenario.yaml"}), "", 2},
      {"PlanMissingRobot", with(plan, {"{S}", "--robot", "{D}/none.yaml"}), "", 2},
      {"PlanUnreadableRobot", with(plan, {"{S}", "--robot", "{D}/locked-robot.yaml"}), "", 2, true},
      {"PlanMalformedRobot", with(plan, {"{S}", "--robot", "{D}/bad-robot.yaml"}), "", 2},
      {"PlanRobotNamingAnAbsentBody", with(plan, {"{S}", "--robot", "{D}/absent-body/robot.yaml"}), "", 2},
      {"PlanUrdfRevoluteWithoutLimit", with(plan, {"{S}", "--robot", "{D}/urdf-no-limit.yaml"}), "", 2, false, true,
       {"urdf-no-limit.urdf", "left_shoulder_flexion", "limits"}},
      {"PlanUrdfWithoutTheFootLink", with(plan, {"{S}", "--robot", "{D}/urdf-no-foot.yaml"}), "", 2, false, true,
       {"urdf-no-foot.urdf", "feet.left.body", "no link 'left_foot'"}},
      {"PlanMalformedUrdf", with(plan, {"{S}", "--robot", "{D}/urdf-malformed.yaml"}), "", 2, false, true,
       {"urdf-malformed.urdf"}},
      {"PlanUrdfXacroFile", with(plan, {"{S}", "--robot", "{D}/urdf-xacro-file.yaml"}), "", 2, false, true,
       {"robot.urdf.xacro is a xacro file: run xacro first"}},
      {"PlanUrdfUsingXacro", with(plan, {"{S}", "--robot", "{D}/urdf-uses-xacro.yaml"}), "", 2, false, true,
       {"urdf-uses-xacro.urdf uses xacro", "run xacro first"}},
      {"PlanPackagePathNotAFolder", with(plan, {"{S}", "--package-path", "{D}/none"}), "", 2, false, true,
       {"pedilab plan: --package-path", "{D}/none"}},
      {"PlanRobotJointWithoutTorqueLimit", with(plan, {"{S}", "--robot", "{D}/no-torque-limit/robot.yaml"}), "", 2,
       false, true, {"no-torque-limit/robot.yaml:0: rated_torque: missing", "left_knee_flexion"}},
      {"PlanMissingOptionsFile", with(plan, {"{S}", "--planner-options", "{D}/none.yaml"}), "", 2},
      {"PlanUnreadableOptionsFile", with(plan, {"{S}", "--planner-options", "{D}/locked-options.yaml"}), "", 2, true},
      {"PlanMalformedOptionsFile", with(plan, {"{S}", "--planner-options", "{D}/bad-options.yaml"}), "", 2},
      {"PlanOptionsFileOutOfRange", with(plan, {"{S}", "--planner-options", "{D}/range-options.yaml"}), "", 2},
      {"PlanOptionOutOfRange", with(plan, {"{S}", "--option", "weights.x.q1=-5"}), "", 2},
      {"PlanUnknownOption", with(plan, {"{S}", "--option", "nope=1"}), "", 2},
      {"PlanUnknownPlanner", with(plan, {"{S}", "--planner", "nope"}), "", 2},
      {"PlanOutUnderAFile", {"plan", "--no-plots", "{S}", "--out", "{D}/a-file/out"}, "", 2},
      {"PlanOutIsAFile", {"plan", "--no-plots", "{S}", "--out", "{D}/a-file"}, "", 2},
      // pedilab drive
      {"DriveMissingScenario", with(drive, {"{D}/none.yaml"}), "", 2},
      {"DriveUnreadableScenario", with(drive, {"{D}/locked-scenario.yaml"}), "", 2, true},
      {"DriveMalformedScenario", with(drive, {"{D}/bad-scenario.yaml"}), "", 2},
      {"DriveMalformedRobot", with(drive, {"{S}", "--robot", "{D}/bad-robot.yaml"}), "", 2},
      {"DriveUnreadableRobot", with(drive, {"{S}", "--robot", "{D}/locked-robot.yaml"}), "", 2, true},
      {"DriveRobotNamingAnAbsentBody", with(drive, {"{S}", "--robot", "{D}/absent-body/robot.yaml"}), "", 2},
      {"DriveUrdfRevoluteWithoutLimit", with(drive, {"{S}", "--robot", "{D}/urdf-no-limit.yaml"}), "", 2, false, true,
       {"urdf-no-limit.urdf", "left_shoulder_flexion", "limits"}},
      {"DriveMalformedUrdf", with(drive, {"{S}", "--robot", "{D}/urdf-malformed.yaml"}), "", 2, false, true,
       {"urdf-malformed.urdf"}},
      {"DriveUrdfXacroFile", with(drive, {"{S}", "--robot", "{D}/urdf-xacro-file.yaml"}), "", 2, false, true,
       {"run xacro first"}},
      {"DriveJointWithoutActuator", with(drive, {"{S}", "--robot", "{D}/no-actuator/robot.yaml"}), "", 2, false, true,
       {"ut-mu2.xml", "left_knee_flexion", "no actuator"}},
      {"DriveVelocityServo", with(drive, {"{S}", "--robot", "{D}/velocity-servo/robot.yaml"}), "", 2, false, true,
       {"ut-mu2.xml", "left_knee_flexion"}},
      {"DriveRobotJointWithoutTorqueLimit", with(drive, {"{S}", "--robot", "{D}/no-torque-limit/robot.yaml"}), "", 2,
       false, true, {"rated_torque: missing", "left_knee_flexion"}},
      {"DriveTimestepNotDividingThePeriod", with(drive, {"{S}", "--robot", "{D}/odd-timestep/robot.yaml"}), "", 2, false,
       true, {"odd-timestep/robot.yaml:", ": driver.timestep: 0.0003 s does not divide"}},
      {"DriveSolesWhoseFrictionDiffers", with(drive, {"{S}", "--robot", "{D}/soles-differ/robot.yaml"}), "", 2, false,
       true, {"soles-differ/robot.yaml:0: driver.friction: missing", "differ (left_sole: 0.8, right_sole: 1)"}},
      {"DriveFrictionlessSoles", with(drive, {"{S}", "--robot", "{D}/frictionless/robot.yaml"}), "", 2, false, true,
       {"frictionless/robot.yaml:0: driver.friction: missing", "frictionless (condim 1"}},
      {"DriveMalformedOptionsFile", with(drive, {"{S}", "--planner-options", "{D}/bad-options.yaml"}), "", 2},
      {"DriveOptionOutOfRange", with(drive, {"{S}", "--option", "weights.x.q1=-5"}), "", 2},
      {"DriveBadPush", with(drive, {"{S}", "--push", "1,2,x,0.1"}), "", 2},
      {"DriveReplanBlendOutOfRange", with(drive, {"{S}", "--mode", "online", "--replan-blend", "3"}), "", 2, false, true,
       {"--replan-blend", "[0, 2]"}},
      {"DriveReplanBlendInPlayback", with(drive, {"{S}", "--replan-blend", "0.2"}), "", 2, false, true,
       {"--replan-blend", "playback"}},
      {"DriveOutUnderAFile", {"drive", "--no-plots", "{S}", "--out", "{D}/a-file/out"}, "", 2},
      // pedilab run
      {"RunMissingExperiment", {"run", "{D}/none.yaml", "--out", out}, "", 2},
      {"RunUnreadableExperiment", {"run", "{D}/locked-experiment.yaml", "--out", out}, "", 2, true},
      {"RunMalformedExperiment", {"run", "{D}/bad-experiment.yaml", "--out", out}, "", 2},
      {"RunMalformedScenario", {"run", "{D}/experiment-bad-scenario.yaml", "--out", out}, "", 2},
      {"RunMalformedRobot", {"run", "{D}/experiment-bad-robot.yaml", "--out", out}, "", 2},
      {"RunRobotNamingAnAbsentBody", {"run", "{D}/experiment-absent-body.yaml", "--out", out}, "", 2},
      {"RunOptionOutOfRange", {"run", "{D}/experiment-range.yaml", "--out", out}, "", 2},
      {"RunOutUnderAFile", {"run", "{D}/good-experiment.yaml", "--out", "{D}/a-file/out"}, "", 2},
      // pedilab solve
      {"SolveMalformedJson", {"solve"}, "{\"omega\": 5.8,", 2},
      {"SolveNotAnObject", {"solve"}, "[1, 2, 3]", 2},
      {"SolveEmptyInput", {"solve"}, "", 2},
      {"SolveUnknownSolver", {"solve", "--planner", "nope"}, "{}", 2},
      // CLI11's usage errors, each on one line naming the command
      {"NoCommand", {}, "", 2, false, true, {"pedilab: A subcommand is required (pedilab --help)"}},
      {"UnknownCommand", {"nope"}, "", 2, false, true, {"pedilab: unknown command 'nope' (commands: solve, list"}},
      {"UnknownFlag", {"list", "--nope"}, "", 2, false, true, {"pedilab list: ", "--nope"}},
      {"MissingOut", {"plan", "{S}"}, "", 2, false, true, {"pedilab plan: --out is required"}},
      {"NotANumber", with(plan, {"{S}", "--dt", "x"}), "", 2, false, true, {"pedilab plan: ", "--dt"}},
      {"RunMissingValue", {"run", "{D}/good-experiment.yaml", "--out"}, "", 2, false, true, {"pedilab run: ", "--out"}},
  };
  // Refused by the robot layer: the MJCF or URDF a robot.yaml names, checked when loaded, and
  // everything `drive` reads (a build without the layer refuses `drive` as a whole).
  for (BadCall& c : calls) {
    c.robot_layer = (!c.args.empty() && c.args.front() == "drive") || c.name.find("AbsentBody") != std::string::npos ||
                    c.name.find("Urdf") != std::string::npos || c.name.find("TorqueLimit") != std::string::npos;
  }
  return calls;
}

std::string case_name(const ::testing::TestParamInfo<BadCall>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(EveryCommand, BadInputs, ::testing::ValuesIn(bad_calls()), case_name);

}  // namespace
}  // namespace pedilab
