// The study optimisers on NLopt.
#include "experiments/run/study/optimiser_search.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "experiments/run/study/sobol.hpp"
#include "experiments/run/study/study_candidates.hpp"

namespace pedilab {

namespace {

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "stop value reached";
    case nlopt::FTOL_REACHED: return "objective tolerance reached";
    case nlopt::XTOL_REACHED: return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time limit";
    default: return "failed";
  }
}

nlopt::algorithm algorithm_of(StudyMethod m) {
  switch (m) {
    case StudyMethod::Bobyqa: return nlopt::LN_BOBYQA;
    case StudyMethod::Sbplx: return nlopt::LN_SBPLX;
    case StudyMethod::Crs2: return nlopt::GN_CRS2_LM;
    case StudyMethod::Isres: return nlopt::GN_ISRES;
    case StudyMethod::DirectL: return nlopt::GN_DIRECT_L;
    case StudyMethod::Esch: return nlopt::GN_ESCH;
    case StudyMethod::Mlsl: return nlopt::G_MLSL_LDS;
    default: throw std::logic_error("not an optimiser");
  }
}

bool is_local(StudyMethod m) { return m == StudyMethod::Bobyqa || m == StudyMethod::Sbplx; }

}  // namespace

bool optimisers_available() { return true; }

std::string optimiser_search(const StudySpec& study, const std::function<double(const std::vector<double>&)>& evaluate) {
  const auto dims = static_cast<unsigned>(study.dimensions());
  int used = 0;
  auto objective = [&](const std::vector<double>& u) {
    if (used >= study.evaluations) throw nlopt::forced_stop();
    ++used;
    return evaluate(u);
  };
  using Objective = decltype(objective);
  const auto call = [](const std::vector<double>& u, std::vector<double>&, void* data) {
    return (*static_cast<Objective*>(data))(u);
  };
  nlopt::srand(study.seed);  // CRS2, ISRES, ESCH and MLSL draw from NLopt's generator
  const int starts = is_local(study.method) ? std::max(1, study.evaluations / 100) : 1;
  SobolSequence restarts(static_cast<int>(std::min<std::size_t>(dims, kMaxSobolDimensions)));
  restarts.next();
  std::string status = "no evaluation";
  for (int start = 0; start < starts && used < study.evaluations; ++start) {
    nlopt::opt opt(algorithm_of(study.method), dims);
    opt.set_lower_bounds(std::vector<double>(dims, 0.0));
    opt.set_upper_bounds(std::vector<double>(dims, 1.0));
    const int budget = start + 1 == starts ? study.evaluations - used : (study.evaluations - used) / (starts - start);
    opt.set_maxeval(budget);
    opt.set_xtol_rel(1e-4);
    if (study.method == StudyMethod::Mlsl) {
      nlopt::opt local(nlopt::LN_SBPLX, dims);
      local.set_xtol_rel(1e-3);
      local.set_maxeval(std::max(20, budget / 10));
      opt.set_local_optimizer(local);
    }
    opt.set_min_objective(call, &objective);
    std::vector<double> x(dims);
    if (start == 0) {
      x = unit_of(study, reference_candidate(study));
    } else {
      const auto& p = restarts.next();
      for (unsigned d = 0; d < dims; ++d) x[d] = d < p.size() ? p[d] : 0.5;
    }
    double best = 0.0;
    try {
      status = status_name(opt.optimize(x, best));
    } catch (const nlopt::forced_stop&) {
      status = "evaluation budget used";
    } catch (const nlopt::roundoff_limited&) {
      status = "roundoff limited";
    }
  }
  if (starts > 1) status += fmt::format(" ({} starts)", starts);
  return status;
}

}  // namespace pedilab
