#include "baselines/mpc/herdt_options.hpp"

namespace pedilab {

OptionsSchema<HerdtOptions> herdt_options_schema() {
  OptionsSchema<HerdtOptions> s;
  // The lower end of reach.outward and the upper end of reach.clearance keep a lateral landing
  // range on every shipped robot at the other's default (tests/conformance/option_range_test.cpp):
  // the landing's lateral distance runs from the robot's narrowest stance plus the clearance to
  // reach.outward, and a planner whose range is empty is refused at creation; the humanoid's
  // 0.12 m narrowest stance (its robot.yaml), the wider one, leaves 0.13 m to 0.18 m at the
  // defaults. A robot standing wider is refused so.
  s.integer("horizon_steps", &HerdtOptions::horizon_steps,
            {.lower = 2, .upper = 64, .unit = "", .doc = "N, periods in the receding horizon"});
  s.real("period", &HerdtOptions::period,
         {.lower = 0.01, .upper = 0.5, .unit = "s",
          .doc = "sampling period of the horizon; the jerk is constant over it"});
  s.real("weights.velocity", [](HerdtOptions& o) -> double& { return o.weights.velocity; },
         {.lower = 0.0, .upper = 1e6, .unit = "",
          .doc = "alpha: weight of the squared COM velocity error to the reference"});
  s.real("weights.zmp", [](HerdtOptions& o) -> double& { return o.weights.zmp; },
         {.lower = 0.0, .upper = 1e6, .unit = "",
          .doc = "beta: weight of the squared ZMP distance to the footsteps' centres"});
  s.real("weights.jerk", [](HerdtOptions& o) -> double& { return o.weights.jerk; },
         {.lower = 0.0, .upper = 1e3, .lower_open = true, .unit = "", .doc = "gamma: weight of the squared COM jerk",
          .log_scale = true});
  s.real("reach.forward", [](HerdtOptions& o) -> double& { return o.reach.forward; },
         {.lower = 0.0, .upper = 1.0, .unit = "m", .doc = "a landing at most this far ahead of the support foot"});
  s.real("reach.backward", [](HerdtOptions& o) -> double& { return o.reach.backward; },
         {.lower = 0.0, .upper = 1.0, .unit = "m", .doc = "a landing at most this far behind the support foot"});
  s.real("reach.outward", [](HerdtOptions& o) -> double& { return o.reach.outward; },
         {.lower = 0.14, .upper = 1.0, .unit = "m",
          .doc = "the largest lateral distance of a landing from the support foot"});
  s.real("reach.clearance", [](HerdtOptions& o) -> double& { return o.reach.clearance; },
         {.lower = 0.0, .upper = 0.05, .unit = "m",
          .doc = "no crossing: a landing at least this much wider than the robot's narrowest stance (robot.yaml "
                 "narrowest_stance, else the soles side by side)"});
  s.real("double_support_share", &HerdtOptions::double_support_share,
         {.lower = 0.0, .upper = 1.0, .unit = "",
          .doc = "L/R steps: share of T in double support before the support sole alone"});
  s.real("margin", &HerdtOptions::margin,
         {.lower = 0.0, .upper = 0.03, .unit = "m", .doc = "kept from every support polygon edge at the samples"});
  s.integer("max_iterations", &HerdtOptions::max_iterations,
            {.lower = 1, .upper = 10000, .unit = "",
             .doc = "active-set changes per horizon QP before it counts as not solved"});
  return s;
}

}  // namespace pedilab
