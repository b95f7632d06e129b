#pragma once
// Support regions on level ground: the sole rectangle of the support foot in single support, the
// convex hull of both soles in double support. Fixed capacity, no allocation.

#include <array>

#include <Eigen/Core>

namespace pedilab {

// A sole rectangle around the sole centre, axis-aligned (the planner has no foot yaw). A robot
// setting (robot.yaml): no default, zero until the robot's is set.
struct SoleGeometry {
  double length = 0.0;  // extent along x [m]
  double width = 0.0;   // extent along y [m]
};

// Closed interval [lower, upper] of one coordinate.
struct Range {
  double lower = 0.0;
  double upper = 0.0;
  bool contains(double v) const { return v >= lower && v <= upper; }
};

// Extent of a sole along axis (0 = x, 1 = y) for a sole centred at `centre`.
Range sole_range(double centre, const SoleGeometry& sole, int axis);

class SupportRegion {
 public:
  static constexpr int kMaxVertices = 8;

  static SupportRegion sole(const Eigen::Vector2d& centre, const SoleGeometry& sole);
  static SupportRegion hull_of_soles(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const SoleGeometry& sole);
  // The convex hull of two axis-aligned boxes, each given by its lower and upper corner (a box
  // may be a sole shrunk or shifted, e.g. to what an ankle can hold).
  static SupportRegion hull_of_boxes(const Eigen::Vector2d& lower_a, const Eigen::Vector2d& upper_a,
                                     const Eigen::Vector2d& lower_b, const Eigen::Vector2d& upper_b);
  static SupportRegion box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);

  // Signed distance to the boundary: positive inside, negative outside [m].
  double signed_distance(const Eigen::Vector2d& p) const;
  bool contains(const Eigen::Vector2d& p) const { return signed_distance(p) >= 0.0; }
  // The point of the region nearest to p (p itself inside).
  Eigen::Vector2d closest_point(const Eigen::Vector2d& p) const;

  int vertex_count() const { return count_; }
  const Eigen::Vector2d& vertex(int i) const { return vertices_[static_cast<std::size_t>(i)]; }

 private:
  static SupportRegion hull_of_corners(std::array<Eigen::Vector2d, 8>& corners);  // sorts them
  std::array<Eigen::Vector2d, kMaxVertices> vertices_{};  // counter-clockwise
  int count_ = 0;
};

}  // namespace pedilab
