// Root finding and quadrature of the planned ZMP's support margin on the closed-form pieces.
#include "core/metrics/lipm_zmp_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/metrics/margin_profile.hpp"
#include "core/metrics/scalar_search.hpp"

namespace pedilab {

namespace {

constexpr double kSliver = 1e-12;  // [s]

struct GridPoint {
  double t = 0.0;  // local time within the interval [s]
  double margin = 0.0;
};

// One smooth stretch [a, b] of an interval: one piece per axis and one support region.
struct Stretch {
  const LipmPiece* x = nullptr;
  const LipmPiece* y = nullptr;
  double omega_x = 0.0;
  double omega_y = 0.0;
  SupportRegion region;
  double margin(double t) const {
    return region.signed_distance({piece_zmp(*x, omega_x, t - x->t0), piece_zmp(*y, omega_y, t - y->t0)});
  }
};

// The piece of `trajectory` that holds on a stretch starting at t (the last one with t0 <= t).
const LipmPiece& piece_from(const AxisTrajectory& trajectory, double t) {
  const auto& pieces = trajectory.pieces();
  auto it = std::upper_bound(pieces.begin(), pieces.end(), t, [](double v, const LipmPiece& p) { return v < p.t0; });
  return it == pieces.begin() ? pieces.front() : *std::prev(it);
}

class MarginAccumulator {
 public:
  MarginAccumulator(double grid, MarginFigures& out) : grid_(grid), out_(out) {}

  void measure(const Stretch& s, double a, double b, double interval_start) {
    sample(s, a, b, interval_start);
    refine_extrema(s, interval_start);
    integrate(s);
  }

  const MarginProfile& profile() const { return profile_; }

 private:
  void note_least(double t, double margin) {
    if (margin < out_.min) {
      out_.min = margin;
      out_.min_time = t;
    }
  }

  void sample(const Stretch& s, double a, double b, double interval_start) {
    const int cells = std::max(2, static_cast<int>(std::ceil((b - a) / grid_ - 1e-9)));
    grid_points_.clear();
    for (int i = 0; i <= cells; ++i) {
      const double t = i == cells ? b : a + (b - a) * i / cells;
      const double m = s.margin(t);
      if (!std::isfinite(m)) {
        throw std::domain_error(fmt::format("LIPM ZMP margin: not finite at t = {} s of the interval", t));
      }
      grid_points_.push_back({t, m});
      note_least(interval_start + t, m);
    }
  }

  // Strict local extrema of the samples, refined; those that cross zero between samples of one
  // sign are kept as extra points (a brief excursion the grid alone would miss).
  void refine_extrema(const Stretch& s, double interval_start) {
    extra_points_.clear();
    const auto margin = [&](double t) { return s.margin(t); };
    const auto negated = [&](double t) { return -s.margin(t); };
    for (std::size_t i = 1; i + 1 < grid_points_.size(); ++i) {
      const double before = grid_points_[i - 1].margin, here = grid_points_[i].margin;
      const double after = grid_points_[i + 1].margin;
      const double lo = grid_points_[i - 1].t, hi = grid_points_[i + 1].t;
      if (here < before && here <= after) {
        const Extremum e = golden_section_minimum(margin, lo, hi);
        note_least(interval_start + e.t, e.value);
        if (here >= 0.0 && before >= 0.0 && after >= 0.0 && e.value < 0.0) extra_points_.push_back({e.t, e.value});
      } else if (here > before && here >= after && here < 0.0 && before < 0.0 && after < 0.0) {
        const Extremum e = golden_section_minimum(negated, lo, hi);
        if (-e.value >= 0.0) extra_points_.push_back({e.t, -e.value});
      }
    }
  }

  // Walks the grid and the extra points in time order (both are sorted): time outside and depth
  // per cell, the cell's line for the percentile.
  void integrate(const Stretch& s) {
    const auto depth = [&](double t) { return std::max(0.0, -s.margin(t)); };
    std::size_t g = 1, e = 0;
    GridPoint previous = grid_points_.front();
    while (g < grid_points_.size()) {
      const bool take_extra = e < extra_points_.size() && extra_points_[e].t < grid_points_[g].t;
      const GridPoint next = take_extra ? extra_points_[e++] : grid_points_[g++];
      if (next.t > previous.t) {
        const bool was_outside = previous.margin < 0.0, is_outside = next.margin < 0.0;
        double from = previous.t, to = next.t;
        if (was_outside != is_outside) {
          const double root = bracketed_crossing([&](double t) { return s.margin(t); }, previous.t, next.t);
          (was_outside ? to : from) = root;
        }
        if (was_outside || is_outside) {
          out_.violation_time += to - from;
          out_.violation_integral += gauss_legendre5(depth, from, to);
        }
        profile_.add(next.t - previous.t, previous.margin, next.margin);
      }
      previous = next;
    }
  }

  double grid_;
  MarginFigures& out_;
  std::vector<GridPoint> grid_points_, extra_points_;
  MarginProfile profile_;
};

}  // namespace

MarginFigures measure_lipm_margin(std::span<const IntervalPlan> plans, const SoleGeometry& sole, double grid) {
  if (!(grid > 0.0)) throw std::invalid_argument("measure_lipm_margin: grid must be > 0");
  MarginFigures out;
  out.min = std::numeric_limits<double>::infinity();
  MarginAccumulator accumulator(grid, out);
  std::vector<double> breaks;
  double interval_start = 0.0;
  for (const IntervalPlan& plan : plans) {
    const bool lifts = plan.swing.active;
    const double Ts = plan.lift_off_time;
    breaks.assign({0.0, plan.T});
    if (lifts && Ts > 0.0 && Ts < plan.T) breaks.push_back(Ts);
    for (const AxisPlan& axis : plan.axes) {
      for (const LipmPiece& p : axis.trajectory.pieces()) {
        if (p.t0 > 0.0 && p.t0 < plan.T) breaks.push_back(p.t0);
      }
    }
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    const SupportRegion both_soles = plan.support_region(0.0, sole);
    const SupportRegion single = plan.support_region(plan.T, sole);
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double a = breaks[i], b = breaks[i + 1];
      // A sliver between a piece boundary and a lift-off that rounding set apart has no duration.
      if (b - a < kSliver) continue;
      Stretch s;
      s.x = &piece_from(plan.axes[0].trajectory, a);
      s.y = &piece_from(plan.axes[1].trajectory, a);
      s.omega_x = plan.axes[0].trajectory.omega();
      s.omega_y = plan.axes[1].trajectory.omega();
      // The foot is off the ground on (Ts, T]: the support sole alone from Ts on.
      s.region = lifts && a >= Ts ? single : both_soles;
      accumulator.measure(s, a, b, interval_start);
    }
    interval_start += plan.T;
  }
  if (plans.empty()) out.min = 0.0;
  out.p5 = plans.empty() ? 0.0 : accumulator.profile().percentile(0.05);
  return out;
}

}  // namespace pedilab
