#pragma once
// `pedilab drive SCENARIO.yaml --planner NAME --out DIR [--mode playback|online]
// [--estimator simulator|kinematic] [--push T,FX,FY,DUR]... [--stabiliser NAME
// [--stabiliser-option KEY=VALUE]...] [--stepping NAME [--stepping-option KEY=VALUE]...]`: the
// scenario planned and driven on the simulated robot (MuJoCo, joint servos tracking the whole-body IK's references, corrected every tick by the
// balance stabiliser: the robot's default, robot.yaml `stabiliser:`, unless --stabiliser names
// one; `none`, open loop, when neither does; online replanning from the estimator's COM state,
// each foot placement moved first by the stepping layer, `none` (the commanded ones) by default).
// A stepping layer other than `none` with --mode playback is refused (exit 2): the plans played
// back were made beforehand, nothing can move their footsteps.
// Writes into DIR, atomically: sim.csv, intervals.csv, metrics.json (with the playback / online
// comparison: both modes are driven, with the same pushes and stabiliser) and plots/drive_zmp.png,
// plots/drive_com.png of the chosen mode.
//
// A fall, a posture the IK cannot reach and a plan the planner refuses end the run as a result
// (metrics.json: "fell", "end"; exit 0). Bad input exits 2, a diverging simulation or an I/O
// failure 1 (nothing written).

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/registry/stepping_options.hpp"
#include "experiments/plan/planner_choice.hpp"
#include "experiments/render_request/render_request.hpp"

namespace pedilab {

struct DriveOptions {
  std::filesystem::path scenario;
  PlannerChoice planner;
  StabiliserChoice stabiliser;
  SteppingChoice stepping;  // online mode only: playback refuses a layer other than none
  std::filesystem::path out;
  std::string mode = "playback";
  std::string estimator = "simulator";  // what online replanning is given: simulator | kinematic
  std::string replan_every = "boundary";  // online: also replan within intervals (parse_replan_every)
  double replan_blend = 0.0;               // online, feedback stabiliser: bumpless replans [s]
  std::vector<std::string> pushes;  // each T,FX,FY,DUR
  std::filesystem::path robot;      // robot.yaml; empty: the default robot
  std::vector<std::filesystem::path> package_path;  // --package-path: a URDF's package:// folders
  bool plots = true;
  RenderOptions render;             // strip (and video): rendered only when a file is given
};

int run_drive_command(const DriveOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pedilab
