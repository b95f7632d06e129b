// A build without NLopt (PEDILAB_WITH_NLOPT=OFF): the study has its samplers only.
#include <stdexcept>

#include "experiments/run/study/optimiser_search.hpp"

namespace pedilab {

bool optimisers_available() { return false; }

std::string optimiser_search(const StudySpec&, const std::function<double(const std::vector<double>&)>&) {
  // load_experiment refuses an optimiser method in this build: reaching here is a bug.
  throw std::logic_error("study optimisers need NLopt: built with PEDILAB_WITH_NLOPT=OFF");
}

}  // namespace pedilab
