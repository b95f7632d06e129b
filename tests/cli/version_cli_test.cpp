// `pedilab --version`: the version of the CMake project, the commit built (recorded at configure
// time, "unknown" outside a git checkout), the compiler and every dependency's version.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <utility>

#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/version.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

TEST(VersionCli, PrintsVersionCommitCompilerAndDependencies) {
  const auto r = test::run_pedilab({"--version"}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(r.out.rfind(std::string("pedilab ") + pedilab_version() + "\n", 0), 0u) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(^pedilab [0-9]+\.[0-9]+\.[0-9]+\n)"))) << r.out;
  // A full hash (with -dirty when built from uncommitted changes) or "unknown".
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\ncommit: ([0-9a-f]{40}(-dirty)?|unknown)\n)"))) << r.out;
  EXPECT_NE(r.out.find(std::string("commit: ") + pedilab_commit() + "\n"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\ncompiler: (GCC|Clang) [0-9]+\.[0-9]+\.[0-9]+ \()"))) << r.out;
  for (const char* dependency : {"Eigen", "yaml-cpp", "fmt"}) {
    EXPECT_TRUE(std::regex_search(r.out, std::regex(std::string("\n") + dependency + R"(: [0-9]+\.[0-9]+(\.[0-9]+)?)")))
        << dependency << " in\n" << r.out;
  }
  // An optional backend has its version, or "not built" when configured out (PEDILAB_WITH_<X>=OFF).
  const auto solver_built = [](const char* solver) { return !default_registries().solvers.unavailable_reason(solver); };
  for (const auto& [dependency, built] : {std::pair{"Ipopt", solver_built("ipopt")}, {"NLopt", solver_built("nlopt")},
                                          {"Ceres", solver_built("ceres")}, {"MuJoCo", !robot_layer_unbuilt_reason()}}) {
    const std::string version = built ? R"([0-9]+\.[0-9]+(\.[0-9]+)?)" : "not built\n";
    EXPECT_TRUE(std::regex_search(r.out, std::regex(std::string("\n") + dependency + ": " + version)))
        << dependency << " in\n" << r.out;
  }
  EXPECT_EQ(r.out.find("unknown\n", r.out.find("compiler:")), std::string::npos) << "a dependency without version";
}

TEST(VersionCli, TheVersionIsTheSameInEveryOutput) {
  const auto r = test::run_pedilab({"--version"}, "");
  const std::string text = version_text();
  EXPECT_EQ(r.out, text);
}

}  // namespace
}  // namespace pedilab
