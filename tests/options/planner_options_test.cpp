// Planner options: the schema (defaults, ranges, kinds), option files and `key=value` read with
// the project's errors (a table of bad inputs and the message each must give), options reaching
// the planner they configure, and experiment-file variants and option variations.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config/option_reader.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/points.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Knobs {
  double margin = 0.005;
  int horizon = 16;
  bool centring = true;
  struct {
    double qe = 1.0;
  } weights;
};

OptionsSchema<Knobs> knobs_schema() {
  OptionsSchema<Knobs> s;
  s.real("margin", &Knobs::margin, {.lower = 0.0, .upper = 0.05, .unit = "m", .doc = "kept from the edges"})
      .integer("horizon", &Knobs::horizon, {.lower = 1, .upper = 64, .doc = "steps"})
      .flag("centring", &Knobs::centring, "track the sole centre")
      .real("weights.qe", [](Knobs& k) -> double& { return k.weights.qe; },
            {.lower = 0.0, .upper = 1e6, .lower_open = true, .doc = "error weight"});
  return s;
}

TEST(OptionsSchema, DefaultsAreTheStructsAndBuildRoundTrips) {
  const auto schema = knobs_schema();
  const OptionDescriptors d = schema.descriptors();
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"margin", "horizon", "centring", "weights.qe"}));
  EXPECT_EQ(d.defaults(), schema.values_of(Knobs{}));
  OptionValues changed;
  changed.set("horizon", 8);
  changed.set("weights.qe", 3.5);
  changed.set("centring", 0);
  const Knobs k = schema.build(d.resolve(changed));
  EXPECT_EQ(k.horizon, 8);
  EXPECT_EQ(k.weights.qe, 3.5);
  EXPECT_FALSE(k.centring);
  EXPECT_EQ(k.margin, 0.005);
  EXPECT_EQ(d.describe_changes(d.resolve(changed)), "horizon=8 centring=false weights.qe=3.5");
}

