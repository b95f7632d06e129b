#pragma once
// The shipped scenarios (experiments/scenarios/*.yaml) and helpers to plan them.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/scenario/scenario.hpp"

namespace pedilab::test {

inline std::filesystem::path scenario_folder() {
  return std::filesystem::path(PEDILAB_SOURCE_DIR) / "experiments" / "scenarios";
}

inline std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(scenario_folder())) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline Scenario shipped_scenario(const std::string& name) {
  return load_scenario(scenario_folder() / (name + ".yaml"));
}

}  // namespace pedilab::test
