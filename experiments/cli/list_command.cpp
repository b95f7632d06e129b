#include "experiments/cli/list_command.hpp"

#include <ostream>

#include <fmt/format.h>

#include "experiments/cli/exit_codes.hpp"
#include "experiments/registry/default_registries.hpp"

namespace pedilab {

namespace {

template <class R>
void print(std::ostream& out, const char* title, const R& registry) {
  out << title << ":\n";
  for (const auto& e : registry.entries()) out << fmt::format("  {:<12} {}\n", e.name, e.description);
}

}  // namespace

int run_list(std::ostream& out) {
  const Registries& r = default_registries();
  print(out, "interval solvers (pedilab solve --planner NAME)", r.solvers);
  print(out, "planners (pedilab plan --planner NAME)", r.planners);
  return kExitOk;
}

}  // namespace pedilab
