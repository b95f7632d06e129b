#pragma once
// dcm-tracking: DCM tracking with an integral term, after Caron, Kheddar, Tempier, "Stair climbing
// stabilization of the HRP-4 humanoid robot using whole-body admittance control" (ICRA 2019;
// lipm_walking_controller's Stabilizer) and Englsberger et al. 2015 (DCM tracking):
//   e = xi - xi_ref,  xi = c + c'/omega (estimated),  xi_ref = c_ref + c_ref'/omega_ref;
//   e_avg' = (e - e_avg) / T_i (Caron's moving-average integrator, held while no sole is loaded);
//   p_d = p_ref + k_xi e + k_i e_avg,
// so that without saturation and with the ZMP realised, e' = omega (1 - k_xi) e - omega k_i e_avg:
// k_xi > 1 makes the DCM error converge. p_d then goes through the shared force layer
// (zmp_realisation.hpp: the support from contact with the ankles' torque limits, Kajita 2010's
// distribution, foot damping and force difference control, Caron's COM admittance, landing by
// contact).
// Departures: Caron forms the desired COM acceleration and wrench and distributes it by a QP over
// the contact wrench cones; here the balance law is in ZMP form (the same law on the LIPM: p_d =
// c - c''_d / omega^2) and the distribution is Kajita's closed form; no vertical drift control;
// Caron's CoP tasks are whole-body QP tasks, here sole-orientation targets of the IK.

#include "core/planning/options.hpp"
#include "core/stabiliser/realisation_options.hpp"
#include "core/stabiliser/stabiliser.hpp"

namespace pedilab {

struct DcmTrackingOptions {
  double dcm_gain = 2.0;                  // k_xi
  double dcm_integral_gain = 0.5;         // k_i
  double integrator_time_constant = 2.0;  // T_i [s]
  RealisationOptions realisation;
};

OptionsSchema<DcmTrackingOptions> dcm_tracking_options_schema();

struct DcmTrackingWorkspace : StabiliserWorkspace {
  Eigen::Vector2d average_error = Eigen::Vector2d::Zero();
  RealisationState realisation;
};

class DcmTrackingStabiliser final : public StabiliserWith<DcmTrackingWorkspace> {
 public:
  DcmTrackingStabiliser(const StabiliserSettings& settings, const DcmTrackingOptions& options);

 protected:
  void reset_state(const BalanceReference& reference, const BalanceMeasurement& measured,
               DcmTrackingWorkspace& workspace) const override;
  void stabilise(const BalanceReference& reference, const BalanceMeasurement& measured, DcmTrackingWorkspace& workspace,
               BalanceCommand& out) const override;

 private:
  DcmTrackingOptions options_;
  RealisationGains gains_;
};

// The reference's DCM: its COM plus its COM velocity over omega at its own height.
Eigen::Vector2d reference_dcm(const BalanceReference& reference, const StabiliserSettings& settings);

}  // namespace pedilab
