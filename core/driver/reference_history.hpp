#pragma once
// The joint references a robot was commanded, newest last, in a buffer sized once: what a servo
// tracking them `latency` late needs. A command is a position and the velocity it advances with
// from the time it was given, so the references form a piecewise-linear signal r(t) and the
// delayed reference r(t - latency) is evaluated exactly, neither rounded to a control period nor
// interpolated between commands. No allocation after construction.

#include <vector>

#include <Eigen/Core>

namespace pedilab {

class ReferenceHistory {
 public:
  // Room for every command of the last `span` seconds when at most one is given per `resolution`
  // seconds (a second command at the same time replaces the first).
  ReferenceHistory(Eigen::Index joints, double span, double resolution);

  void clear() { size_ = 0; }
  bool empty() const { return size_ == 0; }
  // A command given at `time`, which must not precede the newest (std::logic_error).
  void push(double time, const Eigen::Ref<const Eigen::VectorXd>& position,
            const Eigen::Ref<const Eigen::VectorXd>& velocity);
  // The reference in force at `time`: the newest command given at or before it, advanced with its
  // velocity; before the oldest, the oldest as given. Must not be empty.
  void at(double time, Eigen::Ref<Eigen::VectorXd> position, Eigen::Ref<Eigen::VectorXd> velocity) const;

  Eigen::Index capacity() const { return positions_.cols(); }

 private:
  Eigen::Index slot(Eigen::Index age) const;  // 0: the newest

  Eigen::MatrixXd positions_, velocities_;  // one column per command, a ring
  std::vector<double> times_;
  Eigen::Index newest_ = 0;
  Eigen::Index size_ = 0;
};

}  // namespace pedilab
