#include "experiments/registry/default_registries.hpp"

#include "baselines/register.hpp"
#include "planners/register.hpp"
#include "planners/stepwise/stepwise_planner.hpp"

namespace pedilab {

namespace {

Registries build() {
  Registries r;
  register_paper_solvers(r);
  register_baseline_solvers(r);
  register_stepwise_planners(r);
  register_paper_planners(r);
  register_baseline_planners(r);
  return r;
}

}  // namespace

const Registries& default_registries() {
  static const Registries registries = build();
  return registries;
}

}  // namespace pedilab
