// The DCM planner's option schema (see dcm_options.hpp for the defaults' reasons).
#include "baselines/dcm/dcm_options.hpp"

namespace pedilab {

OptionsSchema<DcmOptions> dcm_options_schema() {
  OptionsSchema<DcmOptions> s;
  s.real("double_support_share", &DcmOptions::double_support_share,
         {.lower = 0.0, .upper = 1.0, .lower_open = true, .unit = "",
          .doc = "L/R: share of T in which the DCM blends to the support sole (double support)"});
  s.real("switch_share", &DcmOptions::switch_share,
         {.lower = 0.0, .upper = 1.0, .unit = "",
          .doc = "share of the double support before the virtual VRP switch (alpha_DS)"});
  s.real("vrp_offset_x", &DcmOptions::vrp_offset_x,
         {.lower = -0.03, .upper = 0.03, .unit = "m", .doc = "single-support VRP ahead of the support sole centre"});
  s.flag("final_settling", &DcmOptions::final_settling,
         "the queue's final S interval brings the COM, not only the DCM, to rest on its target");
  return s;
}

}  // namespace pedilab
