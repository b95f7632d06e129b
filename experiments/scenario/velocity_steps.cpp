// Velocity commands -> step commands (the rule is in the header).
#include "experiments/scenario/velocity_steps.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedilab {

namespace {

// Interval starts within this of a command's time count as at it (a grid of 0.7 s reaches 2.1 s
// as 2.0999999999999996).
constexpr double kSameTime = 1e-9;

double side_of(StepFoot foot) { return foot == StepFoot::Left ? 1.0 : -1.0; }

struct Walker {
  Feet feet;
  double width = 0.0;  // the initial stance's lateral width [m]
  StepFoot next = StepFoot::Left;
  std::vector<VelocityStep> steps;

  Eigen::Vector3d& foot(StepFoot f) { return f == StepFoot::Left ? feet.left : feet.right; }

  void step(StepFoot kicking, const Eigen::Vector2d& advance) {
    const Eigen::Vector3d& stance = foot(other_foot(kicking));
    Eigen::Vector3d target = stance;
    target.x() += advance.x();
    const double side = side_of(kicking);
    // No crossing: the kicking sole stays at least half the stance width out on its own side.
    const double lateral = std::max(side * (width * side + advance.y()), 0.5 * width);
    target.y() += side * lateral;
    foot(kicking) = target;
    steps.push_back({kicking, target});
    next = other_foot(kicking);
  }

  bool side_by_side() const {
    return std::abs(feet.left.x() - feet.right.x()) <= kSameTime &&
           std::abs((feet.left.y() - feet.right.y()) - width) <= kSameTime;
  }

  // The foot behind (or, level, the one due) closes beside the other.
  void close() {
    const double dx = feet.left.x() - feet.right.x();
    step(std::abs(dx) <= kSameTime ? next : (dx < 0.0 ? StepFoot::Left : StepFoot::Right), Eigen::Vector2d::Zero());
  }

  void stay() {
    const Eigen::Vector3d centre = 0.5 * (feet.left + feet.right);
    steps.push_back({StepFoot::Stay, {centre.x(), centre.y(), 0.0}});
  }
};

}  // namespace

std::vector<VelocityStep> velocity_steps(const std::vector<VelocityCommand>& commands, const Feet& initial, double T) {
  if (commands.empty() || commands.front().t != 0.0 || !commands.back().stops() || !(T > 0.0)) {
    throw std::invalid_argument("velocity_steps: commands must start at t = 0 and end with a stop, T > 0");
  }
  Walker w;
  w.feet = initial;
  w.width = initial.left.y() - initial.right.y();
  if (!(w.width > 0.0)) throw std::invalid_argument("velocity_steps: the left sole must stand left of the right");
  for (const VelocityCommand& c : commands) {
    if (!c.stops()) {
      w.next = c.velocity.y() < 0.0 ? StepFoot::Right : StepFoot::Left;
      break;
    }
  }
  const double end = commands.back().t;
  std::size_t in_force = 0;
  int k = 0;
  for (double t = 0.0; t < end - kSameTime; t = ++k * T) {
    while (in_force + 1 < commands.size() && commands[in_force + 1].t <= t + kSameTime) ++in_force;
    const VelocityCommand& c = commands[in_force];
    if (!c.stops()) {
      w.step(w.next, T * c.velocity);
    } else if (!w.side_by_side()) {
      w.close();
    } else {
      w.stay();
    }
  }
  if (!w.side_by_side()) w.close();
  w.stay();
  w.stay();
  return w.steps;
}

}  // namespace pedilab
