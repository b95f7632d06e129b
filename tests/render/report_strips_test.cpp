// The runner's snapshot strips (report.strips): the example experiment renders both sources into
// figures/strips/ and report.md shows them; a bad key is refused with its file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/render/render_support.hpp"
#include "tests/support/cli_runner.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("pedilab-report-strips-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ReportStrips, TheExampleRendersBothSourcesIntoTheReport) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const fs::path dir = scratch("example");
  const std::string experiment = std::string(PEDILAB_SOURCE_DIR) + "/experiments/examples/strips.yaml";
  const auto r = test::run_pedilab({"run", experiment, "--out", (dir / "out").string()}, "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = test::read_file(dir / "out" / "report.md");
  EXPECT_NE(report.find("Snapshot strips (cf. Fig. 8)"), std::string::npos);
  for (const char* source : {"whole-body", "drive"}) {
    const std::string name = std::string("figures/strips/bcr_walk-forward_") + source + ".png";
    EXPECT_NE(report.find(name), std::string::npos) << name;
    const test::PngHeader h = test::read_png_header(dir / "out" / name);
    ASSERT_TRUE(h.valid) << name;
    EXPECT_EQ(h.height, 360);  // the default panel size, 480x360
    EXPECT_EQ(h.width % 480, 0);
    EXPECT_GE(h.width / 480, 5);  // the walk lasts more than 1.6 s
  }
  EXPECT_NE(test::read_file(dir / "out" / "report.html").find("data:image/png;base64"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportStrips, BadKeysAreRefusedWithTheirPlace) {
  const fs::path dir = scratch("bad");
  const std::string scenarios = std::string(PEDILAB_SOURCE_DIR) + "/experiments/scenarios/walk-forward.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{planner: bcr, scenario: walk-forward, source: video}", "report.strips[0].source"},
      {"{planner: bcr, scenario: walk-forward, every: -1}", "report.strips[0].every"},
      {"{planner: bcr, scenario: walk-forward, size: 10x10}", "report.strips[0].size"},
      {"{planner: bcr, scenario: nowhere}", "report.strips[0].scenario"},
      {"{planner: bcr, scenario: walk-forward, colour: red}", "colour"},
  };
  for (const auto& [strip, key] : cases) {
    const fs::path file = dir / "e.yaml";
    std::ofstream(file) << "name: e\nplanners: [bcr]\nscenarios: [" << scenarios << "]\nstages: [lipm]\n"
                        << "report:\n  strips:\n    - " << strip << "\n";
    const auto r = test::run_pedilab({"run", file.string(), "--out", (dir / "out").string()}, "");
    EXPECT_EQ(r.exit_code, 2) << strip;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("e.yaml:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << strip;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedilab
