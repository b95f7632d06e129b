#pragma once
// The driven robot's balance measured against the soles it actually stands on (not the planned
// support region): which soles carry at least the contact threshold at each sample (MuJoCo's
// normal forces), their rectangles at the measured sole centres (the feet's world orientation;
// a tilted sole counts as flat) and their convex hull, the actual support polygon.
//   CoP margin: the measured centre of pressure's signed distance to the hull of every sole
//     touching (any normal force: the CoP includes them all; positive inside). The CoP of
//     unilateral contact forces cannot leave the touching soles, so its least is about 0 (a
//     tilted sole's edge aside); the time it spends within kEdgeBand of an edge is a foot
//     rotating about that edge.
//   Capturability margin: the measured DCM's (c + c'/omega, omega = sqrt(g / (z_c - floor)))
//     signed distance to it: negative, the robot cannot stop over its current support without a
//     step (the usual state in single support while walking: the DCM heads for the next foot);
//     its least (and when) and its 5th percentile over the samples.
// Over the motion's samples where a sole is loaded (the hold after it excluded, as the other
// drive figures); the time with no sole loaded is counted apart.

#include "core/driver/drive_result.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

inline constexpr double kEdgeBand = 0.002;  // [m] a CoP this close to an edge: the foot rotating

struct BalanceMetrics {
  double cop_margin_min = 0.0;        // [m]
  double cop_edge_time = 0.0;         // [s] with the CoP within kEdgeBand of the edge (or outside)
  double capture_margin_min = 0.0;    // [m]
  double capture_margin_min_time = 0.0;
  double capture_margin_p5 = 0.0;     // [m] over the samples with a loaded sole
  double unsupported_time = 0.0;      // [s] no sole loaded
};

BalanceMetrics measure_balance(const RobotModel& model, const DriveResult& result, double contact_threshold);

}  // namespace pedilab
