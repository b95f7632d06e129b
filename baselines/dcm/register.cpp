// Registration of the DCM planner (Englsberger 2015).
#include "baselines/register.hpp"

#include "baselines/dcm/dcm_options.hpp"
#include "baselines/dcm/dcm_planner.hpp"

namespace pedilab {

void register_dcm_planners(Registries& registries) {
  auto& planners = registries.planners;
  PlannerTraits dcm;
  dcm.family = "dcm";
  dcm.reference = "Englsberger et al. 2015, DCM with continuous double support (IROS 2014); planar (eCMP = VRP = "
                  "ZMP, the LIPM height constant per interval), the double support at each interval's start; no "
                  "ZMP constraint";
  dcm.allocation_free_when_warm = true;
  planners.add({"dcm", "Englsberger 2015 DCM: VRP at the sole centres, end-of-step DCMs backwards, cubic DCM blends",
                dcm, dcm_options_schema().descriptors(), typed_factory<DcmPlanner>(dcm_options_schema())});
}

}  // namespace pedilab
