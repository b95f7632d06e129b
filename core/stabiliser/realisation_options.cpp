#include "core/stabiliser/realisation_options.hpp"

#include <algorithm>
#include <numbers>

namespace pedilab {

RealisationGains realisation_gains(const RealisationOptions& o, const StabiliserSettings& s) {
  RealisationGains g;
  g.wrench_filter = 2.0 * std::numbers::pi * o.wrench_filter_hz;
  g.zmp_margin = o.zmp_margin_share * 0.5 * std::min(s.sole.length, s.sole.width);
  g.ankle_limit_share = o.ankle_limit_share;
  g.foot_damping_bandwidth = 2.0 * std::numbers::pi * o.foot_damping_hz;
  g.tilt_return_time = o.tilt_return_time;
  g.max_tilt = o.max_tilt_deg * std::numbers::pi / 180.0;
  g.force_difference_gain = o.force_difference_rate / s.weight();
  g.height_return_time = o.height_return_time;
  g.max_height_difference = o.max_height_difference_share * s.com_height;
  g.com_admittance = o.com_admittance * s.omega();
  g.com_return_time = o.com_return_time;
  g.max_com_offset = o.max_com_offset_share * 0.5 * s.sole.length;
  g.landing_speed = o.landing_speed;
  g.max_landing_depth = o.max_landing_depth_share * s.com_height;
  g.touchdown_dwell = 1e-3 * o.touchdown_dwell_ms;
  check_realisation_gains(g);
  return g;
}

}  // namespace pedilab
