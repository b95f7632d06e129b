#pragma once
// Axis-aligned boxes inside the support region, for formulations that can only bound each
// coordinate separately (qp-box solves per axis).

#include <Eigen/Core>

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"

namespace pedilab {

struct SupportBox {
  Range x;
  Range y;
  const Range& axis(int a) const { return a == 0 ? x : y; }
  bool contains(const Eigen::Vector2d& p) const { return x.contains(p.x()) && y.contains(p.y()); }
};

// The sole of `foot`; a turned sole's world-aligned inner box (sole_range).
SupportBox sole_box(const Feet& feet, StepFoot foot, const SoleGeometry& sole);

// A box inside the convex hull of both soles (double support), from their sole_box. Where the soles overlap along x (the
// usual side-by-side stance, also staggered by less than a sole length): the x-overlap times the
// y-span of both soles. Each of its points lies on the segment between a point of one sole and a
// point of the other at the same x, hence in the hull, and it keeps the full lateral room a ZMP
// needs to shift between the feet. Where they overlap along y instead (one foot in front of the
// other): the mirror choice. Otherwise (diagonal stance): the largest sole-shaped box centred
// midway between the soles.
SupportBox double_support_box(const Feet& feet, const SoleGeometry& sole);

// A box inside the hull of both soles that contains `point` if the hull does: double_support_box
// when it contains the point, else the largest sole-shaped box centred at the point (e.g. a point
// at the front foot's x after a staggered stop, which the x-overlap excludes). For a point outside
// the hull, double_support_box.
SupportBox double_support_box_containing(const Feet& feet, const SoleGeometry& sole, const Eigen::Vector2d& point);

// The box shrunk by `margin` on every side; a side shorter than 2 margin collapses to its middle.
SupportBox shrink(const SupportBox& box, double margin);

}  // namespace pedilab
