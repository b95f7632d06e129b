// The report's snapshot strips (cf. the paper's Fig. 8): each chosen case planned, its whole-body
// check's postures or its simulated drive (playback, with the experiment's first stabiliser)
// rendered every `every` seconds into <out>/figures/strips/<planner>_<scenario>_<source>.png.
#include <fmt/format.h>

#include "core/driver/simulated_drive.hpp"
#include "core/planning/trajectory_sampling.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "experiments/render_request/render_request.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/points.hpp"
#include "experiments/run/point_evaluator.hpp"
#include "reports/render/offscreen_context.hpp"
#include "reports/render/robot_renderer.hpp"
#include "reports/render/snapshot_strip.hpp"

namespace pedilab {

namespace {

PostureSeries case_postures(const StripCase& c, const FigureContext& context, const PlanRun& run) {
  if (c.source == "drive") {
    SimulatedDrive sim(context.robot);
    DriveSettings settings;
    settings.stabiliser = context.evaluation->stabiliser(first_stabiliser(*context.spec));
    return postures_of(*context.robot, sim.drive.playback(run.plans, settings));
  }
  std::vector<WholeBodyTarget> targets;
  sample_plan_targets(run.plans, kWholeBodySamplePeriod, targets);
  return postures_of(run_whole_body(context.robot, targets, {{}, context.settings.ground_height}).joints);
}

}  // namespace

void check_strips_renderable() { const OffscreenContext probe; }

FigureSection make_strips(const std::vector<StripCase>& strips, const FigureContext& context) {
  const auto folder = context.report_folder / "figures" / "strips";
  std::filesystem::create_directories(folder);
  FigureSection s;
  s.title = "Snapshot strips (cf. Fig. 8)";
  s.body.paragraph("The robot every few tenths of a second, rendered by MuJoCo from one fixed side-oblique camera at "
                   "one scale, so it moves across the panels as it walks: the whole-body check's postures (IK of "
                   "the plan) or the simulated robot's measured ones (the drive stage's playback).");
  for (const StripCase& c : strips) {
    const PlanRun run = plan_case(context, c.planner, context.spec->scenario_named(c.scenario));
    const PostureSeries postures = case_postures(c, context, run);
    RobotRenderer renderer(*context.robot, *parse_render_size(c.size));  // the size was checked at load
    const std::string name = fmt::format("{}_{}_{}.png", c.planner, c.scenario, c.source);
    const StripReport report = write_snapshot_strip(renderer, *context.robot, postures, c.every, folder / name);
    s.body.image("figures/strips/" + name,
                 fmt::format("{} on {} ({}), every {} s: {} panels", c.planner, c.scenario, c.source, c.every,
                             report.panels));
  }
  return s;
}

}  // namespace pedilab
