// A build without NLopt (PEDILAB_WITH_NLOPT=OFF): its baselines' names are known, and unavailable.
#include "baselines/register.hpp"

namespace pedilab {

namespace {
constexpr const char* kReason = "built with PEDILAB_WITH_NLOPT=OFF (needs NLopt, Debian package libnlopt-cxx-dev)";
}

void register_nlopt_solvers(Registries& registries) { registries.solvers.add_unavailable("nlopt", kReason); }

void register_nlopt_planners(Registries& registries) { registries.planners.add_unavailable("nlp-nlopt", kReason); }

}  // namespace pedilab
