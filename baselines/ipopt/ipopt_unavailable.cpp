// A build without Ipopt (PEDILAB_WITH_IPOPT=OFF): its baselines' names are known, and unavailable.
#include "baselines/register.hpp"

namespace pedilab {

namespace {
constexpr const char* kReason = "built with PEDILAB_WITH_IPOPT=OFF (needs Ipopt, Debian package coinor-libipopt-dev)";
}

void register_ipopt_solvers(Registries& registries) { registries.solvers.add_unavailable("ipopt", kReason); }

void register_ipopt_planners(Registries& registries) { registries.planners.add_unavailable("nlp-ipopt", kReason); }

}  // namespace pedilab
