// The mpc-herdt horizon's samples and landings from the footstep queue (see footstep_schedule.hpp).
#include "baselines/mpc/footstep_schedule.hpp"

namespace pedilab {

namespace {

std::size_t side(StepFoot foot) { return foot == StepFoot::Left ? 0 : 1; }

bool known(const FootRef& f) { return f.landing < 0; }

// A half-plane that keeps the ZMP on the side of the support sole's range it starts on, where the
// kicking sole is too (between the feet): laterally if it starts outside the lateral range (the
// soles never overlap there: no crossing), else along x. One axis suffices: the contract's entry
// needs both. A ZMP beyond the support sole's far side (outside the hull) is not held.
void guard_entry(const Eigen::Vector3d& support, const Eigen::Vector3d& kicking, const SoleGeometry& sole,
                 const Eigen::Vector2d& start_zmp, HalfPlanes& guard) {
  guard.count = 0;
  for (const int a : {1, 0}) {
    const Range range = sole_range(support(a), sole, a);
    const bool below = start_zmp(a) < range.lower && kicking(a) < range.lower;
    const bool above = start_zmp(a) > range.upper && kicking(a) > range.upper;
    if (!below && !above) continue;
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    normal(a) = below ? 1.0 : -1.0;
    guard.normal[0] = normal;
    guard.offset[0] = below ? range.lower : -range.upper;
    guard.count = 1;
    return;
  }
}

}  // namespace

void sample_footstep_schedule(const Feet& start_feet, std::span<const StepCommand> commands, const SoleGeometry& sole,
                              double period, int count, double double_support_share, bool first_in_single_support,
                              const Eigen::Vector2d& start_zmp, const VelocityReference* velocity,
                              std::vector<FootstepSample>& samples, std::vector<Landing>& landings) {
  samples.resize(static_cast<std::size_t>(count));
  landings.clear();
  QueueWalk walk(commands, double_support_share, first_in_single_support);
  std::array<FootRef, 2> feet{FootRef{start_feet.left.head<2>(), -1}, FootRef{start_feet.right.head<2>(), -1}};
  Feet commanded = start_feet;  // the feet before commands[index] as commanded: the velocity reference's
  std::size_t index = 0;
  double end = 0.0;  // of the commands before commands[index]
  const HalfPlanes sole_around_origin = HalfPlanes::of(SupportRegion::sole(Eigen::Vector2d::Zero(), sole));
  for (int i = 0; i < count; ++i) {
    FootstepSample& s = samples[static_cast<std::size_t>(i)];
    s.time = (i + 1) * period;
    const QueuePosition q = walk.at(s.time);
    for (; index < q.command; ++index) {  // the commands that ended before this sample
      const StepCommand& c = commands[index];
      end += c.T;
      if (c.foot == StepFoot::Stay) continue;
      landings.push_back({.command = index, .foot = c.foot, .time = end, .support = feet[side(other_foot(c.foot))],
                          .commanded = c.target.head<2>()});
      feet[side(c.foot)] = FootRef{c.target.head<2>(), static_cast<int>(landings.size()) - 1};
      commanded.of(c.foot) = c.target;
    }
    s.feet = feet;
    s.entry_guard.count = 0;
    const FootRef& left = feet[0];
    const FootRef& right = feet[1];
    const bool stays = q.past_end || commands[index].foot == StepFoot::Stay;
    if (!stays && q.single_support) {
      const std::size_t support = side(other_foot(commands[index].foot));
      s.weight = Eigen::Vector2d::Zero();
      s.weight(static_cast<Eigen::Index>(support)) = 1.0;
      s.fixed_region = known(feet[support]);
      s.polygon = s.fixed_region ? HalfPlanes::of(SupportRegion::sole(feet[support].fixed, sole)) : sole_around_origin;
    } else {
      if (stays) {
        s.weight = Eigen::Vector2d(0.5, 0.5);
      } else {
        const StepFoot kicking = commands[index].foot;
        s.weight(static_cast<Eigen::Index>(side(kicking))) = 1.0 - q.progress;
        s.weight(static_cast<Eigen::Index>(side(other_foot(kicking)))) = q.progress;
      }
      s.fixed_region = known(left) && known(right);
      s.polygon = s.fixed_region ? HalfPlanes::of(SupportRegion::hull_of_soles(left.fixed, right.fixed, sole))
                                 : sole_around_origin;
      if (!stays && index == 0) {
        guard_entry(start_feet.of(other_foot(commands[0].foot)), start_feet.of(commands[0].foot), sole, start_zmp,
                    s.entry_guard);
      }
    }
    if (velocity) {
      s.velocity_reference = velocity->at(s.time);
    } else {
      s.velocity_reference = q.past_end ? Eigen::Vector2d::Zero() : queue_velocity(commands[index], commanded);
    }
  }
}

}  // namespace pedilab
