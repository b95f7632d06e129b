#include "experiments/run/environment.hpp"

#include <sys/utsname.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "experiments/run/build_info.hpp"
#include "experiments/run/version.hpp"

namespace pedilab {

namespace {

std::string command_output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return "";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> describe_environment(int ranks, int threads) {
  utsname u{};
  ::uname(&u);
  // The commit built (recorded at configure time), not whatever the source tree holds now.
  std::string commit = pedilab_commit();
  if (commit == "unknown") {
    commit = "unknown (not a git checkout)";
  } else if (commit.ends_with("-dirty")) {
    commit = commit.substr(0, commit.size() - 6) + " (with uncommitted changes)";
  }
  return {
      {"machine", fmt::format("{} {} {}", u.sysname, u.release, u.machine)},
      {"cpu", fmt::format("{}, {} hardware threads", cpu_model(), std::thread::hardware_concurrency())},
      {"parallelism", fmt::format("{} MPI rank(s) x {} thread(s)", ranks, threads)},
      {"pedilab version", pedilab_version()},
      {"pedilab commit", commit},
      {"compiler", compiler_description()},
      {"dependencies", PEDILAB_DEPENDENCY_VERSIONS},
      {"gnuplot", command_output(fmt::format("'{}' --version 2>&1", PEDILAB_GNUPLOT))},
  };
}

}  // namespace pedilab
