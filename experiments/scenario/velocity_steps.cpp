// Velocity commands -> step commands (the rule is in the header).
#include "experiments/scenario/velocity_steps.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace pedilab {

namespace {

// Interval starts within this of a command's time count as at it (a grid of 0.7 s reaches 2.1 s
// as 2.0999999999999996).
constexpr double kSameTime = 1e-9;
constexpr double kSameYaw = 1e-9;  // [rad]

double side_of(StepFoot foot) { return foot == StepFoot::Left ? 1.0 : -1.0; }

Eigen::Vector2d in_frame(double yaw, const Eigen::Vector2d& world) { return Eigen::Rotation2Dd(-yaw) * world; }

struct Walker {
  Feet feet;
  double width = 0.0;  // the initial stance's lateral width [m]
  StepFoot next = StepFoot::Left;
  std::vector<VelocityStep> steps;

  // The kicking foot lands turned by `turn` from the stance foot's heading, at the stance sole plus
  // (advance.x, +-width + advance.y) in the frame halfway between the two headings.
  void step(StepFoot kicking, const Eigen::Vector2d& advance, double turn) {
    const StepFoot stance = other_foot(kicking);
    const double stance_yaw = feet.yaw_of(stance);
    const double side = side_of(kicking);
    // No crossing: the kicking sole stays at least half the stance width out on its own side.
    const double lateral = std::max(side * (width * side + advance.y()), 0.5 * width);
    const Eigen::Vector2d offset = Eigen::Rotation2Dd(stance_yaw + 0.5 * turn) * Eigen::Vector2d(advance.x(), side * lateral);
    Eigen::Vector3d target = feet.of(stance);
    target.head<2>() += offset;
    feet.of(kicking) = target;
    feet.yaw_of(kicking) = stance_yaw + turn;
    steps.push_back({kicking, target, feet.yaw_of(kicking)});
    next = stance;
  }

  // The feet side by side at the width, with one heading (in the right foot's frame).
  bool side_by_side() const {
    const Eigen::Vector2d left = in_frame(feet.right_yaw, (feet.left - feet.right).head<2>());
    return std::abs(left.x()) <= kSameTime && std::abs(left.y() - width) <= kSameTime &&
           std::abs(yaw_difference(feet.left_yaw, feet.right_yaw)) <= kSameYaw;
  }

  // The foot behind in the walk's heading (or, level, the one due) closes beside the other,
  // turned to its heading.
  void close() {
    const double dx = in_frame(feet.heading(), (feet.left - feet.right).head<2>()).x();
    const StepFoot kicking = std::abs(dx) <= kSameTime ? next : (dx < 0.0 ? StepFoot::Left : StepFoot::Right);
    step(kicking, Eigen::Vector2d::Zero(), 0.0);
  }

  void stay() {
    const Eigen::Vector3d centre = 0.5 * (feet.left + feet.right);
    steps.push_back({StepFoot::Stay, {centre.x(), centre.y(), 0.0}, 0.0});
  }
};

}  // namespace

std::vector<VelocityStep> velocity_steps(const std::vector<VelocityCommand>& commands, const Feet& initial, double T) {
  if (commands.empty() || commands.front().t != 0.0 || !commands.back().stops() || !(T > 0.0)) {
    throw std::invalid_argument("velocity_steps: commands must start at t = 0 and end with a stop, T > 0");
  }
  Walker w;
  w.feet = initial;
  const Eigen::Vector2d stance = in_frame(initial.right_yaw, (initial.left - initial.right).head<2>());
  w.width = stance.y();
  if (!(w.width > 0.0)) throw std::invalid_argument("velocity_steps: the left sole must stand left of the right");
  for (const VelocityCommand& c : commands) {
    if (!c.stops()) {
      // The foot on the side the walk goes (or turns) to opens.
      const bool right = c.velocity.y() < 0.0 || (c.velocity.y() == 0.0 && c.yaw_rate < 0.0);
      w.next = right ? StepFoot::Right : StepFoot::Left;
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
      w.step(w.next, T * c.velocity, T * c.yaw_rate);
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
