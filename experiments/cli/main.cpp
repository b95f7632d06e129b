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

// The planner and its options, the same for plan and drive.
void add_planner_options(CLI::App* command, pedilab::PlannerChoice& planner) {
  command->add_option("--planner", planner.name, "planner (see pedilab list)")->capture_default_str();
  command->add_option("--planner-options", planner.options_file, "the planner's options (YAML map)");
  command->add_option("--option", planner.assignments, "KEY=VALUE: one planner option; repeatable")
      ->allow_extra_args(false);
}

// What the command line asked for: the command chosen and its options.
struct CommandLine {
  CLI::App* solve = nullptr;
  CLI::App* list = nullptr;
  CLI::App* plan = nullptr;
  CLI::App* run = nullptr;
  CLI::App* drive = nullptr;
  std::string solver = "bcr";
  pedilab::ListOptions list_options;
  pedilab::PlanOptions plan_options;
  pedilab::RunOptions run_options;
  pedilab::DriveOptions drive_options;
  std::vector<std::string> plugins;
};

CLI::App* add_plan_command(CLI::App& app, pedilab::PlanOptions& o) {
  auto* command = app.add_subcommand("plan", "plan a scenario; write trajectory, intervals, metrics, plots");
  command->add_option("scenario", o.scenario, "scenario file (YAML)")->required();
  add_planner_options(command, o.planner);
  command->add_option("--out", o.out, "output folder (replaced atomically)")->required();
  command->add_option("--dt", o.dt, "sampling period of trajectory.csv [s]")->capture_default_str();
  command->add_flag("!--no-plots", o.plots, "skip the gnuplot figures");
  command->add_flag("--whole-body", o.whole_body, "also run IK and the inverse-dynamics check");
  command->add_option("--robot", o.robot, "robot settings (default models/ut-mu2/robot.yaml)");
  add_render_options(command, o.render, false);
  return command;
}

CLI::App* add_run_command(CLI::App& app, pedilab::RunOptions& o) {
  auto* command = app.add_subcommand("run", "run an experiment: planners x scenarios x variations, report");
  command->add_option("experiment", o.experiment, "experiment file (YAML)")->required();
  command->add_option("--out", o.out, "output folder (resumable: rerun to continue)")->required();
  command->add_option("--threads", o.threads, "worker threads per rank (default: the file's, or all cores)");
  command->add_flag("--restart", o.restart,
                "discard the journal of a previous run in --out and start afresh (needed when the inputs changed)");
  return command;
}

CLI::App* add_drive_command(CLI::App& app, pedilab::DriveOptions& o) {
  auto* command = app.add_subcommand("drive", "drive a scenario on the simulated robot (MuJoCo): sim.csv, metrics, plots");
  command->add_option("scenario", o.scenario, "scenario file (YAML)")->required();
  add_planner_options(command, o.planner);
  command->add_option("--stabiliser", o.stabiliser.name,
                    "balance stabiliser (see pedilab list; default: the robot's, robot.yaml stabiliser.kind, else none; "
                    "none: open loop)");
  command->add_option("--stabiliser-option", o.stabiliser.assignments,
                    "KEY=VALUE: one stabiliser option (over robot.yaml's for the same stabiliser); repeatable")
      ->allow_extra_args(false);
  command->add_option("--stepping", o.stepping.name,
                    "stepping layer, online mode (see pedilab list; default none: the commanded footsteps)");
  command->add_option("--stepping-option", o.stepping.assignments, "KEY=VALUE: one stepping layer option; repeatable")
      ->allow_extra_args(false);
  command->add_option("--out", o.out, "output folder (replaced atomically)")->required();
  command->add_option("--mode", o.mode, "playback (planned beforehand) or online (replanned from the measured COM)")
      ->capture_default_str();
  command->add_option("--replan-every", o.replan_every,
                    "online: also replan the rest of each interval from the estimated state every DT s (0: every "
                    "control tick; boundary: at the interval boundaries only)")
      ->capture_default_str();
  command->add_option("--replan-blend", o.replan_blend,
                    "online with a feedback stabiliser: the IK target passes from the old plan to a replanned one "
                    "over this time constant [s] (0: at once)")
      ->capture_default_str();
  command->add_option("--estimator", o.estimator,
                    "COM state for online replanning: simulator (truth) or kinematic (encoders + IMU)")
      ->capture_default_str();
  command->add_option("--push", o.pushes, "T,FX,FY,DUR: a force [N] on the trunk from T for DUR [s]; repeatable")
      ->allow_extra_args(false);
  command->add_option("--robot", o.robot, "robot settings (robot.yaml; default: models/ut-mu2)");
  command->add_flag("!--no-plots", o.plots, "skip the gnuplot figures");
  add_render_options(command, o.render, true);
  return command;
}

