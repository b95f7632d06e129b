#include "reports/render/video_sink.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "reports/render/png_file.hpp"

extern char** environ;

namespace pedilab {

namespace {

std::filesystem::path staging_of(const std::filesystem::path& path) {
  return path.parent_path() / (".tmp-" + path.filename().string());
}

// Raw RGB frames into ffmpeg's stdin; ffmpeg writes H.264 in MP4 to the staging file.
class FfmpegSink final : public VideoSink {
 public:
  FfmpegSink(const std::filesystem::path& ffmpeg, const std::filesystem::path& path, int width, int height, int fps)
      : staging_(staging_of(path)), width_(width), height_(height) {
    path_ = path;
    const std::string size = fmt::format("{}x{}", width, height);
    const std::string rate = std::to_string(fps);
    std::vector<std::string> args = {ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "pipe:0",
                                     "-an", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20",
                                     "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", staging_.string()};
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(fmt::format("{}: cannot make a pipe to ffmpeg", path.string()));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&child_, args[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (rc != 0) {
      ::close(fds[1]);
      throw std::runtime_error(fmt::format("{}: cannot start {}", path.string(), args[0]));
    }
    pipe_ = fds[1];
    // ffmpeg exiting early must come back as an error from write(), not kill us by SIGPIPE.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &previous_sigpipe_);
  }

  ~FfmpegSink() override {
    if (pipe_ >= 0) {
      ::close(pipe_);
      wait_child();
    }
    sigaction(SIGPIPE, &previous_sigpipe_, nullptr);
    if (!finished_) {
      std::error_code ec;
      std::filesystem::remove(staging_, ec);
    }
  }

  void add(const RgbImage& frame) override {
    if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("video: a frame of another size");
    const auto* data = frame.rgb.data();
    std::size_t left = frame.rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(pipe_, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error(fmt::format("{}: ffmpeg stopped taking frames", path_.string()));
      data += n;
      left -= static_cast<std::size_t>(n);
    }
  }

  void finish() override {
    ::close(pipe_);
    pipe_ = -1;
    const int status = wait_child();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      throw std::runtime_error(fmt::format("{}: ffmpeg failed (status {})", path_.string(), status));
    }
    std::error_code ec;
    std::filesystem::rename(staging_, path_, ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot rename into place", path_.string()));
    finished_ = true;
  }

 private:
  int wait_child() {
    int status = 0;
    while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
  }

  std::filesystem::path staging_;
  int width_;
  int height_;
  pid_t child_ = -1;
  int pipe_ = -1;
  struct sigaction previous_sigpipe_ {};
  bool finished_ = false;
};

class AnimatedPngSink final : public VideoSink {
 public:
  AnimatedPngSink(const std::filesystem::path& path, int width, int height, int fps) : writer_(path, width, height, fps) {
    path_ = path;
  }
  void add(const RgbImage& frame) override { writer_.add(frame); }
  void finish() override { writer_.finish(); }

 private:
  AnimatedPngWriter writer_;
};

}  // namespace

std::optional<std::filesystem::path> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::unique_ptr<VideoSink> open_video(const std::filesystem::path& path, int width, int height, int frames_per_second,
                                      std::optional<std::filesystem::path> ffmpeg) {
  if (path.extension() != ".mp4") return std::make_unique<AnimatedPngSink>(path, width, height, frames_per_second);
  if (!ffmpeg) ffmpeg = find_ffmpeg();
  if (!ffmpeg) {
    std::filesystem::path fallback = path;
    fallback.replace_extension(".png");
    return std::make_unique<AnimatedPngSink>(fallback, width, height, frames_per_second);
  }
  return std::make_unique<FfmpegSink>(*ffmpeg, path, width, height, frames_per_second);
}

}  // namespace pedilab
