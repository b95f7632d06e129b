// The figures are listed from their files (experiments/run/figures/<stage>/<key>_figure.cpp): the
// paper's seven, each with the stage its folder names, the paper's swept variable where it has
// one (known where it is built), a maker exactly where its stage is built, and in the paper's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/figures/figure_registry.hpp"

namespace pedilab {
namespace {

TEST(FigureRegistry, ListsThePapersFiguresInItsOrder) {
  std::vector<std::string> keys;
  for (const FigureEntry& f : figure_entries()) keys.push_back(f.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"fig6", "fig7", "fig10", "fig12", "fig14", "fig15", "fig16"}));
  EXPECT_EQ(figure_entry("fig9"), nullptr);
}

// A figure whose stage this build leaves out is known by its file alone: its key and stage.
TEST(FigureRegistry, SweepThePapersVariableAndNameAStage) {
  if (figure_entry("fig10")->make) {
    EXPECT_EQ(figure_entry("fig10")->sweep_key, "T");  // Fig. 10: the interval duration swept
  }
  EXPECT_EQ(figure_entry("fig16")->sweep_key, "beta");
  EXPECT_EQ(figure_entry("fig6")->sweep_key, "");
  EXPECT_EQ(figure_entry("fig6")->stage, "lipm");
  EXPECT_EQ(figure_entry("fig7")->stage, "whole-body");
}

TEST(FigureRegistry, HasAMakerExactlyWhereItsStageIsBuilt) {
  const std::vector<std::string> built = default_stages().names();
  for (const FigureEntry& f : figure_entries()) {
    const bool stage_built = std::find(built.begin(), built.end(), f.stage) != built.end();
    EXPECT_EQ(static_cast<bool>(f.make), stage_built) << f.key;
  }
  EXPECT_EQ(static_cast<bool>(figure_entry("fig7")->make), robot_layer_unbuilt_reason() == nullptr);
}

}  // namespace
}  // namespace pedilab
