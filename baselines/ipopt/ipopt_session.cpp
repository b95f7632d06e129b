// The configured Ipopt application, its process-wide lock and its status mapping.
#include "baselines/ipopt/ipopt_session.hpp"

#include "core/metrics/lock_wait.hpp"

#include <stdexcept>

#include <IpSolveStatistics.hpp>

namespace pedilab {

std::mutex& ipopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

SolveStatus to_solve_status(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::Solved;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
    // "Acceptable" means it stopped short of the requested tolerance: not a result at that tolerance.
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::IterationLimit;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Feasible_Point_Found:
    case Ipopt::Restoration_Failed:
      return SolveStatus::Infeasible;
    default:
      return SolveStatus::NumericalFailure;
  }
}

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown Ipopt status";
}

IpoptSession::IpoptSession(const SolverSettings& settings, bool linear, bool user_scaling) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  // No console journal: nothing of Ipopt reaches stdout, whatever the options say.
  application_ = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  Ipopt::OptionsList& options = *application_->Options();
  options.SetIntegerValue("print_level", 0);
  options.SetStringValue("sb", "yes");
  options.SetNumericValue("tol", settings.tolerance);
  options.SetIntegerValue("max_iter", settings.max_iterations);
  options.SetStringValue("hessian_approximation", "exact");
  if (user_scaling) options.SetStringValue("nlp_scaling_method", "user-scaling");
  if (linear) {
    options.SetStringValue("hessian_constant", "yes");
    options.SetStringValue("jac_c_constant", "yes");
    options.SetStringValue("jac_d_constant", "yes");
  }
  // Our exceptions are bugs: let them through instead of becoming a status.
  application_->RethrowNonIpoptException(true);
  if (application_->Initialize("") != Ipopt::Solve_Succeeded) {  // "": read no options file
    throw std::logic_error("Ipopt refused its options");
  }
}

IpoptSession::~IpoptSession() {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());  // the MUMPS instance is freed here
  application_ = nullptr;
}

IpoptSession::Result IpoptSession::optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& problem) {
  const auto lock = lock_excluding_wait(ipopt_mutex());  // waiting on other threads' solves is not plan time
  const Ipopt::ApplicationReturnStatus status = application_->OptimizeTNLP(problem);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = application_->Statistics();
  return {status, Ipopt::IsValid(statistics) ? statistics->IterationCount() : 0};
}

}  // namespace pedilab
