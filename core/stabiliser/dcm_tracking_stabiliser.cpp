#include "core/stabiliser/dcm_tracking_stabiliser.hpp"

#include <cmath>

namespace pedilab {

OptionsSchema<DcmTrackingOptions> dcm_tracking_options_schema() {
  OptionsSchema<DcmTrackingOptions> schema;
  schema.real("dcm_gain", &DcmTrackingOptions::dcm_gain,
              {.lower = 1.0, .upper = 10.0, .lower_open = true,
               .doc = "k_xi: desired ZMP moved k_xi times the DCM error (> 1: the error converges)"})
      .real("dcm_integral_gain", &DcmTrackingOptions::dcm_integral_gain,
            {.lower = 0.0, .upper = 10.0, .doc = "k_i: on the DCM error's moving average"})
      .real("integrator_time_constant", &DcmTrackingOptions::integrator_time_constant,
            {.lower = 0.01, .upper = 60.0, .unit = "s", .doc = "T_i: the moving average's time constant"});
  add_realisation_options(schema, [](DcmTrackingOptions& o) -> RealisationOptions& { return o.realisation; });
  return schema;
}

Eigen::Vector2d reference_dcm(const BalanceReference& r, const StabiliserSettings& s) {
  const double omega = std::sqrt(s.gravity / (r.com.z() - s.ground_height));
  return r.com.head<2>() + r.com_velocity.head<2>() / omega;
}

DcmTrackingStabiliser::DcmTrackingStabiliser(const StabiliserSettings& settings, const DcmTrackingOptions& options)
    : StabiliserWith(settings), options_(options), gains_(realisation_gains(options.realisation, settings)) {}

void DcmTrackingStabiliser::reset_state(const BalanceReference&, const BalanceMeasurement&, DcmTrackingWorkspace& ws) const {
  ws.average_error.setZero();
  ws.realisation.clear();
}

void DcmTrackingStabiliser::stabilise(const BalanceReference& r, const BalanceMeasurement& m, DcmTrackingWorkspace& ws,
                                    BalanceCommand& out) const {
  const Eigen::Vector2d error = m.dcm() - reference_dcm(r, settings());
  if (m.feet[0].contact || m.feet[1].contact) {
    ws.average_error += settings().control_period / options_.integrator_time_constant * (error - ws.average_error);
  }
  const Eigen::Vector2d desired = r.zmp + options_.dcm_gain * error + options_.dcm_integral_gain * ws.average_error;
  out.dcm_error = error;
  realise_zmp(settings(), gains_, r, m, desired, ws.realisation, out);
}

}  // namespace pedilab
