// The pedilab command-line front end. CLI11 is included here only (it is a heavy header).
// Every exception escaping a command ends here, in run_guarded (exit_status.hpp): an exit status
// and one line on stderr, never std::terminate.
#include <iostream>
#include <optional>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "experiments/cli/drive_command.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/cli/exit_status.hpp"
#include "experiments/cli/list_command.hpp"
#include "experiments/cli/plan_command.hpp"
#include "experiments/cli/run_command.hpp"
#include "experiments/run/mpi_session.hpp"
#include "experiments/cli/solve_command.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/version.hpp"

namespace {

// The render options, the same for plan and drive (drive also has the video).
void add_render_options(CLI::App* command, pedilab::RenderOptions& o, bool video) {
  command->add_option("--render-strip", o.strip, "render a snapshot strip (PNG): the robot every --strip-every");
  command->add_option("--strip-every", o.strip_every, "period of the strip's snapshots [s]")->capture_default_str();
  if (video) {
    command->add_option("--render-video", o.video,
                        "render a video of the drive: FILE.mp4 (ffmpeg; animated PNG beside it without) or FILE.png");
  }
  command->add_option("--render-size", o.size, "size of a frame or panel, WxH [px]")->capture_default_str();
}

int run_cli(int argc, char** argv, const pedilab::MpiSession& mpi) {
  CLI::App app{"pedilab: biped walking pattern planning after Sugihara & Nakamura (T-RO 2009)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string text = pedilab::version_text();
    if (!text.empty() && text.back() == '\n') text.pop_back();  // CLI11 adds the last line break
    return text;
  }, "print the version, the commit built, the compiler and the dependencies' versions, then exit");

  auto* solve = app.add_subcommand("solve", "solve one interval problem given as JSON on stdin");
  std::string solver = "bcr";
  solve->add_option("--planner", solver, "interval solver (see pedilab list)")->capture_default_str();

  auto* list = app.add_subcommand("list", "list the registered interval solvers, planners, stabilisers and stepping layers");
  pedilab::ListOptions list_options;
  list->add_flag("--options", list_options.options,
                 "also each planner's, stabiliser's and stepping layer's options (key, default, range, meaning)");
  list->add_flag("--json", list_options.json, "everything as JSON: names, descriptions, traits, options");

  auto* plan = app.add_subcommand("plan", "plan a scenario; write trajectory, intervals, metrics, plots");
  pedilab::PlanOptions plan_options;
  plan->add_option("scenario", plan_options.scenario, "scenario file (YAML)")->required();
  plan->add_option("--planner", plan_options.planner.name, "planner (see pedilab list)")->capture_default_str();
  plan->add_option("--planner-options", plan_options.planner.options_file, "the planner's options (YAML map)");
  plan->add_option("--option", plan_options.planner.assignments, "KEY=VALUE: one planner option; repeatable")
      ->allow_extra_args(false);
  plan->add_option("--out", plan_options.out, "output folder (replaced atomically)")->required();
  plan->add_option("--dt", plan_options.dt, "sampling period of trajectory.csv [s]")->capture_default_str();
  plan->add_flag("!--no-plots", plan_options.plots, "skip the gnuplot figures");
  plan->add_flag("--whole-body", plan_options.whole_body, "also run IK and the inverse-dynamics check");
  plan->add_option("--robot", plan_options.robot, "robot settings (default models/ut-mu2/robot.yaml)");
  add_render_options(plan, plan_options.render, false);

  auto* run = app.add_subcommand("run", "run an experiment: planners x scenarios x variations, report");
  pedilab::RunOptions run_options;
  run->add_option("experiment", run_options.experiment, "experiment file (YAML)")->required();
  run->add_option("--out", run_options.out, "output folder (resumable: rerun to continue)")->required();
  run->add_option("--threads", run_options.threads, "worker threads per rank (default: the file's, or all cores)");
  run->add_flag("--restart", run_options.restart,
                "discard the journal of a previous run in --out and start afresh (needed when the inputs changed)");

