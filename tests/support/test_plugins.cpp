// PEDILAB_TEST_PLUGINS=a.so:b.so loads plugins (core/planning/plugin.hpp) before GoogleTest
// instantiates the registry-driven suites, so that an out-of-tree planner runs through the same
// conformance checks as the built-in ones (CI does this with examples/out-of-tree-planner).
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include "experiments/registry/default_registries.hpp"

namespace {

[[maybe_unused]] const bool plugins_loaded = [] {
  const char* list = std::getenv("PEDILAB_TEST_PLUGINS");
  if (!list) return false;
  std::istringstream paths(list);
  std::string path;
  try {
    while (std::getline(paths, path, ':')) {
      if (path.empty()) continue;
      for (const std::string& name : pedilab::load_plugin(path)) std::cerr << "plugin " << path << ": " << name << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "PEDILAB_TEST_PLUGINS: " << e.what() << "\n";
    std::exit(2);
  }
  return true;
}();

}  // namespace
