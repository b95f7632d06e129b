// The exact first entry of a cubic ZMP into a range (core/lipm/polynomial_entry): the least time
// inside, never a time outside, including entries too brief for any sampling to see.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/lipm/axis_trajectory.hpp"
#include "core/lipm/polynomial_entry.hpp"

namespace pedilab {
namespace {

double cubic(const std::array<double, 4>& c, double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }

TEST(PolynomialFirstEntry, IsTheLeastTimeInsideOnRandomCubics) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  std::uniform_real_distribution<double> position(-0.6, 0.6);
  constexpr int kDense = 20000;
  int entered = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const std::array<double, 4> c{coefficient(rng), 3.0 * coefficient(rng), 6.0 * coefficient(rng),
                                  6.0 * coefficient(rng)};
    const double centre = position(rng);
    const Range range{centre - 0.05, centre + 0.05};
    const double length = 1.0;
    const auto entry = polynomial_first_entry(c, length, range);
    // A dense scan's first sample inside: the exact entry is at or before it, within one step.
    std::optional<double> sampled;
    for (int i = 0; i <= kDense && !sampled; ++i) {
      if (range.contains(cubic(c, length * i / kDense))) sampled = length * i / kDense;
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    if (!entry) {
      EXPECT_FALSE(sampled.has_value());
      continue;
    }
    ++entered;
    EXPECT_TRUE(range.contains(cubic(c, *entry)));
    EXPECT_GE(*entry, 0.0);
    EXPECT_LE(*entry, length);
    if (sampled) {
      EXPECT_LE(*entry, *sampled);
      EXPECT_GT(*entry, *sampled - length / kDense - 1e-15);
    }
    // Just before the entry the cubic is outside (an entry at 0 has no before).
    if (*entry > 1e-9) {
      EXPECT_FALSE(range.contains(cubic(c, *entry - 1e-12)));
    }
  }
  EXPECT_GT(entered, 100);  // the trials exercise entries, not only misses
}

TEST(PolynomialFirstEntry, FindsAnEntryTooBriefForSampling) {
  // (t - 0.3)^2 - 1e-6 dips below 0 for 2 ms of a 1 s piece: between the old scan's 64 samples.
  const double depth = 1e-6;
  const std::array<double, 4> c{0.09 - depth, -0.6, 1.0, 0.0};
  const Range range{-10.0, 0.0};
  const auto entry = polynomial_first_entry(c, 1.0, range);
  ASSERT_TRUE(entry.has_value());
  EXPECT_NEAR(*entry, 0.3 - std::sqrt(depth), 1e-12);
}

TEST(PolynomialFirstEntry, EntersAtTheNearerBoundWhenPassingThrough) {
  // A steep line through a narrow range: the entry is where it meets the first bound.
  const std::array<double, 4> c{1.0, -100.0, 0.0, 0.0};
  const auto entry = polynomial_first_entry(c, 1.0, Range{0.4, 0.41});
  ASSERT_TRUE(entry.has_value());
  EXPECT_NEAR(*entry, 0.0059, 1e-15);
  EXPECT_TRUE((Range{0.4, 0.41}.contains(cubic(c, *entry))));
}

TEST(PolynomialFirstEntry, HandlesConstantsTouchesAndStartsInside) {
  EXPECT_FALSE(polynomial_first_entry({0.5, 0.0, 0.0, 0.0}, 1.0, Range{0.0, 0.1}).has_value());
  EXPECT_EQ(*polynomial_first_entry({0.05, 0.0, 0.0, 0.0}, 1.0, Range{0.0, 0.1}), 0.0);
  EXPECT_EQ(*polynomial_first_entry({0.05, 3.0, -2.0, 1.0}, 1.0, Range{0.0, 0.1}), 0.0);
  // 0.5 + t - t^2 peaks at 0.75, t = 0.5: it touches the range there.
  const auto touch = polynomial_first_entry({0.5, 1.0, -1.0, 0.0}, 1.0, Range{0.75, 2.0});
  ASSERT_TRUE(touch.has_value());
  EXPECT_NEAR(*touch, 0.5, 1e-7);  // a tangent root: only sqrt(eps)-conditioned
  // Turning back before reaching the range.
  EXPECT_FALSE(polynomial_first_entry({0.0, 1.0, -1.0, 0.0}, 1.0, Range{0.3, 0.4}).has_value());
  // Reaching it only after the piece ends.
  EXPECT_FALSE(polynomial_first_entry({0.0, 1.0, 0.0, 0.0}, 0.2, Range{0.25, 0.5}).has_value());
}

TEST(PolynomialFirstEntry, IsWhatTheTrajectoryReportsForPolynomialPieces) {
  AxisTrajectory trajectory;
  trajectory.reset(5.8, 0.6);
  trajectory.add_piece(AxisTrajectory::piece_from_state(5.8, 0.0, 0.0, 0.0, {0.047, 0.0, 0.0, 0.0}));
  const std::array<double, 4> blend{0.047, -0.1, -2.0, 3.0};
  trajectory.add_piece(AxisTrajectory::piece_from_state(5.8, 0.2, 0.0, 0.0, blend));
  const Range sole{-0.0816, -0.0124};
  const auto entry = trajectory.first_entry(sole);
  ASSERT_TRUE(entry.has_value());
  EXPECT_EQ(*entry, 0.2 + *polynomial_first_entry(blend, 0.4, sole));
  EXPECT_TRUE(sole.contains(trajectory.zmp(*entry)));
}

}  // namespace
}  // namespace pedilab
