#pragma once
// Experiment files: planners x scenarios x parameter variations, the stages to run for each, the
// paper's figures to draw and an optional weight-tuning study. Schema (paths are relative to the
// experiment file):
//
//   name: default
//   description: one line                     # optional
//   planners:                                 # or: all (every registered planner, defaults)
//     - bcr                                   # a registered planner with its default options
//     - {name: nlp-ipopt-m8, planner: nlp-ipopt, options: {support_margin: 0.008}}   # a variant
//   scenarios: [scenarios/walk-forward.yaml]   # files, and generated motions:
//                                             # {generate: {...}}, see scenario/generated_motions.hpp
//   stages: [lipm, whole-body, drive]         # lipm always runs first
//   stabilisers:                              # optional (default: [none]); every drive stage's
//     - none                                  # points run with each, a factor beside the planners
//     - dcm-tracking                          # a registered stabiliser (robot.yaml's options for it)
//     - {name: dcm-soft, stabiliser: dcm-tracking, options: {dcm_gain: 1.5}}   # a variant
//   stepping:                                 # optional (default: [none]); the stepping layers the
//     - none                                  # online drives (drive-online, tick, online trials)
//     - capture-point                         # run with, a factor beside the stabilisers
//     - {name: cp-2, stepping: capture-point, options: {gain: 2}}   # a variant
//   replan_every: [boundary, 0, 0.01]         # optional (default: [boundary]); the online drives'
//                                             # replanning within intervals (s; 0: every tick),
//                                             # a factor beside the stepping layers
//   dt: 0.005                                 # optional, sampling period of the checks [s]
//   robot: ../models/ut-mu2/robot.yaml        # optional, the robot settings (default: UT-mu2)
//   threads: 0                                # optional, 0 = all cores
//   variations:                               # optional; the cartesian product of the lists,
//     T: [0.6, 0.7]                           # each applied to the scenario's defaults
//     beta: [0.5, 1.0]                        # (T, beta, lift, com_height: numbers;
//     weights.x: [[16, 0.1, 2, 18]]           #  alpha: [ax, ay] pairs; weights.x/.y: quadruples)
//     nlp-ipopt.smoothness: [1.0e-4, 1.0e-2]  # VARIANT.OPTION: an option of one planner variant,
//                                             # varied for that variant's points only
//   figures:                                  # optional; the paper's figures for chosen cases
//     fig6: {planner: bcr, scenario: walk-forward}
//     fig7: {planner: bcr, scenario: walk-forward}
//     fig10: {planner: bcr, scenario: walk-forward, T: [0.6, 0.7, 0.8, 0.9]}
//     fig12: {planner: bcr, scenario: step-variation}
//     fig14: {planner: bcr, scenario: walk-forward}
//     fig15: {planner: bcr, scenario: step-variation}
//     fig16: {planner: bcr, scenario: walk-forward, beta: [0.5, 0.6, ...]}
//   report:                                   # optional; snapshot strips (cf. Fig. 8) in the report
//     strips:
//       - {planner: bcr, scenario: walk-forward, source: drive, every: 0.2, size: 480x360}
//                                             # source: whole-body (default) or drive; every [s]
//   study: {...}                              # optional, see study/study_spec.hpp
//   robustness: {...}                         # optional, see robustness/robustness_spec.hpp
//   ensemble: {...}                           # optional: each drive stage as paired trials, see
//                                             # trials/ensemble_spec.hpp
//
// Errors are ConfigError `file:line: key: reason`.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/planning/options.hpp"
#include "experiments/run/robustness/robustness_spec.hpp"
#include "experiments/run/trials/ensemble_spec.hpp"
#include "experiments/run/study/study_spec.hpp"
#include "experiments/scenario/generated_motions.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab {

struct Registries;

// A planner as the experiment runs it: a registered planner with option overrides, under the
// name its rows carry in results.csv's `planner` column.
struct PlannerVariant {
  std::string name;
  std::string planner;   // the registered planner
  OptionValues options;  // overrides of its defaults, each checked at load
};

// A stabiliser as the experiment's drives run it: a registered stabiliser with option overrides
// (over the robot's robot.yaml options when it names the same stabiliser), under the name its rows
// carry in results.csv's `stabiliser` column.
struct StabiliserVariant {
  std::string name;
  std::string stabiliser;  // the registered stabiliser
  OptionValues options;    // overrides, each checked at load
};

// A stepping layer as the experiment's online drives run it, under the name its rows carry in
// results.csv's `stepping` column. Playback drives (the drive stage, playback trials) cannot move
// footsteps planned beforehand: their rows carry the name, the layer is inactive there.
struct SteppingVariant {
  std::string name;
  std::string stepping;  // the registered stepping layer
  OptionValues options;  // overrides, each checked at load
};

// One axis of the variation grid: a key and its values. Interval-setting axes (T, beta, ...)
// apply to every planner's points as overrides of the scenario's defaults; an option axis
// (`VARIANT.OPTION`) applies to one variant's points only, as option overrides.
struct VariationAxis {
  std::string key;
  std::string variant;  // empty: an interval-setting axis
  std::vector<IntervalOverrides> values;  // interval-setting axes
  std::vector<OptionValues> options;      // option axes
  std::vector<std::string> labels;        // e.g. "T=0.6", "smoothness=0.01"

