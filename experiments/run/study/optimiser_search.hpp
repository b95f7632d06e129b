#pragma once
// A study's optimiser (bobyqa, sbplx, crs2, isres, direct-l, esch, mlsl: NLopt's) over the unit
// cube of the study's variables. A build without NLopt (PEDILAB_WITH_NLOPT=OFF) has the samplers
// only: its study files naming an optimiser are refused when read (optimisers_available()).
#include <functional>
#include <string>
#include <vector>

#include "experiments/run/study/study_spec.hpp"

namespace pedilab {

bool optimisers_available();

// Calls `evaluate` at most study.evaluations times; returns the optimiser's final status. Local
// methods restart (from the reference, then from Sobol points) while budget remains: one start per
// 100 evaluations.
std::string optimiser_search(const StudySpec& study, const std::function<double(const std::vector<double>&)>& evaluate);

}  // namespace pedilab
