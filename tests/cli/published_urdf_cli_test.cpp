// The test robot "UT-mu2 as published" (tests/data/published-urdf) through the real executable:
// with its package path it plans whole-body and drives exactly as the shipped URDF (its meshes
// add collision geometry that touches nothing), and each command notes every link whose collision
// meshes were dropped once, in one line, from --package-path, PEDILAB_PACKAGE_PATH or neither.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_runner.hpp"
#include "tests/support/published_robot.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/scoped_env.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class PublishedUrdfCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-published-cli-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `pedilab <command> walk-forward --robot <robot> --out <dir>/<name> ...`; the output folder.
  fs::path run(const std::string& command, const fs::path& robot, const std::string& name,
               std::vector<std::string> extra = {}, std::string* err = nullptr) const {
    const fs::path out = dir_ / name;
    std::vector<std::string> args = {command, (test::scenario_folder() / "walk-forward.yaml").string(), "--no-plots",
                                     "--robot", robot.string(), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (err) *err = r.err;
    return out;
  }

  fs::path dir_;
};

fs::path shipped_urdf_robot() { return fs::path(PEDILAB_SOURCE_DIR) / "models" / "ut-mu2" / "robot-urdf.yaml"; }
std::vector<std::string> with_packages() { return {"--package-path", test::published_package_path().string()}; }

// The links named by the note lines of `err` ("pedilab CMD: note: <urdf>: link 'L': ..."), each
// as often as it is noted; every line of `err` must be a note.
std::multiset<std::string> noted_links(const std::string& err, const std::string& command) {
  std::multiset<std::string> links;
  std::istringstream lines(err);
  std::string line;
  const std::string head = "pedilab " + command + ": note: " + test::published_robot_urdf().string() + ": link '";
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind(head, 0), 0u) << line;
    if (line.rfind(head, 0) != 0) continue;
    links.insert(line.substr(head.size(), line.find('\'', head.size()) - head.size()));
  }
  return links;
}

std::multiset<std::string> once_each(const std::set<std::string>& links) { return {links.begin(), links.end()}; }

TEST_F(PublishedUrdfCli, PlansWholeBodyAndDrivesExactlyAsTheShippedUrdf) {
  std::string plan_err, drive_err;
  const fs::path plan = run("plan", test::published_robot_yaml(), "plan",
                            {"--whole-body", "--package-path", test::published_package_path().string()}, &plan_err);
  const fs::path drive = run("drive", test::published_robot_yaml(), "drive", with_packages(), &drive_err);
  const fs::path shipped_plan = run("plan", shipped_urdf_robot(), "shipped-plan", {"--whole-body"});
  const fs::path shipped_drive = run("drive", shipped_urdf_robot(), "shipped-drive");
  // Bit for bit: the same model but for mesh geoms that touch nothing.
  for (const char* file : {"trajectory.csv", "joints.csv", "dynamics.csv"}) {
    EXPECT_EQ(test::read_file(plan / file), test::read_file(shipped_plan / file)) << file;
  }
  EXPECT_EQ(test::read_file(drive / "sim.csv"), test::read_file(shipped_drive / "sim.csv"));
  EXPECT_FALSE(test::read_file(drive / "sim.csv").empty());
  EXPECT_NE(test::read_file(drive / "metrics.json").find("\"fell\": false"), std::string::npos);
  // drive plans and drives both modes from one load: still one note per link.
  EXPECT_EQ(noted_links(plan_err, "plan"), once_each(test::published_links_with_dropped_meshes()));
  EXPECT_EQ(noted_links(drive_err, "drive"), once_each(test::published_links_with_dropped_meshes()));
}

TEST_F(PublishedUrdfCli, NotesOnePerLinkFromTheVariableWithoutAPathAndInARun) {
  std::string err;
  {
    const test::ScopedEnv variable("PEDILAB_PACKAGE_PATH", test::published_package_path().c_str());
    run("plan", test::published_robot_yaml(), "from-variable", {}, &err);
  }
  EXPECT_EQ(noted_links(err, "plan"), once_each(test::published_links_with_dropped_meshes()));

  {
    const test::ScopedEnv unset("PEDILAB_PACKAGE_PATH", nullptr);
    run("plan", test::published_robot_yaml(), "bare", {}, &err);
  }
  // Without a package path every package:// collision mesh is dropped: the meshed links too.
  std::set<std::string> all = test::published_links_with_dropped_meshes();
  for (const std::string& link : test::published_links_with_meshes()) all.insert(link);
  all.erase("left_shoulder_abduction");  // its mesh is named by a relative path
  EXPECT_EQ(noted_links(err, "plan"), once_each(all));

  const fs::path experiment = dir_ / "experiment.yaml";
  std::ofstream(experiment) << "name: published\nplanners: [bcr]\nscenarios: ["
                            << (test::scenario_folder() / "walk-forward.yaml").string()
                            << "]\nstages: [lipm, whole-body]\nrobot: " << test::published_robot_yaml().string() << "\n";
  const auto r = test::run_pedilab({"run", experiment.string(), "--out", (dir_ / "run").string(), "--package-path",
                                    test::published_package_path().string()},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string notes;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(": note: ") != std::string::npos) notes += line + "\n";
  }
  EXPECT_EQ(noted_links(notes, "run"), once_each(test::published_links_with_dropped_meshes()));
}

}  // namespace
}  // namespace pedilab
