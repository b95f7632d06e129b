// The backend-free baselines, each folder's registration in the order `pedilab list` shows them.
#include "baselines/register.hpp"

namespace pedilab {

void register_baseline_solvers(Registries& registries) { register_qp_solvers(registries); }

void register_baseline_planners(Registries& registries) {
  register_qp_planners(registries);
  register_preview_planners(registries);
  register_mpc_planners(registries);
  register_dcm_planners(registries);
}

}  // namespace pedilab