  auto* drive = app.add_subcommand("drive", "drive a scenario on the simulated robot (MuJoCo): sim.csv, metrics, plots");
  pedilab::DriveOptions drive_options;
  drive->add_option("scenario", drive_options.scenario, "scenario file (YAML)")->required();
  drive->add_option("--planner", drive_options.planner.name, "planner (see pedilab list)")->capture_default_str();
  drive->add_option("--planner-options", drive_options.planner.options_file, "the planner's options (YAML map)");
  drive->add_option("--option", drive_options.planner.assignments, "KEY=VALUE: one planner option; repeatable")
      ->allow_extra_args(false);
  drive->add_option("--stabiliser", drive_options.stabiliser.name,
                    "balance stabiliser (see pedilab list; default: the robot's, robot.yaml stabiliser.kind, else none; "
                    "none: open loop)");
  drive->add_option("--stabiliser-option", drive_options.stabiliser.assignments,
                    "KEY=VALUE: one stabiliser option (over robot.yaml's for the same stabiliser); repeatable")
      ->allow_extra_args(false);
  drive->add_option("--stepping", drive_options.stepping.name,
                    "stepping layer, online mode (see pedilab list; default none: the commanded footsteps)");
  drive->add_option("--stepping-option", drive_options.stepping.assignments, "KEY=VALUE: one stepping layer option; repeatable")
      ->allow_extra_args(false);
  drive->add_option("--out", drive_options.out, "output folder (replaced atomically)")->required();
  drive->add_option("--mode", drive_options.mode, "playback (planned beforehand) or online (replanned from the measured COM)")
      ->capture_default_str();
  drive->add_option("--replan-every", drive_options.replan_every,
                    "online: also replan the rest of each interval from the estimated state every DT s (0: every "
                    "control tick; boundary: at the interval boundaries only)")
      ->capture_default_str();
  drive->add_option("--replan-blend", drive_options.replan_blend,
                    "online with a feedback stabiliser: the IK target passes from the old plan to a replanned one "
                    "over this time constant [s] (0: at once)")
      ->capture_default_str();
  drive->add_option("--estimator", drive_options.estimator,
                    "COM state for online replanning: simulator (truth) or kinematic (encoders + IMU)")
      ->capture_default_str();
  drive->add_option("--push", drive_options.pushes, "T,FX,FY,DUR: a force [N] on the trunk from T for DUR [s]; repeatable")
      ->allow_extra_args(false);
  drive->add_option("--robot", drive_options.robot, "robot settings (robot.yaml; default: models/ut-mu2)");
  drive->add_flag("!--no-plots", drive_options.plots, "skip the gnuplot figures");
  add_render_options(drive, drive_options.render, true);

  // A URDF robot's package:// meshes (core/robot/package_path.hpp).
  for (auto [command, folders] : {std::pair{plan, &plan_options.package_path}, std::pair{drive, &drive_options.package_path},
                                  std::pair{run, &run_options.package_path}}) {
    command->add_option("--package-path", *folders,
                        "DIR: a folder of packages for a URDF robot's package:// meshes, searched before "
                        "PEDILAB_PACKAGE_PATH; repeatable")
        ->allow_extra_args(false)
        ->check(CLI::ExistingDirectory);
  }

  // Plugins (core/planning/plugin.hpp) add planners before the command looks any up.
  std::vector<std::string> plugins;
  for (CLI::App* command : {list, plan, run, drive}) {
    command->add_option("--plugin", plugins, "a shared library of planners to load (PEDILAB_PLUGIN); repeatable")
        ->allow_extra_args(false);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e);
      return pedilab::kExitOk;
    }
    // A usage error: one line, as every refusal, naming the command it was given to.
    std::string command = "pedilab";
    for (const CLI::App* sub : app.get_subcommands()) command += " " + sub->get_name();
    std::string message = pedilab::one_line(e.what());
    if (command == "pedilab" && argc > 1 && argv[1][0] != '-') {  // CLI11 says only "A subcommand is required"
      std::vector<std::string> names;
      for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
      message = fmt::format("unknown command '{}' (commands: {})", argv[1], fmt::join(names, ", "));
    }
    std::cerr << command << ": " << message << " (" << command << " --help)" << std::endl;
    return pedilab::kExitBadInput;
  }
  using pedilab::run_guarded;
  if (!plugins.empty()) {
    const int status = run_guarded("pedilab", std::cerr, [&] {
      for (const std::string& plugin : plugins) pedilab::load_plugin(plugin);
      return pedilab::kExitOk;
    });
    if (status != pedilab::kExitOk) return status;
  }
  if (*solve) return run_guarded("pedilab solve", std::cerr, [&] { return pedilab::run_solve(solver, std::cin, std::cout, std::cerr); });
  if (*list) return run_guarded("pedilab list", std::cerr, [&] { return pedilab::run_list(list_options, std::cout); });
  if (*plan) {
    return run_guarded("pedilab plan", std::cerr, [&] { return pedilab::run_plan_command(plan_options, std::cout, std::cerr); });
  }
  if (*drive) {
    return run_guarded("pedilab drive", std::cerr,
                       [&] { return pedilab::run_drive_command(drive_options, std::cout, std::cerr); });
  }
  if (*run) {
    // Every rank refuses the same input: rank 0 alone says so. A failure names its rank.
    const std::string prefix = mpi.size() > 1 ? "pedilab run: rank " + std::to_string(mpi.rank()) : "pedilab run";
    return run_guarded(
        prefix, std::cerr, [&] { return pedilab::run_experiment_command(run_options, mpi, std::cout, std::cerr); },
        mpi.rank() == 0);
  }
  return pedilab::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // MPI only under mpirun. Its set-up failing, or anything thrown outside a command (CLI11's own
  // set-up, static initialisation of the registries), is still one line and an exit status.
  std::optional<pedilab::MpiSession> mpi;  // finalised after the command, on every path
  return pedilab::run_guarded("pedilab", std::cerr, [&] {
    mpi.emplace(&argc, &argv);
    return run_cli(argc, argv, *mpi);
  });
}
