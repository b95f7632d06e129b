#include "baselines/mpc/mpc_options.hpp"

namespace pedilab {

OptionsSchema<MpcOptions> mpc_options_schema() {
  OptionsSchema<MpcOptions> s;
  // The lower ends of horizon_steps and period, and the upper end of weights.zmp, are where the
  // shipped scenarios stop solving (tests/conformance/option_range_test.cpp): a horizon shorter
  // than about one step (5 periods of 0.1 s, or 16 periods of 0.025 s) cannot steer the LIPM's
  // unstable mode, and ZMP tracking 3e11 times the jerk weight and more holds the ZMP on its
  // reference but not the COM; every scenario's COM then left the leg's reach of the support.
  s.integer("horizon_steps", &MpcOptions::horizon_steps,
            {.lower = 6, .upper = 64, .unit = "", .doc = "N, periods in the receding horizon"});
  s.real("period", &MpcOptions::period,
         {.lower = 0.03, .upper = 0.5, .unit = "s",
          .doc = "sampling period of the horizon; the jerk is constant over it"});
  s.real("weights.jerk", [](MpcOptions& o) -> double& { return o.weights.jerk; },
         {.lower = 0.0, .upper = 1e3, .lower_open = true, .unit = "", .doc = "weight of the squared COM jerk",
          .log_scale = true});
  s.real("weights.zmp", [](MpcOptions& o) -> double& { return o.weights.zmp; },
         {.lower = 0.0, .upper = 3e5, .unit = "", .doc = "weight of the squared ZMP error to the footstep reference"});
  s.real("weights.velocity", [](MpcOptions& o) -> double& { return o.weights.velocity; },
         {.lower = 0.0, .upper = 1e6, .unit = "",
          .doc = "weight of the squared COM velocity error to the steps' mean velocity"});
  s.real("double_support_share", &MpcOptions::double_support_share,
         {.lower = 0.0, .upper = 1.0, .unit = "",
          .doc = "L/R steps: share of T in double support before the support sole alone"});
  s.real("margin", &MpcOptions::margin,
         {.lower = 0.0, .upper = 0.03, .unit = "m", .doc = "kept from every support polygon edge at the samples"});
  s.integer("max_iterations", &MpcOptions::max_iterations,
            {.lower = 1, .upper = 10000, .unit = "",
             .doc = "active-set changes per horizon QP before it counts as not solved"});
  return s;
}

}  // namespace pedilab
