// A build without Ceres (PEDILAB_WITH_CERES=OFF): its baselines' names are known, and unavailable.
#include "baselines/register.hpp"

namespace pedilab {

namespace {
constexpr const char* kReason = "built with PEDILAB_WITH_CERES=OFF (needs Ceres, Debian package libceres-dev)";
}

void register_ceres_solvers(Registries& registries) { registries.solvers.add_unavailable("ceres", kReason); }

void register_ceres_planners(Registries& registries) { registries.planners.add_unavailable("nls-ceres", kReason); }

}  // namespace pedilab