// Every command and its options, the URDF package path and the plugins where they apply.
void add_commands(CLI::App& app, CommandLine& c) {
  c.solve = app.add_subcommand("solve", "solve one interval problem given as JSON on stdin");
  c.solve->add_option("--planner", c.solver, "interval solver (see pedilab list)")->capture_default_str();
  c.list = app.add_subcommand("list", "list the registered interval solvers, planners, stabilisers and stepping layers");
  c.list->add_flag("--options", c.list_options.options,
                   "also each planner's, stabiliser's and stepping layer's options (key, default, range, meaning)");
  c.list->add_flag("--json", c.list_options.json, "everything as JSON: names, descriptions, traits, options");
  c.plan = add_plan_command(app, c.plan_options);
  c.run = add_run_command(app, c.run_options);
  c.drive = add_drive_command(app, c.drive_options);
  // A URDF robot's package:// meshes (core/robot/package_path.hpp).
  for (auto [command, folders] : {std::pair{c.plan, &c.plan_options.package_path},
                                  std::pair{c.drive, &c.drive_options.package_path},
                                  std::pair{c.run, &c.run_options.package_path}}) {
    command->add_option("--package-path", *folders,
                        "DIR: a folder of packages for a URDF robot's package:// meshes, searched before "
                        "PEDILAB_PACKAGE_PATH; repeatable")
        ->allow_extra_args(false)
        ->check(CLI::ExistingDirectory);
  }
  // Plugins (core/planning/plugin.hpp) add planners before the command looks any up.
  for (CLI::App* command : {c.list, c.plan, c.run, c.drive}) {
    command->add_option("--plugin", c.plugins, "a shared library of planners to load (PEDILAB_PLUGIN); repeatable")
        ->allow_extra_args(false);
  }
}

// A usage error: one line, as every refusal, naming the command it was given to; exit 2.
int usage_error(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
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

// The chosen command, its plugins loaded first, every exception mapped to its exit status.
int run_command(const CommandLine& c, const pedilab::MpiSession& mpi) {
  using pedilab::run_guarded;
  if (!c.plugins.empty()) {
    const int status = run_guarded("pedilab", std::cerr, [&] {
      for (const std::string& plugin : c.plugins) pedilab::load_plugin(plugin);
      return pedilab::kExitOk;
    });
    if (status != pedilab::kExitOk) return status;
  }
  if (*c.solve) {
    return run_guarded("pedilab solve", std::cerr, [&] { return pedilab::run_solve(c.solver, std::cin, std::cout, std::cerr); });
  }
  if (*c.list) return run_guarded("pedilab list", std::cerr, [&] { return pedilab::run_list(c.list_options, std::cout); });
  if (*c.plan) {
    return run_guarded("pedilab plan", std::cerr,
                       [&] { return pedilab::run_plan_command(c.plan_options, std::cout, std::cerr); });
  }
  if (*c.drive) {
    return run_guarded("pedilab drive", std::cerr,
                       [&] { return pedilab::run_drive_command(c.drive_options, std::cout, std::cerr); });
  }
  if (*c.run) {
    // Every rank refuses the same input: rank 0 alone says so. A failure names its rank.
    const std::string prefix = mpi.size() > 1 ? "pedilab run: rank " + std::to_string(mpi.rank()) : "pedilab run";
    return run_guarded(
        prefix, std::cerr, [&] { return pedilab::run_experiment_command(c.run_options, mpi, std::cout, std::cerr); },
        mpi.rank() == 0);
  }
  return pedilab::kExitBadInput;
}

int run_cli(int argc, char** argv, const pedilab::MpiSession& mpi) {
  CLI::App app{"pedilab: biped walking pattern planning after Sugihara & Nakamura (T-RO 2009)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string text = pedilab::version_text();
    if (!text.empty() && text.back() == '\n') text.pop_back();  // CLI11 adds the last line break
    return text;
  }, "print the version, the commit built, the compiler and the dependencies' versions, then exit");
  CommandLine c;
  add_commands(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e);
      return pedilab::kExitOk;
    }
    return usage_error(app, e, argc, argv);
  }
  return run_command(c, mpi);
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
