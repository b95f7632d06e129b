#pragma once
// What the mpc-herdt horizon knows of the future at each sample when the footsteps are decided in
// its QP: which foot positions the ZMP is tied to, and the velocity reference.
//
// The queue is walked as mpc's (support_schedule.hpp, QueueWalk: the same phases, the same double
// support rule). The step commands give the timing and the foot that steps; where each kicking
// foot lands is a "landing", which the QP decides if a sample of its window depends on it. At
// each sample the ZMP is tied to a convex combination of the feet, weight(0) left + weight(1) right:
//   L/R double support: from the kicking sole centre to the support sole centre, linearly (as mpc's
//                       ZMP reference), the region the hull of both soles;
//   L/R single support: the support sole centre, the region that sole;
//   S commands and beyond the queue: the feet's midpoint, the region the hull of both soles.
// Where every foot the sample depends on is known now (the request's feet: the current interval),
// the region is that sole or hull, fixed. Where a landing is involved, the hull of two soles is not
// linear in them: the ZMP is held in a sole-sized rectangle around the combination instead (a
// sole that slides from one foot to the other in double support, centred between them in S),
// which lies inside the hull: the QP stays a QP, the ZMP is held more tightly than needed there.
// Entry guard: the contract lifts the foot at the ZMP's first entry into the support sole and
// holds the ZMP there from then on (finish_interval); a ZMP that entered during the double support
// and left again (as one drawn to the inner edge by the velocity cost does, where the soles are
// 1 cm apart) would break the plan's own support region. So the current interval's double support
// keeps the ZMP out of the support sole's range on one axis (laterally if it can: the soles never
// overlap there) where it starts outside it on the kicking sole's side, by a half-plane at the
// range's edge held with the margin like every edge (between the samples the ZMP may bulge by
// less). One axis suffices: entry needs both. It enters when the double support ends, as the
// schedule has it. A ZMP beyond the support sole's far side (outside the hull) is not held.
// Velocity reference: `velocity` if given, else the mean velocity of the commanded feet's midpoint
// over the command containing the sample (queue_velocity), 0 for S commands and beyond the queue.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "baselines/mpc/support_schedule.hpp"
#include "core/geometry/support_region.hpp"
#include "core/planning/planner.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

// A foot's position at some instant: a landing of the queue (index into the landings) or, for a
// foot that has not stepped since the request, the request's position.
struct FootRef {
  Eigen::Vector2d fixed = Eigen::Vector2d::Zero();  // the request's position (landing < 0)
  int landing = -1;
};

struct FootstepSample {
  double time = 0.0;                                // since the start of commands[0] [s]
  std::array<FootRef, 2> feet;                      // left, right
  Eigen::Vector2d weight = Eigen::Vector2d::Zero();  // of the left and the right foot; sum 1
  // Every foot with a weight (both for a hull) is the request's: `polygon` is the region in the
  // world frame. Otherwise `polygon` is the sole around its centre (the origin), to be centred
  // on the combination.
  bool fixed_region = true;
  HalfPlanes polygon;
  HalfPlanes entry_guard;  // held with the margin too; empty but in the current double support
  Eigen::Vector2d velocity_reference = Eigen::Vector2d::Zero();
};

// Where a kicking foot lands: at the end of its command, relative to the support foot there.
struct Landing {
  std::size_t command = 0;
  StepFoot foot = StepFoot::Left;
  double time = 0.0;                                   // the end of its command
  FootRef support;                                     // the other foot while it swings
  Eigen::Vector2d commanded = Eigen::Vector2d::Zero();  // the command's target
};

// Fills samples[i] for t = (i + 1) period, i < count, and the landings before the last sample
// (commands not empty, period > 0, double_support_share in [0, 1]); `start_zmp` is the ZMP at
// t = 0. Both keep their capacity.
void sample_footstep_schedule(const Feet& feet, std::span<const StepCommand> commands, const SoleGeometry& sole,
                              double period, int count, double double_support_share, bool first_in_single_support,
                              const Eigen::Vector2d& start_zmp, const VelocityReference* velocity,
                              std::vector<FootstepSample>& samples, std::vector<Landing>& landings);

}  // namespace pedilab
