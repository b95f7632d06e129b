// ReferenceHistory: a ring of commands and the reference in force at a given time.
#include "core/driver/reference_history.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

ReferenceHistory::ReferenceHistory(Eigen::Index joints, double span, double resolution) {
  if (!(span >= 0.0) || !(resolution > 0.0) || !std::isfinite(span / resolution)) {
    throw std::invalid_argument(fmt::format("reference history: span {} s at {} s resolution", span, resolution));
  }
  // The commands of `span` seconds plus the one in force at its start, plus one for rounding.
  const auto capacity = static_cast<Eigen::Index>(std::ceil(span / resolution)) + 2;
  positions_.setZero(joints, capacity);
  velocities_.setZero(joints, capacity);
  times_.assign(static_cast<std::size_t>(capacity), 0.0);
}

Eigen::Index ReferenceHistory::slot(Eigen::Index age) const {
  const Eigen::Index c = capacity();
  return (newest_ - age + c) % c;
}

void ReferenceHistory::push(double time, const Eigen::Ref<const Eigen::VectorXd>& position,
                            const Eigen::Ref<const Eigen::VectorXd>& velocity) {
  if (size_ > 0) {
    const double newest = times_[static_cast<std::size_t>(newest_)];
    if (time < newest) {
      throw std::logic_error(fmt::format("reference history: a command at {} s after one at {} s", time, newest));
    }
    if (time > newest) {
      newest_ = (newest_ + 1) % capacity();
      if (size_ < capacity()) ++size_;  // else the oldest is overwritten
    }
  } else {
    size_ = 1;
  }
  positions_.col(newest_) = position;
  velocities_.col(newest_) = velocity;
  times_[static_cast<std::size_t>(newest_)] = time;
}

void ReferenceHistory::at(double time, Eigen::Ref<Eigen::VectorXd> position,
                          Eigen::Ref<Eigen::VectorXd> velocity) const {
  if (size_ == 0) throw std::logic_error("reference history: no command yet");
  Eigen::Index age = 0;
  while (age + 1 < size_ && times_[static_cast<std::size_t>(slot(age))] > time) ++age;
  const Eigen::Index s = slot(age);
  const double since = time - times_[static_cast<std::size_t>(s)];
  velocity = velocities_.col(s);
  if (since > 0.0) {
    position = positions_.col(s) + since * velocities_.col(s);
  } else {
    position = positions_.col(s);  // the command's own time, or before the oldest
  }
}

}  // namespace pedilab
