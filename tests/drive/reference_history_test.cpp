// ReferenceHistory: the reference in force at a time (the newest command given by then, advanced
// with its velocity), before the oldest command, a second command at the same time, the ring
// overwriting the oldest once full, and its capacity.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "core/driver/reference_history.hpp"

namespace pedilab {
namespace {

Eigen::Vector2d v2(double a, double b) { return {a, b}; }

TEST(ReferenceHistory, GivesTheNewestCommandByThenAdvancedWithItsVelocity) {
  ReferenceHistory h(2, 0.01, 0.001);
  h.push(0.000, v2(1.0, 2.0), v2(0.0, 0.0));
  h.push(0.001, v2(1.1, 2.0), v2(10.0, -5.0));
  h.push(0.002, v2(1.3, 1.9), v2(20.0, 0.0));
  Eigen::Vector2d p, v;
  h.at(0.0015, p, v);  // the second command, 0.5 ms on
  EXPECT_EQ(v, v2(10.0, -5.0));
  EXPECT_NEAR(p(0), 1.1 + 10.0 * 0.0005, 1e-15);
  EXPECT_NEAR(p(1), 2.0 - 5.0 * 0.0005, 1e-15);
  h.at(0.001, p, v);  // at a command's own time: exactly that command
  EXPECT_EQ(p, v2(1.1, 2.0));
  h.at(0.0025, p, v);
  EXPECT_NEAR(p(0), 1.3 + 20.0 * 0.0005, 1e-15);
  h.at(-0.004, p, v);  // before the oldest: the oldest as given
  EXPECT_EQ(p, v2(1.0, 2.0));
  EXPECT_EQ(v, v2(0.0, 0.0));
}

TEST(ReferenceHistory, ASecondCommandAtTheSameTimeReplacesTheFirst) {
  ReferenceHistory h(2, 0.0, 0.001);
  EXPECT_EQ(h.capacity(), 2);
  h.push(0.0, v2(1.0, 1.0), v2(0.0, 0.0));
  h.push(0.0, v2(3.0, 3.0), v2(1.0, 1.0));
  Eigen::Vector2d p, v;
  h.at(0.0, p, v);
  EXPECT_EQ(p, v2(3.0, 3.0));
  EXPECT_THROW(h.push(-0.001, v2(0.0, 0.0), v2(0.0, 0.0)), std::logic_error) << "time runs forward";
}

TEST(ReferenceHistory, KeepsTheCommandsOfItsSpanAndOverwritesOlderOnes) {
  ReferenceHistory h(1, 0.75, 0.25);  // 3 periods (binary fractions: exact times): 3 + 2 slots
  ASSERT_EQ(h.capacity(), 5);
  Eigen::Matrix<double, 1, 1> p, v;
  const Eigen::Matrix<double, 1, 1> zero = Eigen::Matrix<double, 1, 1>::Zero();
  for (int k = 0; k < 20; ++k) {
    h.push(0.25 * k, Eigen::Matrix<double, 1, 1>(k), zero);
    // The command given `span` before the newest is still there, for any k.
    h.at(0.25 * k - 0.75, p, v);
    EXPECT_EQ(p(0), std::max(0, k - 3)) << k;
  }
  h.at(0.0, p, v);  // long overwritten: the oldest kept
  EXPECT_EQ(p(0), 15.0);
}

TEST(ReferenceHistory, RefusesBadSizesAndAnEmptyQuery) {
  EXPECT_THROW(ReferenceHistory(2, -1.0, 0.001), std::invalid_argument);
  EXPECT_THROW(ReferenceHistory(2, 0.01, 0.0), std::invalid_argument);
  ReferenceHistory h(2, 0.01, 0.001);
  Eigen::Vector2d p, v;
  EXPECT_THROW(h.at(0.0, p, v), std::logic_error);
}

}  // namespace
}  // namespace pedilab
