// NLopt's result codes as SolveStatus (see nlopt_status.hpp).
#include "baselines/nlopt/nlopt_status.hpp"

#include <stdexcept>

namespace pedilab {

namespace {

SolveStatus to_solve_status(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return SolveStatus::Solved;
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED:
      return SolveStatus::IterationLimit;
    default:
      return SolveStatus::NumericalFailure;
  }
}

}  // namespace

BackendReport run_nlopt(nlopt::opt& optimizer, std::vector<double>& x) {
  double value = 0.0;
  nlopt::result result = nlopt::FAILURE;
  // nlopt.hpp throws for the negative codes; x then holds the last point NLopt reached.
  try {
    result = optimizer.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    result = nlopt::FORCED_STOP;
  } catch (const std::invalid_argument&) {
    result = nlopt::INVALID_ARGS;
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is not a solver verdict
  } catch (const std::runtime_error&) {
    result = nlopt::FAILURE;
  }
  return {to_solve_status(result), optimizer.get_numevals(), nlopt_result_to_string(static_cast<nlopt_result>(result))};
}

}  // namespace pedilab
