#pragma once
// Support regions on level ground: the sole rectangle of the support foot in single support, the
// convex hull of both soles in double support. Fixed capacity, no allocation.

#include <array>

#include <Eigen/Core>

namespace pedilab {

// A sole rectangle around the sole centre, in the foot's frame (a foot of yaw 0 faces +x). A robot
// setting (robot.yaml): no default, zero until the robot's is set.
struct SoleGeometry {
  double length = 0.0;  // extent along the foot's x [m]
  double width = 0.0;   // extent along the foot's y [m]
};

// Closed interval [lower, upper] of one coordinate.
struct Range {
  double lower = 0.0;
  double upper = 0.0;
  bool contains(double v) const { return v >= lower && v <= upper; }
};

// Extent along the world axis (0 = x, 1 = y) of a sole centred at `centre` and turned by `yaw`
// [rad]: of yaw 0, the sole's own; turned, the largest box with world-aligned sides centred on
// the sole inside it (of the sole's proportions, or of its transpose where that is larger), so a
// per-axis bound never admits a point outside the sole.
Range sole_range(double centre, const SoleGeometry& sole, int axis, double yaw = 0.0);

class SupportRegion {
 public:
  static constexpr int kMaxVertices = 8;

  // Soles turned by their yaw [rad] about their centres.
  static SupportRegion sole(const Eigen::Vector2d& centre, const SoleGeometry& sole, double yaw = 0.0);
  static SupportRegion hull_of_soles(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const SoleGeometry& sole, double yaw_a = 0.0, double yaw_b = 0.0);
  // A box given in a frame at `origin` turned by `yaw` (its lower and upper corners in that frame),
  // and the convex hull of two such boxes: e.g. a sole's part its ankle can hold, in the foot's frame.
  static SupportRegion turned_box(const Eigen::Vector2d& origin, double yaw, const Eigen::Vector2d& lower,
                                  const Eigen::Vector2d& upper);
  static SupportRegion hull_of_turned_boxes(const Eigen::Vector2d& origin_a, double yaw_a, const Eigen::Vector2d& lower_a,
                                            const Eigen::Vector2d& upper_a, const Eigen::Vector2d& origin_b, double yaw_b,
                                            const Eigen::Vector2d& lower_b, const Eigen::Vector2d& upper_b);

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
