#include "core/stabiliser/register_stabilisers.hpp"

#include "core/stabiliser/com_zmp_stabiliser.hpp"
#include "core/stabiliser/dcm_tracking_stabiliser.hpp"
#include "core/stabiliser/open_loop_stabiliser.hpp"

namespace pedilab {

void register_stabilisers(Registries& registries) {
  auto& stabilisers = registries.stabilisers;
  stabilisers.add({"none", "no feedback: the plan's joint references tracked by the joint servos (the paper's experiment)",
                   StabiliserTraits{.reference = "Sugihara & Nakamura 2009, Sec. V: joint PD only", .feedback = false},
                   {}, plain_factory<OpenLoopStabiliser>()});
  stabilisers.add({"dcm-tracking",
                   "DCM tracking with integral term, ZMP distribution, foot damping, force difference, COM admittance",
                   StabiliserTraits{.reference = "Caron et al. 2019 (DCM tracking, COM admittance), Kajita et al. 2010 "
                                                 "(distribution, foot damping, force difference); ZMP-form law, "
                                                 "closed-form distribution instead of Caron's QP"},
                   dcm_tracking_options_schema().descriptors(),
                   typed_factory<DcmTrackingStabiliser>(dcm_tracking_options_schema())});
  stabilisers.add({"com-zmp", "Sugihara's COM-ZMP regulator (poles -q1 omega, -q2 omega), saturated, on the same force layer",
                   StabiliserTraits{.reference = "Sugihara, ICRA 2009 (the regulator; q1 = 1 as the best by our "
                                                 "derivation); the force layer of Kajita 2010; no stepping maneuver"},
                   com_zmp_options_schema().descriptors(), typed_factory<ComZmpStabiliser>(com_zmp_options_schema())});
}

}  // namespace pedilab
