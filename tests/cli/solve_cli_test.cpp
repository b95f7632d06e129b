// `pedilab solve` and `pedilab list` through the real executable: output format, precision and
// every refused input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.hpp"
#include "tests/support/reference_relaxed.hpp"

namespace pedilab {
namespace {

const char* kExample =
    R"({"omega": 5.815, "T": 0.7, "beta": 0.5, "x0": 0.0, "v0": 0.1, "dxZ0": 0.047,
        "dxZT": -0.047, "dxGT": 0.0, "dvT": 0.0, "q": [10, 0.1, 1, 20]})";

nlohmann::json example() { return nlohmann::json::parse(kExample); }

TEST(SolveCli, PrintsTheSolvedIntervalWithFullPrecision) {
  const auto r = test::run_pedilab({"solve"}, kExample);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  IntervalProblem p;
  p.omega = 5.815;
  p.T = 0.7;
  p.beta = 0.5;
  p.initial = {0.0, 0.1};
  p.desired = {0.047, -0.047, 0.0, 0.0};
  p.weights = {10, 0.1, 1, 20};
  const auto ref = test::reference_solve(p);
  EXPECT_LT(test::relative_error(out["xZ0"].get<double>(), ref.xZ0), 1e-12);
  EXPECT_LT(test::relative_error(out["xZT"].get<double>(), ref.xZT), 1e-12);
  EXPECT_LT(test::relative_error(out["xGT"].get<double>(), ref.xGT), 1e-12);
  EXPECT_LT(test::relative_error(out["vT"].get<double>(), ref.vT), 1e-12);
  EXPECT_LT(test::relative_error(out["C1"].get<double>(), ref.C1), 1e-12);
  EXPECT_LT(test::relative_error(out["C2"].get<double>(), ref.C2), 1e-12);
  EXPECT_EQ(out["form"], "general");
  EXPECT_EQ(out["status"], "solved");
  // 17 significant digits, whatever the value: the printed xZ0 has them.
  const auto pos = r.out.find("\"xZ0\": ");
  const std::string digits = r.out.substr(pos + 7, r.out.find(',', pos) - pos - 7);
  std::size_t significant = 0;
  for (char c : digits.substr(0, digits.find('e'))) {
    significant += std::isdigit(static_cast<unsigned char>(c)) ? 1 : 0;
  }
  EXPECT_EQ(significant, 17u) << digits;
}

TEST(SolveCli, ReportsTheBeta1FormAtBetaOne) {
  auto input = example();
  input["beta"] = 1.0;
  const auto r = test::run_pedilab({"solve"}, input.dump());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["form"], "beta1");
}

TEST(SolveCli, UnknownSolverIsRefused) {
  const auto r = test::run_pedilab({"solve", "--planner", "nope"}, kExample);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("nope"), std::string::npos);
}

struct BadInput {
  std::string name;
  std::string input;
  std::string key;  // what the message must name
};

std::string with(const std::string& key, const nlohmann::json& value) {
  auto j = example();
  j[key] = value;
  return j.dump();
}

std::string without(const std::string& key) {
  auto j = example();
  j.erase(key);
  return j.dump();
}

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class SolveCliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SolveCliBadInput, ExitsNonZeroWithOneLineNamingTheKey) {
  const auto& c = GetParam();
  const auto r = test::run_pedilab({"solve"}, c.input);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos);
}

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> cases;
  for (const char* key : {"omega", "T", "beta", "x0", "v0", "dxZ0", "dxZT", "dxGT", "dvT", "q"}) {
    cases.push_back({std::string("missing_") + key, without(key), key});
    cases.push_back({std::string("string_") + key, with(key, "1.0"), key});
  }
  cases.push_back({"omega_zero", with("omega", 0.0), "omega"});
  cases.push_back({"omega_negative", with("omega", -5.0), "omega"});
  cases.push_back({"T_zero", with("T", 0.0), "T"});
  cases.push_back({"T_negative", with("T", -1.0), "T"});
  cases.push_back({"beta_zero", with("beta", 0.0), "beta"});
  cases.push_back({"beta_negative", with("beta", -0.5), "beta"});
  cases.push_back({"q_three", with("q", {1, 2, 3}), "q"});
  cases.push_back({"q_five", with("q", {1, 2, 3, 4, 5}), "q"});
  cases.push_back({"q_not_array", with("q", 4), "q"});
  cases.push_back({"q_string", with("q", {1, "2", 3, 4}), "q"});
  cases.push_back({"q_zero", with("q", {1, 0, 3, 4}), "q"});
  cases.push_back({"q_negative", with("q", {1, 2, -3, 4}), "q"});
  cases.push_back({"unknown_key", with("omgea", 5.0), "omgea"});
  cases.push_back({"null_value", with("x0", nullptr), "x0"});
  cases.push_back({"overflow_to_inf", R"({"omega": 1e999, "T": 0.7, "beta": 0.5, "x0": 0, "v0": 0,
      "dxZ0": 0, "dxZT": 0, "dxGT": 0, "dvT": 0, "q": [1, 1, 1, 1]})", "1e999"});
  cases.push_back({"nan_literal", R"({"omega": NaN})", "JSON"});
  cases.push_back({"unparsable", "{\"omega\": 5.8,", "JSON"});
  cases.push_back({"empty", "", "JSON"});
  cases.push_back({"not_an_object", "[1, 2]", "object"});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<BadInput>& param_info) {
  return param_info.param.name;
}

INSTANTIATE_TEST_SUITE_P(AllCases, SolveCliBadInput, ::testing::ValuesIn(bad_inputs()), case_name);

TEST(ListCli, NamesEveryRegisteredSolverAndPlanner) {
  const auto r = test::run_pedilab({"list"}, "");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("bcr"), std::string::npos);
  EXPECT_NE(r.out.find("interval solvers"), std::string::npos);
  EXPECT_NE(r.out.find("planners"), std::string::npos);
}

}  // namespace
}  // namespace pedilab
