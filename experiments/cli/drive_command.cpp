// `pedilab drive`: options, planning, both drives, the output folder.
#include "experiments/cli/drive_command.hpp"

#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/driver/replan_blend.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/drive/drive_mode.hpp"
#include "experiments/drive/drive_run.hpp"
#include "experiments/drive/drive_output.hpp"
#include "experiments/drive/push_option.hpp"
#include "experiments/output/output_folder.hpp"
#include "experiments/plan/scenario_plan.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/replan_every.hpp"
#include "experiments/render_request/open_renderer.hpp"
#include "reports/drive/drive_plots.hpp"
#include "reports/render/drive_video.hpp"
#include "reports/render/snapshot_strip.hpp"

namespace pedilab {

namespace {

void render_drive(RobotRenderer& renderer, const RobotModel& model, const DriveResult& r, const RenderOptions& o,
                  std::ostream& out) {
  if (!o.strip.empty()) {
    const StripReport strip = write_snapshot_strip(renderer, model, postures_of(model, r), o.strip_every, o.strip);
    out << fmt::format("rendered {} snapshots every {} s into {} ({:.2f} s)\n", strip.panels, o.strip_every,
                       o.strip.string(), strip.seconds);
  }
  if (!o.video.empty()) {
    const VideoReport video = write_drive_video(renderer, model, r, o.video, o.video_fps);
    out << fmt::format("rendered {} frames at {} fps into {} ({:.2f} s){}\n", video.frames, o.video_fps,
                       video.file.string(), video.seconds,
                       video.file == o.video ? "" : ": no ffmpeg on PATH, an animated PNG instead");
  }
}

// The command line's drive settings: mode, estimator, replan rate and blend, pushes. A bad value
// is one line on `err` and exit 2 (nullopt then).
std::optional<std::pair<DriveMode, DriveSettings>> parse_drive_settings(const DriveOptions& o, std::ostream& err) {
  const std::optional<DriveMode> mode = parse_drive_mode(o.mode);
  if (!mode) {
    err << fmt::format("pedilab drive: --mode: must be 'playback' or 'online', got '{}'\n", o.mode);
    return std::nullopt;
  }
  DriveSettings settings;
  const std::optional<ComEstimatorKind> estimator = parse_com_estimator(o.estimator);
  if (!estimator) {
    err << fmt::format("pedilab drive: --estimator: must be 'simulator' or 'kinematic', got '{}'\n", o.estimator);
    return std::nullopt;
  }
  settings.estimator.kind = *estimator;
  try {
    settings.replan_every = parse_replan_every(o.replan_every);
  } catch (const std::invalid_argument& e) {
    err << "pedilab drive: --replan-every: " << e.what() << '\n';
    return std::nullopt;
  }
  if (settings.replan_every && *mode == DriveMode::Playback) {
    err << "pedilab drive: --replan-every: playback drives plans made beforehand; use --mode online\n";
    return std::nullopt;
  }
  try {
    settings.replan_blend = checked_replan_blend(o.replan_blend);
  } catch (const std::invalid_argument& e) {
    err << "pedilab drive: --replan-blend: " << e.what() << '\n';
    return std::nullopt;
  }
  if (settings.replan_blend != 0.0 && *mode == DriveMode::Playback) {
    err << "pedilab drive: --replan-blend: playback never replans; use --mode online\n";
    return std::nullopt;
  }
  for (const std::string& text : o.pushes) {
    try {
      settings.pushes.push_back(parse_push(text));
    } catch (const std::invalid_argument& e) {
      err << "pedilab drive: --push: " << e.what() << '\n';
      return std::nullopt;
    }
  }
  return std::pair{*mode, settings};
}

// sim.csv, intervals.csv, footsteps.csv, metrics.json, the plots and renders, into --out at once.
void write_drive_outputs(const DriveOptions& o, const ScenarioPlan& planned, const DrivenScenario& driven,
                         const DriveSettings& settings, const std::string& title, RobotRenderer* renderer,
                         std::ostream& out) {
  const RobotModel& model = *planned.robot;
  const DriveResult& r = *driven.result;
  StagedOutputFolder folder(o.out);  // I/O and plotting failures escape: exit status 1
  write_sim_csv(folder.path() / "sim.csv", model, r);
  write_drive_intervals_csv(folder.path() / "intervals.csv", r);
  write_footsteps_csv(folder.path() / "footsteps.csv", r, driven.metrics, model.total_mass() * model.gravity(),
                      driven.stepping.entry->name);
  write_file_atomically(folder.path() / "metrics.json", driven.document.dump(2) + "\n");
  if (o.plots) {
    plot_drive_zmp(folder.path() / "plots", r, settings.pushes, model.sole_geometry(), title);
    plot_drive_com(folder.path() / "plots", r, settings.pushes, title);
  }
  if (renderer) render_drive(*renderer, model, r, o.render, out);
  folder.commit();
}

// The drive's outcome on stdout: how it ended, its tracking, heading, layers and timing.
void print_drive_summary(const DriveOptions& o, const Scenario& scenario, DriveMode mode, const DrivenScenario& driven,
                         const DriveSettings& settings, const std::string& stabiliser, std::ostream& out) {
  const DriveResult& r = *driven.result;
  const DriveMetrics& metrics = driven.metrics;
  const double simulated = static_cast<double>(r.samples.size()) * r.control_period;
  out << fmt::format("drove {} with {} ({}) into {}: {}", scenario.name, o.planner.name, to_string(mode), o.out.string(),
                     to_string(r.end));
  if (r.fall) out << fmt::format(" at t = {:.3f} s ({})", r.fall->time, r.fall->detail);
  out << '\n';
  out << fmt::format("  measured vs planned ZMP: max {:.1f} mm, RMS {:.1f} mm; COM: max {:.1f} mm, RMS {:.1f} mm; "
                     "foot slip max {:.1f} mm; peak torque {:.0f} % of its limit ({}, {:.3g} N m)\n",
                     1e3 * metrics.zmp_error_max, 1e3 * metrics.zmp_error_rms, 1e3 * metrics.com_error_max,
                     1e3 * metrics.com_error_rms, 1e3 * metrics.foot_slip_max, 100.0 * metrics.torque_ratio_max,
                     metrics.torque_ratio_max_joint, metrics.torque_ratio_max_limit);
  out << fmt::format("  trunk heading at the end {:.1f} deg (planned {:.1f} deg), its error max {:.1f} deg\n",
                     kDegreesPerRadian * metrics.trunk_yaw_end, kDegreesPerRadian * metrics.planned_heading_end,
                     kDegreesPerRadian * metrics.heading_error_max);
  out << fmt::format("  stabiliser {} ({})\n", stabiliser,
                     driven.stabiliser.entry->traits.feedback ? "feedback" : "open loop");
  if (driven.stepping.entry->traits.feedback) {
    int moved = 0;
    for (const IntervalRecord& i : r.intervals) moved += i.stepping_moved ? 1 : 0;
    out << fmt::format("  stepping {}: {}\n", driven.stepping.entry->name,
                       driven.stepping_applies ? fmt::format("{} foot placements moved", moved)
                                               : std::string("not applicable (the planner chooses its footsteps)"));
  }
  out << fmt::format("  {:.2f} s simulated in {:.3f} s of wall time ({:.1f}x real time)\n", simulated, r.timing.total,
                     r.timing.total > 0.0 ? simulated / r.timing.total : 0.0);
  if (settings.replan_every) {
    out << fmt::format("  replanned within intervals every {} s: {} replans, {} refused, reference ZMP jump max {:.3g} mm\n",
                       *settings.replan_every, r.replans, r.replans_refused, 1e3 * r.replan_zmp_jump_max);
  }
}

}  // namespace

int run_drive_command(const DriveOptions& o, std::ostream& out, std::ostream& err) {
  const auto parsed = parse_drive_settings(o, err);
  if (!parsed) return kExitBadInput;
  const auto& [mode, settings] = *parsed;
  check_render_options(o.render);
  check_output_folder(o.out);  // before any work
  ScenarioPlan planned = plan_scenario_file(o.scenario, o.robot, o.planner, o.package_path);  // as `pedilab plan` plans
  for (const std::string& note : planned.robot_notes) err << "pedilab drive: note: " << note << "\n";
  const std::shared_ptr<const RobotModel>& model = planned.robot;
  // Checked before the robot is simulated (the robot's default when none is named).
  const std::string stabiliser = resolve_stabiliser(o.stabiliser, model->settings(), default_registries()).entry->name;
  const ResolvedStepping stepping = resolve_stepping(o.stepping, default_registries());
  make_stepping(stepping, planned.settings);  // its settings checked before the robot is simulated
  if (mode == DriveMode::Playback && stepping.entry->traits.feedback) {
    err << fmt::format("pedilab drive: --stepping {}: playback drives plans made beforehand, their footsteps cannot be "
                       "moved; use --mode online\n",
                       stepping.entry->name);
    return kExitBadInput;
  }
  const std::unique_ptr<RobotRenderer> renderer = open_renderer(*model, o.render);  // without GL: exit 1, nothing written
  const DrivenScenario driven =
      drive_scenario(planned, o.planner.name, mode, settings, o.stabiliser, o.stepping);  // SimulationDiverged: exit 1
  for (const std::string& note : driven.sim->robot.settings().notes) err << "pedilab drive: note: " << note << '\n';
  const std::string title =
      fmt::format("{} / {} ({}, stabiliser {})", planned.scenario.name, o.planner.name, to_string(mode), stabiliser);
  write_drive_outputs(o, planned, driven, settings, title, renderer.get(), out);
  print_drive_summary(o, planned.scenario, mode, driven, settings, stabiliser, out);
  const DriveResult& r = *driven.result;
  if (!r.replan_refusal.empty()) err << "pedilab drive: note: first refused replan: " << r.replan_refusal << '\n';
  // A drive stopped by an unsolved plan or an IK failure did not drive the motion: its outputs are
  // written (they show where and why), and the exit status says it failed. A fall is a result.
  if (!r.failure.empty()) {
    err << fmt::format("pedilab drive: the run ended early ({}): {}\n", to_string(r.end), r.failure);
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace pedilab
