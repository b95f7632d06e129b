#pragma once
// Runs the real pedilab executable (the one CMake built) with arguments and stdin, capturing the
// exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace pedilab::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline CliResult run_pedilab(const std::vector<std::string>& args, const std::string& input) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("pedilab-cli-" + std::to_string(::getpid()) + "-" +
                        std::to_string(std::rand()));
  fs::create_directories(dir);
  { std::ofstream(dir / "in") << input; }
  std::string command = shell_quote(PEDILAB_EXE);
  for (const auto& a : args) command += " " + shell_quote(a);
  command += " < " + shell_quote((dir / "in").string()) + " > " +
             shell_quote((dir / "out").string()) + " 2> " + shell_quote((dir / "err").string());
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(dir / "out");
  r.err = read_file(dir / "err");
  fs::remove_all(dir);
  return r;
}

}  // namespace pedilab::test
