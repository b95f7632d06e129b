#include "core/geometry/support_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedilab {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

void sole_corners(const Eigen::Vector2d& c, const SoleGeometry& sole, Eigen::Vector2d* out) {
  const double hx = 0.5 * sole.length;
  const double hy = 0.5 * sole.width;
  out[0] = c + Eigen::Vector2d(-hx, -hy);
  out[1] = c + Eigen::Vector2d(hx, -hy);
  out[2] = c + Eigen::Vector2d(hx, hy);
  out[3] = c + Eigen::Vector2d(-hx, hy);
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

void box_corners(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, Eigen::Vector2d* out) {
  out[0] = lower;
  out[1] = {upper.x(), lower.y()};
  out[2] = upper;
  out[3] = {lower.x(), upper.y()};
}

}  // namespace

Range sole_range(double centre, const SoleGeometry& sole, int axis) {
  const double half = 0.5 * (axis == 0 ? sole.length : sole.width);
  return {centre - half, centre + half};
}

SupportRegion SupportRegion::sole(const Eigen::Vector2d& centre, const SoleGeometry& sole) {
  SupportRegion r;
  sole_corners(centre, sole, r.vertices_.data());
  r.count_ = 4;
  return r;
}

SupportRegion SupportRegion::box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  SupportRegion r;
  box_corners(lower, upper, r.vertices_.data());
  r.count_ = 4;
  return r;
}

SupportRegion SupportRegion::hull_of_soles(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                           const SoleGeometry& sole) {
  std::array<Eigen::Vector2d, 8> pts;
  sole_corners(a, sole, pts.data());
  sole_corners(b, sole, pts.data() + 4);
  return hull_of_corners(pts);
}

SupportRegion SupportRegion::hull_of_boxes(const Eigen::Vector2d& lower_a, const Eigen::Vector2d& upper_a,
                                           const Eigen::Vector2d& lower_b, const Eigen::Vector2d& upper_b) {
  std::array<Eigen::Vector2d, 8> pts;
  box_corners(lower_a, upper_a, pts.data());
  box_corners(lower_b, upper_b, pts.data() + 4);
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
