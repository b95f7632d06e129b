// The render options through the real executable: a strip from `pedilab plan --whole-body` with
// one panel per snapshot, a drive's strip and video (ffprobe counts the MP4's frames; without
// ffmpeg on PATH an animated PNG with the same count), the one-line error and exit 1 without GL,
// and refused options (exit 2, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <regex>

#include "reports/render/video_sink.hpp"
#include "tests/render/render_support.hpp"
#include "tests/support/cli_runner.hpp"
#include "tests/support/scoped_env.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

namespace fs = std::filesystem;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pedilab-render-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string walk() { return (test::scenario_folder() / "walk-forward.yaml").string(); }
  fs::path dir_;
};

using test::ScopedEnv;

// First and last time of a CSV whose first column is t.
std::pair<double, double> time_span(const fs::path& csv) {
  std::istringstream in(test::read_file(csv));
  std::string line;
  std::getline(in, line);  // header
  double first = NAN;
  double last = NAN;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = std::stod(line.substr(0, line.find(',')));
    if (std::isnan(first)) first = last;
  }
  return {first, last};
}

int snapshots(double first, double last, double every) {
  return static_cast<int>(std::floor((last - first) / every + 1e-6)) + 1;
}

TEST_F(RenderCli, PlanStripHasOnePanelPerSnapshot) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const fs::path strip = dir_ / "strip.png";
  const auto r = test::run_pedilab({"plan", walk(), "--out", (dir_ / "p").string(), "--whole-body", "--no-plots",
                                    "--render-strip", strip.string(), "--strip-every", "0.5", "--render-size", "160x120"},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto [first, last] = time_span(dir_ / "p" / "joints.csv");
  const int panels = snapshots(first, last, 0.5);
  EXPECT_NE(r.out.find("rendered " + std::to_string(panels) + " snapshots"), std::string::npos) << r.out;
  const test::PngHeader h = test::read_png_header(strip);
  ASSERT_TRUE(h.valid);
  EXPECT_EQ(h.width, panels * 160);
  EXPECT_EQ(h.height, 120);
}

TEST_F(RenderCli, DriveVideoHasAFrameEveryThirtiethOfASecond) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const std::optional<fs::path> ffmpeg = find_ffmpeg();
  if (!ffmpeg) GTEST_SKIP() << "no ffmpeg on PATH (setup.sh installs it): the MP4 path is not tested here";
  const fs::path video = dir_ / "drive.mp4";
  const fs::path strip = dir_ / "drive-strip.png";
  const auto r = test::run_pedilab({"drive", walk(), "--out", (dir_ / "d").string(), "--no-plots", "--render-video",
                                    video.string(), "--render-strip", strip.string(), "--strip-every", "1",
                                    "--render-size", "160x120"},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto [first, last] = time_span(dir_ / "d" / "sim.csv");
  const int frames = snapshots(first, last, 1.0 / 30.0);
  ASSERT_TRUE(fs::exists(video)) << r.out;
  const fs::path ffprobe = ffmpeg->parent_path() / "ffprobe";
  const auto probe = std::system((test::shell_quote(ffprobe.string()) +
                                  " -v error -count_frames -select_streams v:0 -show_entries "
                                  "stream=nb_read_frames,width,height -of csv=p=0 " +
                                  test::shell_quote(video.string()) + " > " + test::shell_quote((dir_ / "probe").string()))
                                     .c_str());
  ASSERT_EQ(probe, 0);
  EXPECT_EQ(test::read_file(dir_ / "probe"), "160,120," + std::to_string(frames) + "\n");
  const test::PngHeader h = test::read_png_header(strip);
  EXPECT_EQ(h.width, snapshots(first, last, 1.0) * 160);
}

TEST_F(RenderCli, WithoutFfmpegTheVideoIsAnAnimatedPng) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  const ScopedEnv no_path("PATH", "/nonexistent");
  const auto r = test::run_pedilab({"drive", walk(), "--out", (dir_ / "d").string(), "--no-plots", "--render-video",
                                    (dir_ / "drive.mp4").string(), "--render-size", "96x72"},
                                   "");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("an animated PNG instead"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "drive.mp4"));
  const auto [first, last] = time_span(dir_ / "d" / "sim.csv");
  const test::PngHeader h = test::read_png_header(dir_ / "drive.png");
  ASSERT_TRUE(h.valid);
  EXPECT_EQ(h.width, 96);
  EXPECT_EQ(h.frames, snapshots(first, last, 1.0 / 30.0));
}

TEST_F(RenderCli, WithoutGlItIsOneLineAndExitOne) {
  PEDILAB_SKIP_RENDER_UNDER_SANITIZER();
  // glvnd's libEGL with no vendor library: no EGL display at all.
  const ScopedEnv no_vendor("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json");
  const auto r = test::run_pedilab({"plan", walk(), "--out", (dir_ / "p").string(), "--whole-body", "--render-strip",
                                    (dir_ / "s.png").string()},
                                   "");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("rendering needs OpenGL through EGL"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p"));  // failed before any work
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

TEST_F(RenderCli, RefusedOptionsExitTwoAndWriteNothing) {
  const std::string out = (dir_ / "p").string();
  const std::string strip = (dir_ / "s.png").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"plan", walk(), "--out", out, "--whole-body", "--render-strip", strip, "--render-size", "8x8"}, "--render-size"},
      {{"plan", walk(), "--out", out, "--whole-body", "--render-strip", strip, "--render-size", "640"}, "--render-size"},
      {{"plan", walk(), "--out", out, "--whole-body", "--render-strip", (dir_ / "s.jpg").string()}, "--render-strip"},
      {{"plan", walk(), "--out", out, "--whole-body", "--render-strip", "/nonexistent/folder/s.png"}, "--render-strip"},
      {{"plan", walk(), "--out", out, "--render-strip", strip}, "needs --whole-body"},
      {{"plan", walk(), "--out", out, "--whole-body", "--render-strip", strip, "--strip-every", "0"}, "--strip-every"},
      {{"drive", walk(), "--out", out, "--render-video", (dir_ / "v.avi").string()}, "--render-video"},
      {{"drive", walk(), "--out", out, "--render-video", (dir_ / "v.mp4").string(), "--render-size", "161x120"},
       "even"},
  };
  for (const auto& [args, key] : cases) {
    const auto r = test::run_pedilab(args, "");
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args.back();
  }
}

}  // namespace
}  // namespace pedilab
