#include "core/stabiliser/com_zmp_stabiliser.hpp"

#include <cmath>

#include "core/stabiliser/dcm_tracking_stabiliser.hpp"

namespace pedilab {

OptionsSchema<ComZmpOptions> com_zmp_options_schema() {
  OptionsSchema<ComZmpOptions> schema;
  schema.real("q1", &ComZmpOptions::q1,
              {.lower = 0.0, .upper = 10.0, .lower_open = true, .doc = "closed-loop pole -q1 omega (1: the best regulator)"})
      .real("q2", &ComZmpOptions::q2, {.lower = 0.0, .upper = 10.0, .lower_open = true, .doc = "closed-loop pole -q2 omega"});
  add_realisation_options(schema, [](ComZmpOptions& o) -> RealisationOptions& { return o.realisation; });
  return schema;
}

ComZmpStabiliser::ComZmpStabiliser(const StabiliserSettings& settings, const ComZmpOptions& options)
    : StabiliserWith(settings), options_(options), gains_(realisation_gains(options.realisation, settings)) {}

void ComZmpStabiliser::reset_state(const BalanceReference&, const BalanceMeasurement&, ComZmpWorkspace& ws) const {
  ws.realisation.clear();
}

void ComZmpStabiliser::stabilise(const BalanceReference& r, const BalanceMeasurement& m, ComZmpWorkspace& ws,
                               BalanceCommand& out) const {
  const double omega = std::sqrt(settings().gravity / (r.com.z() - settings().ground_height));
  const double q1 = options_.q1, q2 = options_.q2;
  const Eigen::Vector2d position_error = m.com.position.head<2>() - r.com.head<2>();
  const Eigen::Vector2d velocity_error = m.com.velocity.head<2>() - r.com_velocity.head<2>();
  const Eigen::Vector2d desired = r.zmp + (1.0 + q1 * q2) * position_error + (q1 + q2) / omega * velocity_error;
  out.dcm_error = m.dcm() - reference_dcm(r, settings());
  realise_zmp(settings(), gains_, r, m, desired, ws.realisation, out);
}

}  // namespace pedilab
