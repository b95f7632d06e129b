#pragma once
// The paper's figures an experiment file can ask for (fig6, fig7, fig10, fig12, fig14, fig15, fig16), each made
// by one function for its chosen case. Every maker plans its case itself through the same shared
// parts (planner registry, stages' checks), writes its data and PNGs under
// <out>/figures/<name>/ and returns the report section body. What a file may ask of each (its
// sweep key, its stage) is experiments/run/figure_kinds.hpp, under the same names.

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "experiments/run/experiment_spec.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "reports/report/document.hpp"

namespace pedilab {

class RobotModel;

struct FigureContext {
  const ExperimentSpec* spec = nullptr;
  const EvaluationContext* evaluation = nullptr;  // shared planners
  PlannerSettings settings;
  std::shared_ptr<const RobotModel> robot;  // nullptr without the robot layer
  std::filesystem::path report_folder;  // images are returned relative to it
};

struct FigureSection {
  std::string title;
  Document body;
};

using FigureMaker = std::function<FigureSection(const FigureCase&, const FigureContext&)>;

// name -> maker, for every figure pedilab can draw.
const std::map<std::string, FigureMaker>& figure_makers();

// Shared by the makers: plan a case (the scenario with `variation` on its defaults).
PlanRun plan_case(const FigureContext& context, const std::string& planner, const Scenario& scenario);

FigureSection make_fig6(const FigureCase& c, const FigureContext& context);
FigureSection make_fig16(const FigureCase& c, const FigureContext& context);
FigureSection make_fig7(const FigureCase& c, const FigureContext& context);
FigureSection make_fig10(const FigureCase& c, const FigureContext& context);
FigureSection make_fig12(const FigureCase& c, const FigureContext& context);
FigureSection make_fig14(const FigureCase& c, const FigureContext& context);
FigureSection make_fig15(const FigureCase& c, const FigureContext& context);
// The report's snapshot strips (report.strips); throws RenderUnavailable without GL, as
// check_strips_renderable() does before any work.
FigureSection make_strips(const std::vector<StripCase>& strips, const FigureContext& context);
void check_strips_renderable();

}  // namespace pedilab
