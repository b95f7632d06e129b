#pragma once
// Every problem of a robot at once: its checks (RobotModel's at load, the driver's in
// core/driver/drivable_check.hpp) add one line per problem naming the file, the element and the
// reason, and refuse the robot with all of them together (RobotRefused: exit 2, one stderr line
// per problem), as Pinocchio's model.check(data) does, rather than stopping at the first.

#include <string>
#include <vector>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

// A ConfigError whose message holds one line per problem.
class RobotRefused : public ConfigError {
 public:
  explicit RobotRefused(std::vector<std::string> problems)
      : ConfigError(joined(problems)), problems_(std::move(problems)) {}
  const std::vector<std::string>& problems() const { return problems_; }
  // The same problems, each line led by `prefix` (the flag or key that named the robot).
  RobotRefused prefixed(const std::string& prefix) const {
    std::vector<std::string> lines;
    for (const std::string& p : problems_) lines.push_back(prefix + p);
    return RobotRefused(std::move(lines));
  }

 private:
  static std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
    return out;
  }
  std::vector<std::string> problems_;
};

// Rethrows `e` with `prefix` (the flag or key that named the robot) before its message, or before
// each line of a refused robot's.
[[noreturn]] inline void rethrow_prefixed(const ConfigError& e, const std::string& prefix) {
  if (const auto* refused = dynamic_cast<const RobotRefused*>(&e)) throw refused->prefixed(prefix);
  throw ConfigError(prefix + e.what());
}

class RobotProblems {
 public:
  void add(std::string problem) { problems_.push_back(std::move(problem)); }
  bool empty() const { return problems_.empty(); }
  // Throws RobotRefused with every problem added so far; nothing if there is none.
  void refuse_if_any() const {
    if (!problems_.empty()) throw RobotRefused(problems_);
  }

 private:
  std::vector<std::string> problems_;
};

}  // namespace pedilab
