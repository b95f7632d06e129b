#pragma once
// Entry points that add the baselines to the registries, with their names (listed here).
// The solvers' entries come before the stepwise planners are made from them, the planners' after.
// Each optional backend (Ipopt, NLopt, Ceres) is its own library: one file per formulation
// (baselines/<backend>/<backend>_relaxed_backend.cpp, _spline_backend.cpp: the formulation in the
// library's terms, ending with its registration; see common/solver_backend.hpp). Its pair
// register_<backend>_solvers / _planners is declared here; the assembly calls every backend's from
// the list in baselines/CMakeLists.txt, and a build without the backend generates a pair that lists
// the same names as unavailable (common/backend_unavailable.cpp.in).
#include "core/planning/registry.hpp"

namespace pedilab {

// The backend-free baselines: the LDLT cross-check, qp-box, nlp-qp, preview, mpc, mpc-herdt, dcm;
// each folder registers its own (<folder>/register.cpp).
void register_baseline_solvers(Registries& registries);
void register_baseline_planners(Registries& registries);
void register_qp_solvers(Registries& registries);         // qp-ldlt
void register_qp_planners(Registries& registries);        // qp-box, nlp-qp
void register_preview_planners(Registries& registries);   // preview
void register_mpc_planners(Registries& registries);       // mpc, mpc-herdt
void register_dcm_planners(Registries& registries);       // dcm

void register_ipopt_solvers(Registries& registries);   // ipopt
void register_ipopt_planners(Registries& registries);  // nlp-ipopt
void register_nlopt_solvers(Registries& registries);   // nlopt
void register_nlopt_planners(Registries& registries);  // nlp-nlopt
void register_ceres_solvers(Registries& registries);   // ceres
void register_ceres_planners(Registries& registries);  // nls-ceres

}  // namespace pedilab