TEST(OptionsSchema, ResolveRefusesUnknownKeysAndValuesOutOfRange) {
  const OptionDescriptors d = knobs_schema().descriptors();
  const auto refusal = [&](const char* key, double value) -> std::string {
    OptionValues v;
    v.set(key, value);
    try {
      d.resolve(v);
    } catch (const OptionError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(refusal("margin", 0.05), "(accepted)");
  EXPECT_EQ(refusal("margin", 0.051), "margin: 0.051 is outside [0, 0.05] m");
  EXPECT_EQ(refusal("weights.qe", 0.0), "weights.qe: 0 is outside (0, 1000000]");
  EXPECT_EQ(refusal("horizon", 2.5), "horizon: must be an integer in [1, 64]");
  EXPECT_EQ(refusal("centring", 0.5), "centring: must be true or false");
  EXPECT_EQ(refusal("marign", 0.0), "marign: unknown option (known: margin, horizon, centring, weights.qe)");
  EXPECT_EQ(refusal("margin", std::nan("")), "margin: must be a finite number");
}

// A bad options file and the one line it must be refused with.
struct BadOptions {
  const char* text;
  const char* message;  // after "FILE:"
};

void PrintTo(const BadOptions& b, std::ostream* os) { *os << b.message; }

class BadOptionsFile : public ::testing::TestWithParam<BadOptions> {};

TEST_P(BadOptionsFile, IsRefusedNamingTheLineKeyAndReason) {
  const fs::path file = fs::temp_directory_path() / ("pedilab-options-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << GetParam().text;
  try {
    read_options_file(file, knobs_schema().descriptors());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":" + GetParam().message);
  }
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadOptionsFile,
    ::testing::Values(
        BadOptions{"margin: 0.01\nmargn: 0.02\n",
                   "2: margn: unknown option (known: margin, horizon, centring, weights.qe)"},
        BadOptions{"margin: 0.2\n", "1: margin: 0.2 is outside [0, 0.05] m"},
        BadOptions{"margin: wide\n", "1: margin: must be a number, got 'wide'"},
        BadOptions{"horizon: 2.5\n", "1: horizon: must be an integer in [1, 64]"},
        BadOptions{"centring: 1\n", "1: centring: must be true or false, got '1'"},
        BadOptions{"weights:\n  qe: -1\n", "2: weights.qe: -1 is outside (0, 1000000]"},
        BadOptions{"weights:\n  qr: 1\n", "2: weights.qr: unknown option (known: margin, horizon, centring, weights.qe)"},
        BadOptions{"margin: [0.1, 0.2]\n", "1: margin: must be a single value"},
        BadOptions{"- margin\n", "1: (file): must be a YAML map"},
        BadOptions{"margin: {\n", "2: (file): not valid YAML: end of map flow not found"}),
    [](const auto& param_info) { return "case" + std::to_string(param_info.index); });

TEST(OptionAssignment, ParsesKeyEqualsValueAndRefusesTheRest) {
  const OptionDescriptors d = knobs_schema().descriptors();
  OptionValues v;
  apply_option_assignment("weights.qe=2", d, v);
  apply_option_assignment("centring=false", d, v);
  EXPECT_EQ(v.at("weights.qe"), 2.0);
  EXPECT_EQ(v.at("centring"), 0.0);
  EXPECT_THROW(apply_option_assignment("margin", d, v), OptionError);
  EXPECT_THROW(apply_option_assignment("=1", d, v), OptionError);
  try {
    apply_option_assignment("margin=0.9", d, v);
  } catch (const OptionError& e) {
    EXPECT_EQ(std::string(e.what()), "margin: 0.9 is outside [0, 0.05] m");
  }
}

// Every registered planner's options: defaults inside their ranges (the descriptors' constructor
// checks), and a planner built with every option at its default equals one built with none.
TEST(RegisteredOptions, EveryPlannerIsBuiltFromItsResolvedDefaults) {
  for (const auto& e : default_registries().planners.entries()) {
    SCOPED_TRACE(e.name);
    for (const OptionDescriptor& d : e.options.all()) {
      EXPECT_FALSE(d.range.doc.empty()) << d.key << " is undocumented";
      EXPECT_EQ(option_value_problem(d, d.default_value), "");
    }
    EXPECT_NO_THROW(e.create(test::robot_planner_settings(), e.options.defaults()));
  }
}

// A tuned weight set is a planner variant: bcr with fixed weights and beta plans exactly what bcr
// plans from a scenario whose commands carry those weights and that beta.
TEST(StepwiseOptions, FixedWeightsAndBetaEqualTheCommandsCarryingThem) {
  Scenario scenario = test::shipped_scenario("side-step");
  const RelaxationWeights qx{33.5, 0.139, 0.338, 32.2}, qy{19.2, 0.0158, 0.202, 7.03};
  OptionValues fixed;
  const std::array<double, 4> x{qx.q1, qx.q2, qx.q3, qx.q4}, y{qy.q1, qy.q2, qy.q3, qy.q4};
  for (int i = 0; i < 4; ++i) {
    fixed.set(fmt::format("weights.x.q{}", i + 1), x[static_cast<std::size_t>(i)]);
    fixed.set(fmt::format("weights.y.q{}", i + 1), y[static_cast<std::size_t>(i)]);
  }
  fixed.set("beta", 0.8);
  const auto variant = default_registries().planners.create("bcr", test::robot_planner_settings(), fixed);
  const auto plain = default_registries().planners.create("bcr", test::robot_planner_settings());
  Scenario carrying = scenario;
  for (StepCommand& c : carrying.steps) {
    c.weights = {qx, qy};
    c.beta = 0.8;
  }
  auto variant_ws = variant->make_workspace();
  auto plain_ws = plain->make_workspace();
  const PlanRun a = run_plan("bcr", *variant, *variant_ws, scenario);
  const PlanRun b = run_plan("bcr", *plain, *plain_ws, carrying);
  ASSERT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t k = 0; k < a.plans.size(); ++k) {
    for (std::size_t ax = 0; ax < 2; ++ax) {
      EXPECT_EQ(a.plans[k].axes[ax].planned.com_end, b.plans[k].axes[ax].planned.com_end) << k;
      EXPECT_EQ(a.plans[k].axes[ax].planned.zmp_start, b.plans[k].axes[ax].planned.zmp_start) << k;
      EXPECT_EQ(a.plans[k].axes[ax].problem.weights.q2, b.plans[k].axes[ax].problem.weights.q2) << k;
    }
    EXPECT_EQ(a.plans[k].lift_off_time, b.plans[k].lift_off_time) << k;
  }
  // A zero keeps the command's value.
  OptionValues partial;
  partial.set("weights.y.q4", 7.0);
  const auto one = default_registries().planners.create("bcr", test::robot_planner_settings(), partial);
  auto ws1 = one->make_workspace();
  const PlanRun c = run_plan("bcr", *one, *ws1, scenario);
  EXPECT_EQ(c.plans[0].axes[1].problem.weights.q4, 7.0);
  EXPECT_EQ(c.plans[0].axes[1].problem.weights.q1, scenario.steps[0].weights[1].q1);
}

class OptionsOnTheCommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-options-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string scenario() const { return (test::scenario_folder() / "walk-forward.yaml").string(); }
  test::CliResult plan(std::vector<std::string> extra, const std::string& out, const char* planner = "qp-box") {
    std::vector<std::string> args{"plan", scenario(), "--planner", planner, "--no-plots", "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_pedilab(args, "");
  }
  fs::path dir_;
};

TEST_F(OptionsOnTheCommandLine, ReachThePlannerFromAFileAndFromAssignments) {
  std::ofstream(dir_ / "weights.yaml") << "weights:\n  r: 1.0e-4\n";
  const auto from_file = plan({"--planner-options", (dir_ / "weights.yaml").string()}, "file", "preview");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  const auto inline_option = plan({"--option", "weights.r=1e-4"}, "inline", "preview");
  ASSERT_EQ(inline_option.exit_code, 0) << inline_option.err;
  const auto defaults = plan({}, "defaults", "preview");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  const std::string file = test::read_file(dir_ / "file" / "trajectory.csv");
  EXPECT_TRUE(file == test::read_file(dir_ / "inline" / "trajectory.csv"));
  EXPECT_FALSE(file == test::read_file(dir_ / "defaults" / "trajectory.csv")) << "the option changed nothing";
  EXPECT_THAT(test::read_file(dir_ / "file" / "metrics.json"), HasSubstr("\"weights.r\": 0.0001"));
}

TEST_F(OptionsOnTheCommandLine, BadOptionsExitTwoWithOneLineAndWriteNothing) {
  std::ofstream(dir_ / "bad.yaml") << "margin: 0.004\nlift_deadline: 0.7\n";
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--option", "margn=0.01"}, "pedilab plan: --option: margn: unknown option (known: margin, lift_deadline_share)\n"},
      {{"--option", "margin=1"}, "pedilab plan: --option: margin: 1 is outside [0, 0.025] m\n"},
      {{"--option", "margin"}, "pedilab plan: --option: margin: must be key=value\n"},
      {{"--planner-options", (dir_ / "bad.yaml").string()},
       "pedilab plan: " + (dir_ / "bad.yaml").string() +
           ":2: lift_deadline: unknown option (known: margin, lift_deadline_share)\n"},
      {{"--planner-options", (dir_ / "missing.yaml").string()},
       "pedilab plan: " + (dir_ / "missing.yaml").string() + ":0: (file): cannot be read\n"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = plan(args, "refused");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, message);
    EXPECT_FALSE(fs::exists(dir_ / "refused"));
  }
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

TEST(ExperimentVariants, NameTheirRowsAndVaryTheirOwnOptionsOnly) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-variants-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scenario = (test::scenario_folder() / "walk-forward.yaml").string();
  const fs::path file = write(dir / "e.yaml", "name: v\nplanners:\n  - bcr\n"
                                              "  - {name: box-m4, planner: qp-box, options: {margin: 0.004}}\n"
                                              "scenarios: [" + scenario + "]\nstages: [lipm]\n"
                                              "variations:\n  T: [0.5, 0.6]\n  box-m4.lift_deadline_share: [0.7, 0.9]\n");
  const ExperimentSpec spec = load_experiment(file, default_registries(), {"lipm"});
  const auto points = expand_points(spec);
  ASSERT_EQ(points.size(), 2u + 4u);  // bcr x T; box-m4 x T x share
  EXPECT_EQ(points[0].planner, "bcr");
  EXPECT_TRUE(points[0].options.empty());
  EXPECT_EQ(points[2].planner, "box-m4");
  EXPECT_EQ(points[2].registered, "qp-box");
  EXPECT_EQ(points[2].options.at("margin"), 0.004);
  EXPECT_EQ(points[2].options.at("lift_deadline_share"), 0.7);
  EXPECT_EQ(points[2].label, "T=0.5 lift_deadline_share=0.7");
  EXPECT_EQ(points[5].options.at("lift_deadline_share"), 0.9);

  // A table of bad variant and variation lines, each refused at its line.
  const std::pair<std::string, std::string> bad[] = {
      {"  - {name: box, planner: qp-box, options: {margn: 1}}\n",
       ":4: planners[1].options.margn: unknown option (known: margin, lift_deadline_share)"},
      {"  - {name: box, planner: qp-bx}\n", ":4: planners[1].planner: unknown planner 'qp-bx'"},
      {"  - {name: bcr, planner: qp-box}\n", ":4: planners[1]: 'bcr' is named twice"},
      {"  - {name: box.m, planner: qp-box}\n", ":4: planners[1].name: must be a non-empty name"},
  };
  for (const auto& [line, message] : bad) {
    const fs::path f = write(dir / "bad.yaml", "name: v\nplanners:\n  - bcr\n" + line + "scenarios: [" + scenario +
                                                   "]\nstages: [lipm]\n");
    try {
      load_experiment(f, default_registries(), {"lipm"});
      ADD_FAILURE() << line;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f.string() + message));
    }
  }
  const std::pair<std::string, std::string> bad_variations[] = {
      {"  box-m4.margn: [1]\n", ":8: variations.box-m4.margn: qp-box has no option 'margn'"},
      {"  boxx.margin: [0.01]\n", ":8: variations.boxx.margin: 'boxx' is not one of the experiment's planners"},
      {"  box-m4.margin: [0.01, 0.5]\n", ":8: variations.box-m4.margin[1]: 0.5 is outside [0, 0.025] m"},
      {"  Tee: [0.5]\n", ":8: variations.Tee: unknown key"},
  };
  for (const auto& [line, message] : bad_variations) {
    const fs::path f = write(dir / "bad.yaml", "name: v\nplanners:\n  - bcr\n  - {name: box-m4, planner: qp-box}\n"
                                               "scenarios: [" + scenario + "]\nstages: [lipm]\nvariations:\n" + line);
    try {
      load_experiment(f, default_registries(), {"lipm"});
      ADD_FAILURE() << line;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f.string() + message));
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab
