// Registration of Kajita's ZMP preview control.
#include "baselines/register.hpp"

#include "baselines/preview/preview_planner.hpp"

namespace pedilab {

void register_preview_planners(Registries& registries) {
  auto& planners = registries.planners;
  PlannerTraits preview;
  preview.family = "preview";
  preview.reference = "Kajita et al. 2003, ZMP preview control of the cart-table model with Katayama et al. 1985's "
                      "integral action, run continuously across the intervals: the cart-table state carried "
                      "over the seams, the servo's last jerk reconstructed there";
  preview.allocation_free_when_warm = true;
  planners.add({"preview", "Kajita 2003 ZMP preview control, cart-table, dt 5 ms, preview 1.6 s, continuous across "
                "intervals", preview,
                preview_options_schema().descriptors(), typed_factory<PreviewPlanner>(preview_options_schema())});
}

}  // namespace pedilab
