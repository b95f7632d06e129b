#pragma once
// What the mpc horizon knows of the future at each of its samples, from the footstep queue: the
// support polygon the ZMP must stay in (as half-planes) and the references of its cost.
//
// The queue is walked as preview's footstep reference walks it (preview/footstep_reference.hpp):
// commands[0] starts at t = 0, each kicking foot lands on its target at the end of its command,
// and beyond the queue the final stance holds. Within an L/R command of length T:
//   t - begin <  share T: double support, the hull of both soles; the ZMP reference moves linearly
//                         from the kicking sole centre to the support sole centre (eq. (25)-(26));
//   t - begin >= share T: the support sole; the reference at the support sole centre;
// S commands: the hull of both soles, the reference at the COM target. Beyond the queue: the hull of
// the final feet, the last reference. An instant on a boundary belongs to the phase it ends (the end
// of an L/R command is in its support sole, as the planned support region there), except the end of
// double support, which belongs to single support (the ZMP is in the support sole by then).
// The velocity reference (Herdt et al. 2010's commanded velocity) is the mean velocity of the feet's
// midpoint over the command containing the sample, 0 for S commands and beyond the queue.
// No double support at all (single support from the command's start, the reference on the support
// sole centre) where no weight has to move: for commands[0] if `first_in_single_support` (the
// caller's test that the ZMP starts inside the support sole: the contract then lifts the foot at
// t = 0, its first entry, and the planned support region is the sole from the start); for a later
// L/R command if the one before it was supported by the same foot (the step variation), whose ZMP
// ends in that sole. A double-support excursion toward the kicking foot would leave the sole there.

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"
#include "core/planning/step_command.hpp"

namespace pedilab {

// A convex polygon as half-planes normal . p <= offset, normals outward and of unit length.
struct HalfPlanes {
  std::array<Eigen::Vector2d, SupportRegion::kMaxVertices> normal{};
  std::array<double, SupportRegion::kMaxVertices> offset{};
  int count = 0;

  static HalfPlanes of(const SupportRegion& region);
  // min over the half-planes of offset - normal . p: the signed distance to the boundary inside.
  double depth(const Eigen::Vector2d& p) const;
};

struct SupportSample {
  double time = 0.0;  // since the start of commands[0] [s]
  HalfPlanes polygon;
  Eigen::Vector2d zmp_reference = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_reference = Eigen::Vector2d::Zero();
};

// Fills out[i] for the sample at t = (i + 1) period, i < count (commands not empty, period > 0,
// double_support_share in [0, 1]). `out` keeps its capacity: a call with no larger count allocates
// nothing.
void sample_support_schedule(const Feet& feet, std::span<const StepCommand> commands, const SoleGeometry& sole,
                             double period, int count, double double_support_share, bool first_in_single_support,
                             std::vector<SupportSample>& out);

}  // namespace pedilab
