// The mpc horizon QP: cost, support-polygon rows and their solve (see horizon_qp.hpp).
#include "baselines/mpc/horizon_qp.hpp"

#include <stdexcept>

namespace pedilab {

namespace {

constexpr int kRowsPerSample = SupportRegion::kMaxVertices;

DenseQpSettings solver_settings(const MpcOptions& o) {
  // Rows are ZMP distances in m: 1 nm of violation is far below anything physical.
  return {.max_iterations = o.max_iterations, .feasibility_tolerance = 1e-9};
}

}  // namespace

HorizonQp::HorizonQp(const MpcOptions& options)
    : options_(options),
      steps_(options.horizon_steps),
      solver_({.variables = 2 * options.horizon_steps, .equalities = 0,
               .inequalities = kRowsPerSample * options.horizon_steps},
              solver_settings(options)) {
  if (steps_ < 1) throw std::invalid_argument("mpc: the horizon needs at least one step");
  const int n = 2 * steps_;
  hessian_.setZero(n, n);
  gradient_.setZero(n);
  rows_.setZero(kRowsPerSample * steps_, n);
  bounds_.setZero(kRowsPerSample * steps_);
  row_sample_.assign(static_cast<std::size_t>(kRowsPerSample * steps_), 0);
  row_edge_.assign(static_cast<std::size_t>(kRowsPerSample * steps_), 0);
  first_row_.assign(static_cast<std::size_t>(steps_ + 1), 0);
  reference_.setZero(steps_);
  prediction_.compute(options.period, 1.0, steps_);  // sized; the real model comes with set_model
}

bool HorizonQp::set_model(double period, double omega) {
  if (model_ok_ && period == prediction_.period && omega == prediction_.omega) return true;
  prediction_.compute(period, omega, steps_);
  const MpcWeights& w = options_.weights;
  const int N = steps_;
  auto Q = hessian_.topLeftCorner(N, N);
  Q.noalias() = w.zmp * prediction_.zmp_jerk.transpose() * prediction_.zmp_jerk;
  Q.noalias() += w.velocity * prediction_.velocity_jerk.transpose() * prediction_.velocity_jerk;
  Q.diagonal().array() += w.jerk;
  hessian_.bottomRightCorner(N, N) = Q;
  model_ok_ = solver_.set_hessian(hessian_);
  return model_ok_;
}

void HorizonQp::pose(const Eigen::Matrix<double, 3, 2>& state, std::span<const SupportSample> samples) {
  if (static_cast<int>(samples.size()) != steps_) throw std::invalid_argument("mpc: a horizon needs N samples");
  state_ = state;
  const MpcWeights& w = options_.weights;
  const CartTablePrediction& p = prediction_;
  const int N = steps_;
  // g = Pzu^T zmp (Pzs X_0 - z_ref) + Pvu^T velocity (Pvs X_0 - v_ref), per axis.
  for (int a = 0; a < 2; ++a) {
    auto g = gradient_.segment(a * N, N);
    for (int k = 0; k < N; ++k) {
      reference_(k) = p.zmp_state.row(k).dot(state.col(a)) - samples[static_cast<std::size_t>(k)].zmp_reference(a);
    }
    g.noalias() = w.zmp * p.zmp_jerk.transpose() * reference_;
    for (int k = 0; k < N; ++k) {
      reference_(k) =
          p.velocity_state.row(k).dot(state.col(a)) - samples[static_cast<std::size_t>(k)].velocity_reference(a);
    }
    g.noalias() += w.velocity * p.velocity_jerk.transpose() * reference_;
  }
  // n . (Pzs_k X_0 + Pzu_k U) <= offset - margin, U's x and y halves weighted by the normal.
  row_count_ = 0;
  for (int k = 0; k < N; ++k) {
    first_row_[static_cast<std::size_t>(k)] = row_count_;
    const HalfPlanes& polygon = samples[static_cast<std::size_t>(k)].polygon;
    const Eigen::Vector2d free_zmp(p.zmp_state.row(k).dot(state.col(0)), p.zmp_state.row(k).dot(state.col(1)));
    for (int e = 0; e < polygon.count; ++e) {
      const Eigen::Vector2d& normal = polygon.normal[static_cast<std::size_t>(e)];
      auto row = rows_.row(row_count_);
      row.head(N) = normal.x() * p.zmp_jerk.row(k);
      row.tail(N) = normal.y() * p.zmp_jerk.row(k);
      bounds_(row_count_) = polygon.offset[static_cast<std::size_t>(e)] - options_.margin - normal.dot(free_zmp);
      row_sample_[static_cast<std::size_t>(row_count_)] = k;
      row_edge_[static_cast<std::size_t>(row_count_)] = e;
      ++row_count_;
    }
  }
  first_row_[static_cast<std::size_t>(N)] = row_count_;
}

SolveStatus HorizonQp::solve(std::span<const int> warm_rows) {
  return solver_.solve(gradient_.head(2 * steps_), rows_.topRows(row_count_), bounds_.head(row_count_), warm_rows);
}

Eigen::Vector2d HorizonQp::first_jerk() const {
  const auto u = solver_.solution();
  return {u(0), u(steps_)};
}

Eigen::Vector2d HorizonQp::predicted_zmp(int k) const {
  const auto u = solver_.solution();
  const CartTablePrediction& p = prediction_;
  return {p.zmp_state.row(k).dot(state_.col(0)) + p.zmp_jerk.row(k).dot(u.head(steps_)),
          p.zmp_state.row(k).dot(state_.col(1)) + p.zmp_jerk.row(k).dot(u.tail(steps_))};
}

}  // namespace pedilab
