// The mpc-herdt horizon QP: cost, ZMP and kinematic rows, and their solve (see herdt_qp.hpp).
#include "baselines/mpc/herdt_qp.hpp"

#include <stdexcept>

namespace pedilab {

namespace {

constexpr int kRowsPerPolygon = SupportRegion::kMaxVertices;

DenseQpSettings solver_settings(const HerdtOptions& o) {
  // Rows are distances in m (ZMP to its region, landing to its polygon): 1 nm is far below anything physical.
  return {.max_iterations = o.max_iterations, .feasibility_tolerance = 1e-9};
}

// Two landings per sample at most (the feet of a double support): at most 2 N of them in a window.
int max_footsteps(const HerdtOptions& o) { return 2 * o.horizon_steps; }

// Rows: a sample's region and its entry guard (one half-plane per axis), a landing's polygon.
DenseQpSize capacity(const HerdtOptions& o) {
  return {.variables = 2 * (o.horizon_steps + max_footsteps(o)), .equalities = 0,
          .inequalities = (kRowsPerPolygon + 2) * o.horizon_steps + kRowsPerPolygon * max_footsteps(o)};
}

}  // namespace

HerdtQp::HerdtQp(const HerdtOptions& options)
    : options_(options),
      steps_(options.horizon_steps),
      max_footsteps_(max_footsteps(options)),
      solver_(capacity(options), solver_settings(options)) {
  if (steps_ < 1) throw std::invalid_argument("mpc-herdt: the horizon needs at least one step");
  const DenseQpSize size = capacity(options);
  jerk_block_.setZero(steps_, steps_);
  variable_landing_.assign(static_cast<std::size_t>(max_footsteps_), -1);
  weights_.setZero(steps_, max_footsteps_);
  fixed_centre_.setZero(steps_, 2);
  hessian_.setZero(size.variables, size.variables);
  gradient_.setZero(size.variables);
  rows_.setZero(size.inequalities, size.variables);
  bounds_.setZero(size.inequalities);
  row_sample_.assign(static_cast<std::size_t>(size.inequalities), -1);
  row_variable_.assign(static_cast<std::size_t>(size.inequalities), -1);
  row_edge_.assign(static_cast<std::size_t>(size.inequalities), 0);
  first_sample_row_.assign(static_cast<std::size_t>(steps_ + 1), 0);
  first_variable_row_.assign(static_cast<std::size_t>(max_footsteps_ + 1), 0);
  residual_.setZero(steps_);
  prediction_.compute(options.period, 1.0, steps_);  // sized; the real model comes with set_model
}

void HerdtQp::set_model(double period, double omega) {
  if (model_set_ && period == prediction_.period && omega == prediction_.omega) return;
  prediction_.compute(period, omega, steps_);
  const HerdtWeights& w = options_.weights;
  jerk_block_.noalias() = w.zmp * prediction_.zmp_jerk.transpose() * prediction_.zmp_jerk;
  jerk_block_.noalias() += w.velocity * prediction_.velocity_jerk.transpose() * prediction_.velocity_jerk;
  jerk_block_.diagonal().array() += w.jerk;
  model_set_ = true;
}

int HerdtQp::variable_of(int landing) const {
  if (landing < 0 || landing >= static_cast<int>(variable_of_.size())) return -1;
  return variable_of_[static_cast<std::size_t>(landing)];
}

Eigen::Vector2d HerdtQp::position_of(const FootRef& foot, int& variable) const {
  variable = variable_of(foot.landing);
  return variable >= 0 ? Eigen::Vector2d::Zero() : foot.fixed;
}

bool HerdtQp::pose(const Eigen::Matrix<double, 3, 2>& state, std::span<const FootstepSample> window,
                   std::span<const Landing> landings, const std::array<HalfPlanes, 2>& reach) {
  if (static_cast<int>(window.size()) != steps_) throw std::invalid_argument("mpc-herdt: a horizon needs N samples");
  state_ = state;
  const int N = steps_;
  const HerdtWeights& w = options_.weights;
  const CartTablePrediction& p = prediction_;

  // The landings the window weighs are its variables, in the order the samples meet them.
  variable_of_.assign(landings.size(), -1);
  footsteps_ = 0;
  for (const FootstepSample& s : window) {
    for (std::size_t f = 0; f < 2; ++f) {
      const int l = s.feet[f].landing;
      if (l < 0 || s.weight(static_cast<Eigen::Index>(f)) == 0.0 || variable_of_[static_cast<std::size_t>(l)] >= 0) {
        continue;
      }
      if (footsteps_ == max_footsteps_) {
        throw std::logic_error("mpc-herdt: more landings in a window than two per sample");
      }
      variable_of_[static_cast<std::size_t>(l)] = footsteps_;
      variable_landing_[static_cast<std::size_t>(footsteps_)] = l;
      ++footsteps_;
    }
  }
  const int m = footsteps_;
  // c_k = C_k + S_k F: the weights of the variables, the rest fixed.
  auto S = weights_.leftCols(m);
  S.setZero();
  fixed_centre_.setZero();
  for (int k = 0; k < N; ++k) {
    const FootstepSample& s = window[static_cast<std::size_t>(k)];
    for (std::size_t f = 0; f < 2; ++f) {
      const double weight = s.weight(static_cast<Eigen::Index>(f));
      if (weight == 0.0) continue;
      int v = -1;
      const Eigen::Vector2d fixed = position_of(s.feet[f], v);
      if (v >= 0) {
        S(k, v) += weight;
      } else {
        fixed_centre_.row(k) += weight * fixed.transpose();
      }
    }
  }

  // H = diag(Hb, Hb).
  const int n = variables();
  auto H = hessian_.topLeftCorner(n, n);
  H.setZero();
  for (int a = 0; a < 2; ++a) {
    const int o = column(a, 0);
    H.block(o, o, N, N) = jerk_block_;
    H.block(o, o + N, N, m).noalias() = -w.zmp * p.zmp_jerk.transpose() * S;
    H.block(o + N, o, m, N) = H.block(o, o + N, N, m).transpose();
    H.block(o + N, o + N, m, m).noalias() = w.zmp * S.transpose() * S;
  }
  const bool factorised = solver_.set_hessian(H);

  // g per axis: beta Pzu^T (Pzs X - C) + alpha Pvu^T (Pvs X - V_ref) for u, -beta S^T (Pzs X - C) for F.
  for (int a = 0; a < 2; ++a) {
    for (int k = 0; k < N; ++k) {
      residual_(k) = p.zmp_state.row(k).dot(state.col(a)) - fixed_centre_(k, a);
    }
    gradient_.segment(column(a, 0), N).noalias() = w.zmp * p.zmp_jerk.transpose() * residual_;
    gradient_.segment(footstep_column(a, 0), m).noalias() = -w.zmp * S.transpose() * residual_;
    for (int k = 0; k < N; ++k) {
      residual_(k) = p.velocity_state.row(k).dot(state.col(a)) -
                     window[static_cast<std::size_t>(k)].velocity_reference(a);
    }
    gradient_.segment(column(a, 0), N).noalias() += w.velocity * p.velocity_jerk.transpose() * residual_;
  }

  // ZMP rows: n . (Pzs_k X + Pzu_k u - [c_k]) <= offset - margin, [c_k] only around a sliding sole.
  row_count_ = 0;
  const auto add_row = [&](int sample, int variable, int edge, double bound) {
    const auto r = static_cast<std::size_t>(row_count_);
    row_sample_[r] = sample;
    row_variable_[r] = variable;
    row_edge_[r] = edge;
    bounds_(row_count_) = bound;
    rows_.row(row_count_).head(n).setZero();
    return row_count_++;
  };
  for (int k = 0; k < N; ++k) {
    first_sample_row_[static_cast<std::size_t>(k)] = row_count_;
    const FootstepSample& s = window[static_cast<std::size_t>(k)];
    const Eigen::Vector2d free_zmp(p.zmp_state.row(k).dot(state.col(0)), p.zmp_state.row(k).dot(state.col(1)));
    const Eigen::Vector2d centre = s.fixed_region ? Eigen::Vector2d::Zero() : Eigen::Vector2d(fixed_centre_.row(k));
    for (int e = 0; e < s.polygon.count; ++e) {
      const Eigen::Vector2d& normal = s.polygon.normal[static_cast<std::size_t>(e)];
      auto row = rows_.row(add_row(k, -1, e, s.polygon.offset[static_cast<std::size_t>(e)] - options_.margin -
                                                 normal.dot(free_zmp - centre)));
      for (int a = 0; a < 2; ++a) {
        row.segment(column(a, 0), N) = normal(a) * p.zmp_jerk.row(k);
        if (!s.fixed_region) row.segment(footstep_column(a, 0), m) = -normal(a) * S.row(k);
      }
    }
    // The entry guard (fixed, world frame), with the margin: between the samples the ZMP may bulge
    // toward the sole by less (the registration's between_samples). Edges numbered after the polygon's.
    for (int e = 0; e < s.entry_guard.count; ++e) {
      const Eigen::Vector2d& normal = s.entry_guard.normal[static_cast<std::size_t>(e)];
      auto row = rows_.row(add_row(k, -1, s.polygon.count + e,
                                   s.entry_guard.offset[static_cast<std::size_t>(e)] - options_.margin -
                                       normal.dot(free_zmp)));
      for (int a = 0; a < 2; ++a) row.segment(column(a, 0), N) = normal(a) * p.zmp_jerk.row(k);
    }
  }
  first_sample_row_[static_cast<std::size_t>(N)] = row_count_;
  // Kinematic rows: n . (F_l - support_l) <= reach offset.
  for (int v = 0; v < m; ++v) {
    first_variable_row_[static_cast<std::size_t>(v)] = row_count_;
    const Landing& l = landings[static_cast<std::size_t>(variable_landing_[static_cast<std::size_t>(v)])];
    const HalfPlanes& polygon = reach[l.foot == StepFoot::Left ? 0 : 1];
    int support_variable = -1;
    const Eigen::Vector2d support = position_of(l.support, support_variable);
    for (int e = 0; e < polygon.count; ++e) {
      const Eigen::Vector2d& normal = polygon.normal[static_cast<std::size_t>(e)];
      auto row = rows_.row(add_row(-1, v, e, polygon.offset[static_cast<std::size_t>(e)] + normal.dot(support)));
      for (int a = 0; a < 2; ++a) {
        row(footstep_column(a, v)) = normal(a);
        if (support_variable >= 0) row(footstep_column(a, support_variable)) = -normal(a);
      }
    }
  }
  first_variable_row_[static_cast<std::size_t>(m)] = row_count_;
  return factorised;
}

SolveStatus HerdtQp::solve(std::span<const int> warm_rows) {
  const int n = variables();
  return solver_.solve(gradient_.head(n), rows_.topLeftCorner(row_count_, n), bounds_.head(row_count_), warm_rows);
}

Eigen::Vector2d HerdtQp::first_jerk() const {
  const auto u = solver_.solution();
  return {u(column(0, 0)), u(column(1, 0))};
}

Eigen::Vector2d HerdtQp::footstep(int v) const {
  const auto u = solver_.solution();
  return {u(footstep_column(0, v)), u(footstep_column(1, v))};
}

Eigen::Vector2d HerdtQp::predicted_zmp(int k) const {
  const auto u = solver_.solution();
  const CartTablePrediction& p = prediction_;
  return {p.zmp_state.row(k).dot(state_.col(0)) + p.zmp_jerk.row(k).dot(u.segment(column(0, 0), steps_)),
          p.zmp_state.row(k).dot(state_.col(1)) + p.zmp_jerk.row(k).dot(u.segment(column(1, 0), steps_))};
}

Eigen::Vector2d HerdtQp::feet_centre(int k) const {
  const auto u = solver_.solution();
  const int m = footsteps_;
  Eigen::Vector2d c = fixed_centre_.row(k).transpose();
  for (int a = 0; a < 2; ++a) c(a) += weights_.row(k).head(m).dot(u.segment(footstep_column(a, 0), m));
  return c;
}

}  // namespace pedilab
