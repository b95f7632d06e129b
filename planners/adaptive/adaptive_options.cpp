#include "planners/adaptive/adaptive_options.hpp"

namespace pedilab {

OptionsSchema<AdaptiveOptions> adaptive_options_schema() {
  OptionsSchema<AdaptiveOptions> s;
  s.real("span_decades", &AdaptiveOptions::span_decades,
         {.lower = 0.0, .upper = kMaxSpanDecades, .unit = "decades",
          .doc = "the ZMP-end weights q1, q2 are scaled by 10^-span .. 10^span against q3, q4; 0: bcr"});
  s.integer("candidates_each_side", &AdaptiveOptions::candidates_each_side,
            {.lower = 0, .upper = kMaxCandidatesEachSide, .unit = "",
             .doc = "log-spaced candidates on each side of the command's weights, per axis; 0: bcr"});
  s.real("required_margin", &AdaptiveOptions::required_margin,
         {.lower = 0.0, .upper = 0.03, .unit = "m",
          .doc = "predicted ZMP margin to the support region below which a candidate pays the trade-off"});
  s.real("tradeoff", &AdaptiveOptions::tradeoff,
         {.lower = 0.0, .upper = 1e4, .unit = "",
          .doc = "score = goal cost + tradeoff * max(0, required_margin - margin), both in m",
          .log_scale = true});
  s.real("goal_slack", &AdaptiveOptions::goal_slack,
         {.lower = 0.0, .upper = 1.0, .unit = "m",
          .doc = "the most goal cost a candidate may add to the command's own weights' (the COM must not be lost)"});
  return s;
}

}  // namespace pedilab
