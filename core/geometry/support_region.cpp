#include "core/geometry/support_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedilab {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The corners of the box [lower, upper] of a frame at `origin` turned by `yaw`, counter-clockwise.
void turned_box_corners(const Eigen::Vector2d& origin, double yaw, const Eigen::Vector2d& lower,
                        const Eigen::Vector2d& upper, Eigen::Vector2d* out) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const auto world = [&](double x, double y) { return Eigen::Vector2d(origin.x() + c * x - s * y, origin.y() + s * x + c * y); };
  out[0] = world(lower.x(), lower.y());
  out[1] = world(upper.x(), lower.y());
  out[2] = world(upper.x(), upper.y());
  out[3] = world(lower.x(), upper.y());
}

void sole_corners(const Eigen::Vector2d& centre, const SoleGeometry& sole, double yaw, Eigen::Vector2d* out) {
  const Eigen::Vector2d half(0.5 * sole.length, 0.5 * sole.width);
  if (yaw == 0.0) {  // exactly the axis-aligned corners
    out[0] = centre - half;
    out[1] = centre + Eigen::Vector2d(half.x(), -half.y());
    out[2] = centre + half;
    out[3] = centre + Eigen::Vector2d(-half.x(), half.y());
    return;
  }
  turned_box_corners(centre, yaw, -half, half, out);
}

Eigen::Vector2d segment_closest(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (segment_closest(p, a, b) - p).norm();
}

}  // namespace

Range sole_range(double centre, const SoleGeometry& sole, int axis, double yaw) {
  const double A = 0.5 * sole.length, B = 0.5 * sole.width;
  if (yaw == 0.0) {
    const double half = axis == 0 ? A : B;
    return {centre - half, centre + half};
  }
  // A centred box of half extents (a, b) lies in the sole turned by yaw where its corners do:
  // a |cos| + b |sin| <= A and a |sin| + b |cos| <= B. Of the boxes (s A, s B) and (s B, s A), the
  // larger.
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const auto scale = [&](double a, double b) {
    const double u = a * c + b * s, v = a * s + b * c;
    return std::min(u > 0.0 ? A / u : 0.0, v > 0.0 ? B / v : 0.0);
  };
  const double own = scale(A, B), transposed = scale(B, A);
  const double half = own >= transposed ? own * (axis == 0 ? A : B) : transposed * (axis == 0 ? B : A);
  return {centre - half, centre + half};
}

SupportRegion SupportRegion::sole(const Eigen::Vector2d& centre, const SoleGeometry& sole, double yaw) {
  SupportRegion r;
  sole_corners(centre, sole, yaw, r.vertices_.data());
  r.count_ = 4;
  return r;
}

SupportRegion SupportRegion::turned_box(const Eigen::Vector2d& origin, double yaw, const Eigen::Vector2d& lower,
                                        const Eigen::Vector2d& upper) {
  SupportRegion r;
  turned_box_corners(origin, yaw, lower, upper, r.vertices_.data());
  r.count_ = 4;
  return r;
}

SupportRegion SupportRegion::hull_of_turned_boxes(const Eigen::Vector2d& origin_a, double yaw_a,
                                                  const Eigen::Vector2d& lower_a, const Eigen::Vector2d& upper_a,
                                                  const Eigen::Vector2d& origin_b, double yaw_b,
                                                  const Eigen::Vector2d& lower_b, const Eigen::Vector2d& upper_b) {
  std::array<Eigen::Vector2d, 8> pts;
  turned_box_corners(origin_a, yaw_a, lower_a, upper_a, pts.data());
  turned_box_corners(origin_b, yaw_b, lower_b, upper_b, pts.data() + 4);
  return hull_of_corners(pts);
}

SupportRegion SupportRegion::hull_of_soles(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                           const SoleGeometry& sole, double yaw_a, double yaw_b) {
  std::array<Eigen::Vector2d, 8> pts;
  sole_corners(a, sole, yaw_a, pts.data());
  sole_corners(b, sole, yaw_b, pts.data() + 4);
  return hull_of_corners(pts);
}

SupportRegion SupportRegion::hull_of_corners(std::array<Eigen::Vector2d, 8>& pts) {
  // Andrew's monotone chain over the 8 corners.
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y());
  });
  std::array<Eigen::Vector2d, 16> hull;
  int k = 0;
  for (const auto& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (int i = 6, lower = k + 1; i >= 0; --i) {
    const auto& p = pts[static_cast<std::size_t>(i)];
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  SupportRegion r;
  r.count_ = std::min(k - 1, kMaxVertices);
  std::copy_n(hull.begin(), r.count_, r.vertices_.begin());
  return r;
}

double SupportRegion::signed_distance(const Eigen::Vector2d& p) const {
  bool inside = true;
  double edge_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count_; ++i) {
    const Eigen::Vector2d& a = vertices_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = vertices_[static_cast<std::size_t>((i + 1) % count_)];
    if (cross(a, b, p) < 0.0) inside = false;
    edge_distance = std::min(edge_distance, segment_distance(p, a, b));
  }
  return inside ? edge_distance : -edge_distance;
}

Eigen::Vector2d SupportRegion::closest_point(const Eigen::Vector2d& p) const {
  if (contains(p)) return p;
  Eigen::Vector2d best = vertices_[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count_; ++i) {
    const Eigen::Vector2d q = segment_closest(p, vertices_[static_cast<std::size_t>(i)],
                                              vertices_[static_cast<std::size_t>((i + 1) % count_)]);
    const double d = (q - p).squaredNorm();
    if (d < best_distance) best_distance = d, best = q;
  }
  return best;
}

}  // namespace pedilab
