#pragma once
// Progress of a long run on stderr: a bar with rate and ETA redrawn in place on a terminal,
// plain lines (every 10 % or 10 s) otherwise.

#include <chrono>
#include <cstdio>
#include <string>

namespace pedilab {

class Progress {
 public:
  Progress(std::string what, long total, std::FILE* stream = stderr);
  void advance(long done_now);  // points finished since the start of this run
  void finish();

 private:
  void draw(bool final);
  std::string what_;
  long total_;
  long done_ = 0;
  std::FILE* stream_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  long last_reported_tenth_ = -1;
};

}  // namespace pedilab
