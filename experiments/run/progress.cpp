#include "experiments/run/progress.hpp"

#include <unistd.h>

#include <fmt/format.h>

namespace pedilab {

Progress::Progress(std::string what, long total, std::FILE* stream)
    : what_(std::move(what)), total_(total), stream_(stream), tty_(::isatty(::fileno(stream)) == 1),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::advance(long done_now) {
  done_ = done_now;
  draw(false);
}

void Progress::finish() { draw(true); }

void Progress::draw(bool final) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  const double share = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  if (tty_) {
    if (!final && now - last_draw_ < std::chrono::milliseconds(100)) return;
    constexpr int width = 30;
    const int filled = static_cast<int>(share * width);
    fmt::print(stream_, "\r{} [{}{}] {}/{} {:5.1f}/s ETA {:.0f} s   ", what_, std::string(filled, '#'),
               std::string(width - filled, '.'), done_, total_, rate, eta);
    if (final) fmt::print(stream_, "\n");
  } else {
    const long tenth = static_cast<long>(share * 10.0);
    if (!final && tenth == last_reported_tenth_ && now - last_draw_ < std::chrono::seconds(10)) return;
    last_reported_tenth_ = tenth;
    fmt::print(stream_, "{}: {}/{} points, {:.1f}/s, ETA {:.0f} s\n", what_, done_, total_, rate, eta);
  }
  last_draw_ = now;
  std::fflush(stream_);
}

}  // namespace pedilab
