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

// Where instants fall in the footstep queue, walked forward in time by the rule above (commands[0]
// from t = 0, an instant on a boundary in the phase it ends, double support for `share` of an L/R
// command unless no weight has to move): the one walk of the queue both mpc planners sample their
// horizons by.
struct QueuePosition {
  std::size_t command = 0;  // index into the commands; their count beyond the queue
  double begin = 0.0;       // start time of that command (of the end of the queue beyond it)
  bool past_end = false;
  bool single_support = false;  // an L/R command after its double support (if it has one)
  // Double support of an L/R command: the share of it elapsed, the ZMP reference's progress from
  // the kicking to the support sole; 1 otherwise.
  double progress = 1.0;
};

class QueueWalk {
 public:
  // `commands` not empty, double_support_share in [0, 1]; first_in_single_support as above.
  QueueWalk(std::span<const StepCommand> commands, double double_support_share, bool first_in_single_support);
  // The position of instant t (since the start of commands[0]); t must not decrease between calls.
  QueuePosition at(double t);

 private:
  std::span<const StepCommand> commands_;
  double share_;
  bool first_in_single_support_;
  std::size_t index_ = 0;
  double begin_ = 0.0;
  bool past_end_ = false;
};

struct SupportSample {
  double time = 0.0;  // since the start of commands[0] [s]
  HalfPlanes polygon;
  Eigen::Vector2d zmp_reference = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_reference = Eigen::Vector2d::Zero();
};

// The velocity reference the queue implies within command c, from the feet before it: the mean
// velocity of the feet's midpoint over c; 0 for an S command.
Eigen::Vector2d queue_velocity(const StepCommand& c, const Feet& feet_before);

// Fills out[i] for the sample at t = (i + 1) period, i < count (commands not empty, period > 0,
// double_support_share in [0, 1]). `out` keeps its capacity: a call with no larger count allocates
// nothing.
void sample_support_schedule(const Feet& feet, std::span<const StepCommand> commands, const SoleGeometry& sole,
                             double period, int count, double double_support_share, bool first_in_single_support,
                             std::vector<SupportSample>& out);

}  // namespace pedilab
