#pragma once
// One configured Ipopt application per workspace, and the process-wide lock every call into Ipopt
// takes. Ipopt 3.11 uses MUMPS here, and MUMPS is not thread-safe (coin-or/Ipopt#733, #298), so
// Ipopt-based planners and solvers on several threads run their solves one at a time.
//
// What Ipopt allocates: the application, its options and journalist once per session; every
// OptimizeTNLP call builds its NLP adapter, iterate vectors, KKT matrices and the MUMPS factorisation
// afresh on the heap (not avoidable through its API).

#include <mutex>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "core/lipm/interval_solution.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

std::mutex& ipopt_mutex();

// Ipopt's verdict as a SolveStatus, and its name for diagnostics.detail (static storage).
SolveStatus to_solve_status(Ipopt::ApplicationReturnStatus status);
const char* ipopt_status_name(Ipopt::ApplicationReturnStatus status);

class IpoptSession {
 public:
  // Silent (print_level 0, no banner), exact Hessian, tolerances from `settings`; `linear` marks a
  // problem whose constraints are linear and whose Hessian is constant (lets Ipopt skip
  // re-evaluations); `user_scaling`: the TNLP provides its scaling (get_scaling_parameters).
  IpoptSession(const SolverSettings& settings, bool linear, bool user_scaling);
  ~IpoptSession();
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;

  struct Result {
    Ipopt::ApplicationReturnStatus status;
    int iterations;
  };
  Result optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& problem);

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> application_;
};

}  // namespace pedilab
