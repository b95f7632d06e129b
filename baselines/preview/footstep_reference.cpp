// The footstep reference ZMP of preview control (see footstep_reference.hpp).
#include "baselines/preview/footstep_reference.hpp"

#include <algorithm>

namespace pedilab {

void sample_footstep_reference(const Feet& start_feet, std::span<const StepCommand> commands,
                               double dt, double double_support_share, int count,
                               std::array<std::vector<double>, 2>& out) {
  for (auto& axis : out) axis.resize(static_cast<std::size_t>(count));
  Feet feet = start_feet;
  std::size_t index = 0;
  double begin = 0.0;  // start time of commands[index]
  bool past_end = false;
  DesiredZmpEnds ends = desired_zmp_ends(commands[0], feet);
  for (int k = 0; k < count; ++k) {
    const double t = k * dt;
    // Move on to the command containing t (times within 1 ns of a boundary belong to the next).
    while (!past_end && t >= begin + commands[index].T - 1e-9) {
      begin += commands[index].T;
      if (commands[index].foot != StepFoot::Stay) feet.of(commands[index].foot) = commands[index].target;
      if (index + 1 == commands.size()) {
        past_end = true;  // beyond the queue: hold the last value
      } else {
        ends = desired_zmp_ends(commands[++index], feet);
      }
    }
    Eigen::Vector2d value = ends.end;
    if (!past_end) {
      const double u = std::min(1.0, (t - begin) / (double_support_share * commands[index].T));
      value = ends.start + u * (ends.end - ends.start);
    }
    out[0][static_cast<std::size_t>(k)] = value.x();
    out[1][static_cast<std::size_t>(k)] = value.y();
  }
}

}  // namespace pedilab
