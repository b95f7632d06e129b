#pragma once
// One joint's torque figures in metrics.json (plan --whole-body and drive): its peak |tau| and when,
// and its largest ratio to its own limit, with the limit and what sets it.

#include <nlohmann/json.hpp>

#include "core/robot/torque_peak.hpp"

namespace pedilab {

inline nlohmann::json torque_peak_json(const TorquePeak& p) {
  return {{"peak", p.peak},   {"time", p.time},   {"ratio", p.ratio},
          {"ratio_time", p.ratio_time}, {"limit", p.limit}, {"limit_source", p.limit_source}};
}

}  // namespace pedilab
