// The figure table the spec reader walks and the makers the report draws with name the same
// figures: a figure readable from a file has its maker (the whole-body ones where the robot layer
// is built; without it the reader skips them with their stage), and no maker is unreachable.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "experiments/run/figure_kinds.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/figures/figure_registry.hpp"

namespace pedilab {
namespace {

TEST(FigureKinds, AreTheFiguresThatHaveMakers) {
  std::set<std::string> kinds, makers;
  const bool robot_layer = robot_layer_unbuilt_reason() == nullptr;
  for (const FigureKind& f : kFigureKinds) {
    if (robot_layer || f.stage != "whole-body") kinds.emplace(f.key);
  }
  for (const auto& [name, maker] : figure_makers()) makers.insert(name);
  EXPECT_EQ(kinds, makers);
}

TEST(FigureKinds, SweepTheirPapersVariableAndNameAStage) {
  EXPECT_EQ(figure_kind("fig10")->sweep_key, "T");  // Fig. 10: the interval duration swept
  EXPECT_EQ(figure_kind("fig16")->sweep_key, "beta");
  EXPECT_EQ(figure_kind("fig6")->sweep_key, "");
  for (const FigureKind& f : kFigureKinds) EXPECT_TRUE(f.stage == "lipm" || f.stage == "whole-body") << f.key;
  EXPECT_EQ(figure_kind("fig9"), nullptr);
}

}  // namespace
}  // namespace pedilab
