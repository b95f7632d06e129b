// The default robot is found relative to the executable: an installed pedilab
// (<prefix>/bin/pedilab) reads <prefix>/share/pedilab/models/ut-mu2/robot.yaml; a copy outside the
// build tree without it refuses with one line (exit 2) instead of reading the source tree.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/cli_runner.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

int run_copy(const fs::path& exe, const fs::path& out, std::string& err) {
  const fs::path err_file = out.parent_path() / "err";
  const std::string command = test::shell_quote(exe.string()) + " plan --no-plots " +
                              test::shell_quote((test::scenario_folder() / "walk-forward.yaml").string()) + " --out " +
                              test::shell_quote(out.string()) + " > /dev/null 2> " + test::shell_quote(err_file.string());
  const int status = std::system(command.c_str());
  err = test::read_file(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(DefaultRobot, AnInstalledPedilabReadsItsShareFolderAndACopyWithoutItRefuses) {
  const fs::path prefix = fs::temp_directory_path() / ("pedilab-prefix-" + std::to_string(::getpid()));
  fs::remove_all(prefix);
  fs::create_directories(prefix / "bin");
  fs::copy_file(PEDILAB_EXE, prefix / "bin" / "pedilab");
  std::string err;
  EXPECT_EQ(run_copy(prefix / "bin" / "pedilab", prefix / "out", err), 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("share/pedilab/models/ut-mu2/robot.yaml"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(prefix / "out"));

  const fs::path models = prefix / "share" / "pedilab" / "models" / "ut-mu2";
  fs::create_directories(models);
  const fs::path source = fs::path(test::robot_yaml()).parent_path();
  for (const char* f : {"robot.yaml", "ut-mu2.xml"}) fs::copy_file(source / f, models / f);
  EXPECT_EQ(run_copy(prefix / "bin" / "pedilab", prefix / "out", err), 0) << err;
  EXPECT_TRUE(fs::exists(prefix / "out" / "metrics.json"));
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace pedilab
