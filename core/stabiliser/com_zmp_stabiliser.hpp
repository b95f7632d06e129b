#pragma once
// com-zmp: Sugihara's COM-ZMP regulator (T. Sugihara, "Standing stabilizability and stepping
// maneuver in planar bipedalism based on the best COM-ZMP regulator", ICRA 2009), per axis:
//   p_d = p_ref + (1 + q1 q2) (c - c_ref) + (q1 + q2) / omega (c' - c_ref'),
// which places the closed-loop LIPM poles at -q1 omega and -q2 omega; the ZMP is then saturated
// in the support region (here: the shared force layer's contact support, zmp_realisation.hpp,
// which also realises it). With q1 = 1 the regulator is (1 + q2) times the DCM error: its
// saturated form stabilises every state whose DCM lies in the support, the largest set any
// ZMP-bounded regulator can (the capturable region); we take that as the "best" choice, q1 = 1, by
// our own derivation (the paper's text was not available to check it against). Departures: the
// stepping maneuver of the paper (a step when the state leaves that region) is not here (the
// stepping layer's job); the force layer is Kajita 2010's.

#include "core/planning/options.hpp"
#include "core/stabiliser/realisation_options.hpp"
#include "core/stabiliser/stabiliser.hpp"

namespace pedilab {

struct ComZmpOptions {
  double q1 = 1.0;
  double q2 = 1.0;
  RealisationOptions realisation;
};

OptionsSchema<ComZmpOptions> com_zmp_options_schema();

struct ComZmpWorkspace : StabiliserWorkspace {
  RealisationState realisation;
};

class ComZmpStabiliser final : public StabiliserWith<ComZmpWorkspace> {
 public:
  ComZmpStabiliser(const StabiliserSettings& settings, const ComZmpOptions& options);

 protected:
  void reset_state(const BalanceReference& reference, const BalanceMeasurement& measured, ComZmpWorkspace& workspace) const override;
  void stabilise(const BalanceReference& reference, const BalanceMeasurement& measured, ComZmpWorkspace& workspace,
               BalanceCommand& out) const override;

 private:
  ComZmpOptions options_;
  RealisationGains gains_;
};

}  // namespace pedilab
