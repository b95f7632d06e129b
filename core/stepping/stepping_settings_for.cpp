#include "core/stepping/stepping_settings_for.hpp"

namespace pedilab {

SteppingSettings stepping_settings_for(const PlannerSettings& p) {
  return {.gravity = p.gravity, .ground_height = p.ground_height, .sole = p.sole, .leg_reach = p.leg_reach,
          .narrowest_stance = p.narrowest_stance};
}

}  // namespace pedilab
