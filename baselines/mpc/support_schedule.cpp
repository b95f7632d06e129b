// The mpc horizon's support polygons and references from the footstep queue (see support_schedule.hpp).
#include "baselines/mpc/support_schedule.hpp"

#include <algorithm>
#include <limits>

#include "core/planning/foot_support.hpp"
#include "core/planning/step_targets.hpp"

namespace pedilab {

namespace {

// Times within 1 ns of a phase boundary are on it (sample times are sums of periods).
constexpr double kBoundary = 1e-9;

Eigen::Vector2d midpoint(const Feet& feet) { return 0.5 * (feet.left.head<2>() + feet.right.head<2>()); }

Feet feet_after(const StepCommand& c, Feet feet) {
  if (c.foot != StepFoot::Stay) {
    feet.of(c.foot) = c.target;
    feet.yaw_of(c.foot) = c.yaw;
  }
  return feet;
}

}  // namespace

HalfPlanes HalfPlanes::of(const SupportRegion& region) {
  HalfPlanes h;
  const int n = region.vertex_count();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = region.vertex(i);
    const Eigen::Vector2d edge = region.vertex((i + 1) % n) - a;
    const double length = edge.norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector2d outward(edge.y() / length, -edge.x() / length);  // counter-clockwise vertices
    h.normal[static_cast<std::size_t>(h.count)] = outward;
    h.offset[static_cast<std::size_t>(h.count)] = outward.dot(a);
    ++h.count;
  }
  return h;
}

double HalfPlanes::depth(const Eigen::Vector2d& p) const {
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    least = std::min(least, offset[static_cast<std::size_t>(i)] - normal[static_cast<std::size_t>(i)].dot(p));
  }
  return least;
}

QueueWalk::QueueWalk(std::span<const StepCommand> commands, double double_support_share,
                     bool first_in_single_support)
    : commands_(commands), share_(double_support_share), first_in_single_support_(first_in_single_support) {}

QueuePosition QueueWalk::at(double t) {
  while (!past_end_ && t > begin_ + commands_[index_].T + kBoundary) {
    begin_ += commands_[index_].T;
    if (++index_ == commands_.size()) past_end_ = true;
  }
  QueuePosition p{.command = index_, .begin = begin_, .past_end = past_end_};
  if (past_end_) return p;
  const StepCommand& c = commands_[index_];
  const bool same_support_again =
      index_ == 0 ? first_in_single_support_ : c.foot != StepFoot::Stay && commands_[index_ - 1].foot == c.foot;
  const double double_support = same_support_again ? 0.0 : share_ * c.T;
  const double into = t - begin_;
  p.single_support = c.foot != StepFoot::Stay && into >= double_support - kBoundary;
  if (c.foot != StepFoot::Stay && !p.single_support) p.progress = std::min(1.0, into / double_support);
  return p;
}

void sample_support_schedule(const Feet& start_feet, std::span<const StepCommand> commands, const SoleGeometry& sole,
                             double period, int count, double double_support_share, bool first_in_single_support,
                             std::vector<SupportSample>& out) {
  out.resize(static_cast<std::size_t>(count));
  QueueWalk walk(commands, double_support_share, first_in_single_support);
  Feet feet = start_feet;  // before commands[index]
  std::size_t index = 0;
  Eigen::Vector2d last_reference = desired_zmp_ends(commands[0], feet).end;
  for (int i = 0; i < count; ++i) {
    SupportSample& s = out[static_cast<std::size_t>(i)];
    s.time = (i + 1) * period;
    const QueuePosition q = walk.at(s.time);
    for (; index < q.command; ++index) {
      last_reference = desired_zmp_ends(commands[index], feet).end;
      feet = feet_after(commands[index], feet);
    }
    if (q.past_end) {
      s.polygon = HalfPlanes::of(double_support_region(feet, sole));
      s.zmp_reference = last_reference;
      s.velocity_reference.setZero();
      continue;
    }
    const StepCommand& c = commands[index];
    const DesiredZmpEnds ends = desired_zmp_ends(c, feet);
    if (q.single_support) {
      s.polygon = HalfPlanes::of(sole_region(feet, other_foot(c.foot), sole));
      s.zmp_reference = ends.end;
    } else {
      s.polygon = HalfPlanes::of(double_support_region(feet, sole));
      s.zmp_reference = ends.start + q.progress * (ends.end - ends.start);
    }
    s.velocity_reference = queue_velocity(c, feet);
  }
}

Eigen::Vector2d queue_velocity(const StepCommand& c, const Feet& feet) {
  if (c.foot == StepFoot::Stay) return Eigen::Vector2d::Zero();
  return (midpoint(feet_after(c, feet)) - midpoint(feet)) / c.T;
}

}  // namespace pedilab
