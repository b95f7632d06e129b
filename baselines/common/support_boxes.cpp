// Boxes inside sole rectangles and inside the double-support hull (see support_boxes.hpp).
#include "baselines/common/support_boxes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/planning/foot_support.hpp"

namespace pedilab {

namespace {

Range overlap(const Range& a, const Range& b) {
  return {std::max(a.lower, b.lower), std::min(a.upper, b.upper)};
}

Range span(const Range& a, const Range& b) {
  return {std::min(a.lower, b.lower), std::max(a.upper, b.upper)};
}

Range shrink(const Range& r, double margin) {
  if (r.upper - r.lower <= 2.0 * margin) {
    const double middle = 0.5 * (r.lower + r.upper);
    return {middle, middle};
  }
  return {r.lower + margin, r.upper - margin};
}

// centre +- s (half length, half width) with the largest s keeping all four corners in `region`:
// for an edge n . z <= o the worst corner needs s (hx |nx| + hy |ny|) <= o - n . centre.
// s < 0 means the centre lies outside.
double largest_scale(const Eigen::Vector2d& centre, const SupportRegion& region, const SoleGeometry& sole) {
  const double hx = 0.5 * sole.length;
  const double hy = 0.5 * sole.width;
  double scale = std::numeric_limits<double>::infinity();
  const int count = region.vertex_count();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d& v = region.vertex(i);
    const Eigen::Vector2d edge = region.vertex((i + 1) % count) - v;
    if (!(edge.norm() > 1e-12)) continue;
    const Eigen::Vector2d normal(edge.y(), -edge.x());  // outward for a counter-clockwise hull
    scale = std::min(scale, normal.dot(v - centre) / (hx * std::abs(normal.x()) + hy * std::abs(normal.y())));
  }
  return scale;
}

SupportBox box_around(const Eigen::Vector2d& centre, double scale, const SoleGeometry& sole) {
  const double hx = 0.5 * sole.length * scale;
  const double hy = 0.5 * sole.width * scale;
  return {{centre.x() - hx, centre.x() + hx}, {centre.y() - hy, centre.y() + hy}};
}

}  // namespace

SupportBox sole_box(const Feet& feet, StepFoot foot, const SoleGeometry& sole) {
  return {sole_range_of(feet, foot, sole, 0), sole_range_of(feet, foot, sole, 1)};
}

SupportBox double_support_box(const Feet& feet, const SoleGeometry& sole) {
  const SupportBox box_a = sole_box(feet, StepFoot::Left, sole);
  const SupportBox box_b = sole_box(feet, StepFoot::Right, sole);
  const Range x_overlap = overlap(box_a.x, box_b.x);
  if (x_overlap.lower <= x_overlap.upper) return {x_overlap, span(box_a.y, box_b.y)};
  const Range y_overlap = overlap(box_a.y, box_b.y);
  if (y_overlap.lower <= y_overlap.upper) return {span(box_a.x, box_b.x), y_overlap};
  // Midway between the soles: inside the hull, so the scale is positive.
  const Eigen::Vector2d middle = 0.5 * (feet.left.head<2>() + feet.right.head<2>());
  return box_around(middle, largest_scale(middle, double_support_region(feet, sole), sole), sole);
}

SupportBox double_support_box_containing(const Feet& feet, const SoleGeometry& sole, const Eigen::Vector2d& point) {
  const SupportBox box = double_support_box(feet, sole);
  if (box.contains(point)) return box;
  const double scale = largest_scale(point, double_support_region(feet, sole), sole);
  return scale >= 0.0 ? box_around(point, scale, sole) : box;
}

SupportBox shrink(const SupportBox& box, double margin) {
  return {shrink(box.x, margin), shrink(box.y, margin)};
}

}  // namespace pedilab
