#include "reports/render/posture_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedilab {

PostureSeries postures_of(const JointTrajectory& joints) {
  return {joints.t, joints.qpos.leftCols(static_cast<Eigen::Index>(joints.size()))};
}

PostureSeries postures_of(const RobotModel& model, const DriveResult& drive) {
  PostureSeries out;
  const auto n = static_cast<Eigen::Index>(drive.samples.size());
  out.t.reserve(drive.samples.size());
  out.qpos.resize(model.nq(), n);
  const auto joints = model.joints();
  for (Eigen::Index k = 0; k < n; ++k) {
    const DriveSample& s = drive.samples[static_cast<std::size_t>(k)];
    out.t.push_back(s.planned.t);
    auto q = out.qpos.col(k);
    q.segment<3>(model.base_qpos()) = s.base_position;
    q(model.base_qpos() + 3) = s.base_orientation.w();
    q.segment<3>(model.base_qpos() + 4) = s.base_orientation.vec();
    for (std::size_t j = 0; j < joints.size(); ++j) q(joints[j].qpos) = drive.joint_positions(static_cast<Eigen::Index>(j), k);
  }
  return out;
}

std::vector<std::size_t> samples_every(const std::vector<double>& t, double every) {
  if (!(every > 0.0) || !std::isfinite(every)) throw std::invalid_argument("samples_every: the period must be > 0");
  if (t.empty()) throw std::invalid_argument("samples_every: no samples");
  std::vector<std::size_t> out;
  const double tolerance = 1e-9;
  std::size_t k = 0;
  for (int i = 0;; ++i) {
    const double target = t.front() + i * every;
    if (target > t.back() + tolerance) break;
    while (k + 1 < t.size() && t[k + 1] <= target + tolerance) ++k;
    // k is the last sample at or before the target; the next one may be nearer.
    std::size_t best = k;
    if (k + 1 < t.size() && t[k + 1] - target < target - t[k]) best = k + 1;
    while (best > 0 && t[best - 1] == t[best]) --best;  // the first of a seam's two samples
    out.push_back(best);
  }
  return out;
}

}  // namespace pedilab
