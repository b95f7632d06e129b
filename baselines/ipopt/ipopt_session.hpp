#pragma once
// One configured Ipopt application per workspace, and the process-wide lock every call into Ipopt
// takes. Ipopt 3.11 uses MUMPS here, and MUMPS is not thread-safe (coin-or/Ipopt#733, #298), so
// Ipopt-based planners and solvers on several threads run their solves one at a time.
//
// What Ipopt allocates: the application, its options and journalist once per session; every
// OptimizeTNLP call builds its NLP adapter, iterate vectors, KKT matrices and the MUMPS factorisation
// afresh on the heap (not avoidable through its API).

#include <limits>
#include <mutex>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "baselines/common/solver_backend.hpp"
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

// A sparse matrix as Ipopt asks for it: its structure on the first call (values == nullptr), its
// values on the later ones, the entries added in the same order every time.
class SparseEntries {
 public:
  SparseEntries(Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values)
      : rows_(rows), cols_(cols), values_(values) {}
  void add(Ipopt::Index row, Ipopt::Index col, Ipopt::Number value) {
    if (values_ == nullptr) {
      rows_[next_] = row;
      cols_[next_] = col;
    } else {
      values_[next_] = value;
    }
    ++next_;
  }

 private:
  Ipopt::Index* rows_;
  Ipopt::Index* cols_;
  Ipopt::Number* values_;
  Ipopt::Index next_ = 0;
};

// What every backend's TNLP shares: the posed problem it reads, the start it hands Ipopt and the
// point Ipopt finished at.
template <class ProblemType, class VariablesType>
class IpoptNlp : public Ipopt::TNLP {
 public:
  using Problem = ProblemType;
  using Variables = VariablesType;
  explicit IpoptNlp(const Problem& posed) : problem(posed) {}

  // Before every solve, with the formulation's start (the problem is posed by then). A TNLP whose
  // variables are not the formulation's (SplineZmpNlp's are offsets from the start) prepares here.
  virtual void begin_solve(const Variables& x) { start = x; }

  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    Variables::Map(x) = start;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution = Variables::Map(x);
  }

  const Problem& problem;
  Variables start;
  Variables solution;
};

// A solver backend (common/solver_backend.hpp) over a TNLP class Nlp derived from IpoptNlp, with
// kUserScaling (whether it provides get_scaling_parameters).
template <class Nlp>
class IpoptBackend {
 public:
  IpoptBackend(const SolverSettings& settings, const typename Nlp::Problem& problem)
      : session_(settings, /*linear=*/true, Nlp::kUserScaling), nlp_(new Nlp(problem)) {}

  BackendReport solve(typename Nlp::Variables& x) {
    nlp_->begin_solve(x);
    nlp_->solution.setConstant(std::numeric_limits<double>::quiet_NaN());  // unless Ipopt returns one
    const IpoptSession::Result result = session_.optimize(Ipopt::SmartPtr<Ipopt::TNLP>(nlp_));
    x = nlp_->solution;
    return {to_solve_status(result.status), result.iterations, ipopt_status_name(result.status)};
  }

 private:
  IpoptSession session_;
  Ipopt::SmartPtr<Nlp> nlp_;
};

}  // namespace pedilab
