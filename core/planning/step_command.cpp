#include "core/planning/step_command.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

const char* to_string(StepFoot foot) {
  switch (foot) {
    case StepFoot::Left: return "L";
    case StepFoot::Right: return "R";
    case StepFoot::Stay: return "S";
  }
  return "?";
}

std::optional<FieldError> check_step_command(const StepCommand& c) {
  auto bad = [](const char* key, const std::string& why) { return FieldError{key, why}; };
  if (!c.target.allFinite()) return bad("target", "must be finite numbers");
  if (!std::isfinite(c.yaw)) return bad("yaw_deg", "must be a finite number");
  if (!std::isfinite(c.T) || !(c.T > 0.0)) return bad("T", fmt::format("must be > 0, got {}", c.T));
  if (!std::isfinite(c.beta) || !(c.beta > 0.0)) {
    return bad("beta", fmt::format("must be > 0, got {}", c.beta));
  }
  if (!std::isfinite(c.lift) || c.lift < 0.0) {
    return bad("lift", fmt::format("must be >= 0, got {}", c.lift));
  }
  if (!c.alpha.allFinite() || (c.alpha.array() < 0.0).any()) {
    return bad("alpha", fmt::format("must be two numbers >= 0, got [{}, {}]", c.alpha.x(), c.alpha.y()));
  }
  if (!std::isfinite(c.com_height) || !(c.com_height > 0.0)) {
    return bad("com_height", fmt::format("must be > 0, got {}", c.com_height));
  }
  const char* axis_key[2] = {"weights.x", "weights.y"};
  for (int a = 0; a < 2; ++a) {
    const auto& w = c.weights[static_cast<std::size_t>(a)];
    for (double q : {w.q1, w.q2, w.q3, w.q4}) {
      if (!std::isfinite(q) || !(q > 0.0)) {
        return bad(axis_key[a], fmt::format("must be four numbers > 0, got [{}, {}, {}, {}]", w.q1,
                                            w.q2, w.q3, w.q4));
      }
    }
  }
  return std::nullopt;
}

}  // namespace pedilab
