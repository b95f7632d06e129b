// Finite-difference velocities and accelerations of a joint trajectory (quaternion-aware), by stretch.
#include "core/whole_body/joint_trajectory.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

// Samples [begin, end) of one stretch.
void differentiate_stretch(const mjModel* m, JointTrajectory& tr, std::size_t begin, std::size_t end,
                           Eigen::VectorXd& d1, Eigen::VectorXd& d2, Eigen::VectorXd& c) {
  if (end - begin < 3) {
    throw std::invalid_argument(fmt::format("joint trajectory: the stretch from t = {} has {} samples, at least 3 are "
                                            "needed", tr.t[begin], end - begin));
  }
  for (std::size_t k = begin + 1; k < end; ++k) {
    if (!(tr.t[k] > tr.t[k - 1])) {
      throw std::invalid_argument(fmt::format("joint trajectory: t[{}] = {} does not follow t[{}] = {}", k, tr.t[k],
                                              k - 1, tr.t[k - 1]));
    }
  }
  // Tangent displacement from sample a to sample b.
  const auto displacement = [&](Eigen::VectorXd& out, std::size_t a, std::size_t b) {
    mj_differentiatePos(m, out.data(), 1.0, tr.qpos.col(static_cast<Eigen::Index>(a)).data(),
                        tr.qpos.col(static_cast<Eigen::Index>(b)).data());
  };
  const auto col = [](Eigen::MatrixXd& mat, std::size_t k) { return mat.col(static_cast<Eigen::Index>(k)); };

  for (std::size_t k = begin + 1; k + 1 < end; ++k) {
    const double h1 = tr.t[k] - tr.t[k - 1], h2 = tr.t[k + 1] - tr.t[k];
    displacement(d1, k - 1, k);
    displacement(d2, k, k + 1);
    col(tr.qvel, k) = (h2 / (h1 * (h1 + h2))) * d1 + (h1 / (h2 * (h1 + h2))) * d2;
    col(tr.qacc, k) = (2.0 / (h1 + h2)) * (d2 / h2 - d1 / h1);
  }
  // Ends: q(s) = q_end + b s + c s^2 through the end sample and its two neighbours, s the signed
  // time from the end sample; d1, d2 the displacements to the first and second neighbour.
  for (const std::size_t at : {begin, end - 1}) {
    const std::size_t near = at == begin ? begin + 1 : end - 2, far = at == begin ? begin + 2 : end - 3;
    const double s1 = tr.t[near] - tr.t[at], s2 = tr.t[far] - tr.t[at];
    displacement(d1, at, near);
    displacement(d2, at, far);
    c = (d2 / s2 - d1 / s1) / (s2 - s1);
    col(tr.qvel, at) = d1 / s1 - c * s1;
    col(tr.qacc, at) = 2.0 * c;
  }
}

}  // namespace

void differentiate(const RobotModel& model, JointTrajectory& tr) {
  const std::size_t n = tr.size();
  if (n < 3) throw std::invalid_argument(fmt::format("joint trajectory: {} samples, at least 3 are needed", n));
  if (tr.qpos.rows() != model.nq() || tr.qpos.cols() != static_cast<Eigen::Index>(n)) {
    throw std::invalid_argument("joint trajectory: qpos is not nq x samples");
  }
  if (!tr.stretch.empty() && tr.stretch.size() != n) {
    throw std::invalid_argument(
        fmt::format("joint trajectory: {} stretch indices for {} samples", tr.stretch.size(), n));
  }
  const int nv = model.nv();
  tr.qvel.resize(nv, static_cast<Eigen::Index>(n));
  tr.qacc.resize(nv, static_cast<Eigen::Index>(n));
  Eigen::VectorXd d1(nv), d2(nv), c(nv);
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const bool ends = k == n || (!tr.stretch.empty() && tr.stretch[k] != tr.stretch[begin]);
    if (!ends) continue;
    differentiate_stretch(model.mj(), tr, begin, k, d1, d2, c);
    begin = k;
  }
}

}  // namespace pedilab
