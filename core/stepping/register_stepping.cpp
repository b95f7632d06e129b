#include "core/stepping/register_stepping.hpp"

#include "core/stepping/capture_point_stepping.hpp"
#include "core/stepping/none_stepping.hpp"
#include "core/stepping/step_timing_stepping.hpp"

namespace pedilab {

void register_stepping_layers(Registries& registries) {
  auto& layers = registries.stepping;
  layers.add({"none", "the commanded footsteps, never moved",
              SteppingTraits{.reference = "Sugihara & Nakamura 2009: footsteps as commanded", .feedback = false}, {},
              plain_factory<NoStepping>()});
  layers.add({"capture-point",
              "next foot placement moved by the capture point's offset at the boundary, within the leg's reach, "
              "without crossing",
              SteppingTraits{.reference = "Pratt et al. 2006 (capture point), the step rule target = commanded + k "
                                          "(xi - xi_nominal); the offset at the boundary, not predicted to touchdown"},
              capture_point_options_schema().descriptors(),
              typed_factory<CapturePointStepping>(capture_point_options_schema())});
  layers.add({"step-timing",
              "next foot placement and step duration from the measured DCM through one small QP at the boundary, "
              "within the leg's reach, without crossing",
              SteppingTraits{.reference = "Khadiv, Herzog, Moosavian, Righetti 2020 (step timing adaptation): the "
                                          "location / duration / DCM-offset QP, solved once per boundary (not every "
                                          "tick), the plan's own nominal offset, the offset the stance sole's ZMP can "
                                          "answer left to it, our weights",
                             .moves_timing = true},
              step_timing_options_schema().descriptors(),
              typed_factory<StepTimingStepping>(step_timing_options_schema())});
}

}  // namespace pedilab