  std::size_t size() const { return labels.size(); }
  bool applies_to(const std::string& variant_name) const { return variant.empty() || variant == variant_name; }
};

// A chosen case for one of the paper's figures; `sweep` holds the swept values (Fig. 10: T,
// Fig. 16: beta), empty otherwise.
struct FigureCase {
  std::string planner;
  std::string scenario;  // a scenario's `name` among the experiment's scenarios
  std::vector<double> sweep;
};

// A snapshot strip for the report: the robot every `every` seconds of a case, from the
// whole-body check's postures or from the simulated drive (playback).
struct StripCase {
  std::string planner;
  std::string scenario;
  std::string source = "whole-body";  // or "drive"
  double every = 0.2;                 // [s]
  std::string size = "480x360";       // of each panel, WxH [px]
};

// Figure keys in the paper's order: fig6 < fig7 < fig10 (by their number, not as strings), so the
// report's sections follow the paper.
struct PaperFigureOrder {
  bool operator()(const std::string& a, const std::string& b) const;
};

struct ExperimentSpec {
  std::filesystem::path file;
  std::string text;  // the file itself, for the report and the resume check
  std::string name;
  std::string description;
  std::vector<std::filesystem::path> plugins;  // loaded before the planners are looked up (load_experiment)
  std::vector<PlannerVariant> planners;
  std::vector<Scenario> scenarios;
  std::vector<std::filesystem::path> scenario_files;       // the scenarios read from files
  std::vector<GeneratedScenario> generated_scenarios;     // the generated ones, written into the run folder
  std::vector<MotionGenerator> motion_generators;         // their blocks (the robot's reach checked at load)
  std::vector<std::string> stages;
  // The stabilisers every point of a driving stage (drive, drive-online, tick) runs with, each its
  // own point, and the robustness trials (or those of them robustness.stabilisers names); `none`
  // alone by default.
  std::vector<StabiliserVariant> stabilisers;
  // The stepping layers, multiplying the points of the driving stages and the trials like the
  // stabilisers; `none` alone by default.
  std::vector<SteppingVariant> stepping;
  // The online drives' replan rates (DriveSettings::replan_every; empty: at the boundaries only),
  // multiplying the points of the driving stages like the stepping layers; boundary alone by default.
  std::vector<std::optional<double>> replan_every{std::nullopt};
  double dt = 0.005;
  std::filesystem::path robot;  // empty: the default robot
  int threads = 0;
  std::vector<VariationAxis> variations;
  std::map<std::string, FigureCase, PaperFigureOrder> figures;  // fig6, fig7, fig10, fig12, fig14, fig15, fig16
  // Registered planners named by figures or the study but not among `planners` (default options).
  std::vector<PlannerVariant> extra_planners;
  std::vector<StripCase> strips;  // report.strips
  std::optional<StudySpec> study;
  std::optional<RobustnessSpec> robustness;
  std::optional<EnsembleSpec> ensemble;  // the drive stages' trials
  // What was left out because this build lacks a backend (PEDILAB_WITH_<X>=OFF): the variants'
  // and the stages' names, and one line each for the variants, stages, variations, figures, strips
  // and robustness trials skipped.
  std::vector<std::string> unbuilt_variants;
  std::vector<std::string> unbuilt_stages;
  std::vector<std::string> skipped;

  const Scenario& scenario_named(const std::string& name) const;
  // A variant of `planners`, or else a registered planner with its defaults (figures and studies
  // may name either); nullptr if neither.
  const PlannerVariant* variant_named(const std::string& name) const;
  // A variant of `stabilisers`; nullptr if none is named so.
  const StabiliserVariant* stabiliser_named(const std::string& name) const;
  // A variant of `stepping`; nullptr if none is named so.
  const SteppingVariant* stepping_named(const std::string& name) const;
  // Whether a stage drives the robot (drive, drive-online, tick): only then do the points carry a
  // stabiliser (and are multiplied by the stabilisers).
  bool drives() const;
};

// The stages that drive the simulated robot.
bool is_driving_stage(const std::string& stage);

// Names this build knows but lacks, each with why (as StageRegistry::unavailable() lists them).
using UnbuiltNames = std::vector<std::pair<std::string, std::string>>;

// For the spec readers (study, robustness): a figure's or the study's planner is one of the
// experiment's variants, or a registered planner, then run with its defaults as an extra planner
// of the experiment; anything else fails at `at`.
void require_planner(const YamlReader& r, const YAML::Node& at, const std::string& path, const std::string& name,
                     const Registries& registries, ExperimentSpec& spec);

// `stage_names` are the stages the runner runs (validated here so that a typo fails early).
// `unbuilt_stages` are those it knows but lacks: a file naming one skips it, and whatever else is
// built on it (the whole-body check's figures, report.strips, robustness trials on the drive
// stage's simulation) is skipped too, each with a line in `skipped`, wherever the file names it.
// The file's `plugins:` are loaded into `registries` before its planners are read.
ExperimentSpec load_experiment(const std::filesystem::path& path, const Registries& registries,
                               const std::vector<std::string>& stage_names, const UnbuiltNames& unbuilt_stages = {});

}  // namespace pedilab
