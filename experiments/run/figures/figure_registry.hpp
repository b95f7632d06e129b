#pragma once
// The figures an experiment file can ask for (`figures.<key>`: the paper's fig6, fig7, fig10, fig12,
// fig14, fig15, fig16), one file each: experiments/run/figures/<stage>/<key>_figure.cpp defines
// `FigureEntry <key>_figure()` (its key, sweep key and maker), and the build lists every such file
// (cmake/EntryList.cmake), so adding a figure is adding its file. The folder names the stage whose
// machinery the figure draws on (lipm, whole_body: the stage "whole-body"); a build without that
// stage still knows the figure's name and skips it with a line. Every maker plans its case itself
// through the same shared parts (planner registry, stages' checks), writes its data and PNGs under
// <out>/figures/<key>/ and returns the report section body.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "reports/report/report_sections.hpp"

namespace pedilab {

class RobotModel;

struct FigureContext {
  const ExperimentSpec* spec = nullptr;
  const EvaluationContext* evaluation = nullptr;  // shared planners
  PlannerSettings settings;
  std::shared_ptr<const RobotModel> robot;  // nullptr without the robot layer
  std::filesystem::path report_folder;  // images are returned relative to it
};

using FigureSection = ReportSection;

using FigureMaker = std::function<FigureSection(const FigureCase&, const FigureContext&)>;

struct FigureEntry {
  std::string key;        // figures.<key> in an experiment file; the file is <key>_figure.cpp
  std::string sweep_key;  // the case's swept values (`T: [...]`, `beta: [...]`); empty: one case
  std::string stage;      // the stage it draws on: its folder's name, '_' read as '-'
  FigureMaker make;       // empty: this build leaves the stage out
};

// Every figure, built or not, in key order (fig6 before fig10). Throws std::logic_error if a
// file's entry disagrees with its file name or folder.
const std::vector<FigureEntry>& figure_entries();

// The entry of `key`, or nullptr for a key no figure has.
const FigureEntry* figure_entry(std::string_view key);

// Shared by the makers: plan a case (the scenario with `variation` on its defaults).
PlanRun plan_case(const FigureContext& context, const std::string& planner, const Scenario& scenario);

// The report's snapshot strips (report.strips); throws RenderUnavailable without GL, as
// check_strips_renderable() does before any work.
FigureSection make_strips(const std::vector<StripCase>& strips, const FigureContext& context);
void check_strips_renderable();

}  // namespace pedilab
