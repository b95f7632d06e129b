#include "experiments/cli/run_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/config/yaml_reader.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/output/output_folder.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/default_robot.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/cross_check_agreement.hpp"
#include "experiments/run/default_stages.hpp"
#include "experiments/run/environment.hpp"
#include "experiments/run/executor.hpp"
#include "experiments/run/figures/figure_registry.hpp"
#include "experiments/run/journal.hpp"
#include "experiments/run/report_columns.hpp"
#include "experiments/run/robustness/robustness_report.hpp"
#include "experiments/run/robustness/robustness_run.hpp"
#include "experiments/run/study/study_analysis.hpp"
#include "experiments/run/study/study_objective.hpp"
#include "experiments/run/study/study_run.hpp"
#include "experiments/run/tick_report.hpp"
#include "experiments/run/version.hpp"
#include "reports/report/column_spec.hpp"
#include "reports/report/summary_figure.hpp"

namespace pedilab {

namespace {

// The line of the experiment file that mentions `word` (for messages about values the loader
// could not check yet); 0 if none does.
int line_mentioning(const std::string& text, const std::string& word) {
  std::stringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(word) != std::string::npos) return n;
  }
  return 0;
}

EvaluationContext make_context(const ExperimentSpec& spec, const StageSettings& settings,
                               const std::vector<ExperimentPoint>& points) {
  EvaluationContext context;
  context.spec = &spec;
  context.registries = &default_registries();
  context.planner_settings = settings.planner;
  for (const ExperimentPoint& p : points) context.add_planner(p);
  for (const auto* list : {&spec.planners, &spec.extra_planners}) {  // the figures' planners
    for (const PlannerVariant& v : *list) {
      ExperimentPoint p;
      p.planner = v.name;
      p.registered = v.planner;
      p.options = v.options;
      context.add_planner(p);
    }
  }
  for (const auto& stage : spec.stages) context.stages.push_back(default_stages().create(stage, settings));
  return context;
}

std::string encode_indices(const std::vector<ExperimentPoint>& points) {
  std::string out;
  for (const auto& p : points) out += std::to_string(p.index) + " ";
  return out;
}

std::vector<ExperimentPoint> decode_indices(const std::string& text, const std::vector<ExperimentPoint>& all) {
  std::vector<ExperimentPoint> out;
  std::stringstream in(text);
  for (int i; in >> i;) out.push_back(all[static_cast<std::size_t>(i)]);
  return out;
}

// --restart: the journals of a previous run in `out` go (journal.csv and the robustness tables').
void discard_journals(const std::filesystem::path& out) {
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    if (entry.is_regular_file() && entry.path().filename().string().ends_with("journal.csv")) {
      std::filesystem::remove(entry.path());
    }
  }
}

// columns.json beside results.csv: the versions, and each column's unit and meaning.
nlohmann::json columns_json(const std::vector<ColumnSpec>& specs) {
  nlohmann::json columns = nlohmann::json::array();
  for (const ColumnSpec& c : specs) columns.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
  return {{"file", "results.csv"},
          {"schema_version", kResultsSchemaVersion},
          {"pedilab_version", pedilab_version()},
          {"pedilab_commit", pedilab_commit()},
          {"columns", columns}};
}

int local_ranks() {
  const char* v = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  return v ? std::max(1, std::atoi(v)) : 1;
}

}  // namespace

// Exceptions escape to run_guarded (exit_status.hpp): refused input exits 2 (rank 0 alone says
// so), a failed run 1 (naming the rank under MPI).
int run_experiment_command(const RunOptions& o, const MpiSession& mpi, std::ostream& out, std::ostream& err) {
  const bool root = mpi.rank() == 0;
  check_output_folder(o.out);  // before any work
  ExperimentSpec spec =
      load_experiment(o.experiment, default_registries(), default_stages().names(), default_stages().unavailable());
  if (root) {
    for (const std::string& line : spec.skipped) err << "pedilab run: " << line << "\n";
  }
  for (const auto& [name, figure] : spec.figures) {
    if (!figure_makers().count(name)) {
      throw ConfigError(fmt::format("{}:{}: figures.{}: this build cannot draw it", o.experiment.string(),
                                    line_mentioning(spec.text, name + ":"), name));
    }
  }
  if (!spec.strips.empty() && root) check_strips_renderable();  // without GL, exit 1 before any work
  LoadedRobot robot;
  try {
    robot = load_robot(spec.robot.empty() ? default_robot_settings_path() : spec.robot, o.package_path);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("robot: {}", e.what()));
  }
  if (root) {
    for (const std::string& note : robot.notes) err << "pedilab run: note: " << note << "\n";
  }
  StageSettings settings;
  settings.dt = spec.dt;
  settings.robot = robot.model;
  settings.planner = robot.planner;
  std::vector<ExperimentPoint> points = expand_points(spec);
  EvaluationContext context;
  try {
    context = make_context(spec, settings, points);
  } catch (const std::invalid_argument& e) {  // a combination of options a planner refuses
    throw ConfigError(fmt::format("{}: planners: {}", o.experiment.string(), e.what()));
  }
  if (spec.drives() || spec.robustness) {  // ConfigError: exit 2
    context.add_stabilisers(robot.settings, settings.robot);
    context.add_stepping();
  }
  const std::vector<std::string> header = context.header();
  if (spec.study) {
    const auto missing = missing_study_columns(*spec.study, header);
    if (!missing.empty() && !spec.unbuilt_stages.empty()) {
      // Its columns would come from a stage this build lacks: the study goes as that stage went.
      if (root) {
        err << fmt::format("pedilab run: {}: study: skipped with the stages {}: no column '{}' without them\n",
                           o.experiment.string(), fmt::join(spec.unbuilt_stages, ", "), missing.front());
      }
      spec.study.reset();
      points = expand_points(spec);  // without the study's
    } else if (!missing.empty()) {
      if (root) {
        err << fmt::format("pedilab run: {}:{}: study: no result column '{}' with these stages (known: {})\n",
                           o.experiment.string(), line_mentioning(spec.text, missing.front()), missing.front(),
                           fmt::join(header, ", "));
      }
      return kExitBadInput;
    }
  }

  // Rank 0 owns the output folder and the journal; the others learn what is left to do.
  std::unique_ptr<Journal> journal;
  std::vector<ExperimentPoint> pending;
  std::optional<std::string> failure;
  // Every input the rows depend on: the experiment, its scenarios, the robot, its model and the
  // files the model reads (meshes, included MJCF), and the pedilab computing them. A rerun whose
  // inputs changed reuses no row (JournalMismatch).
  std::vector<JournalInput> inputs;
  inputs.push_back({"experiment", std::filesystem::absolute(spec.file).lexically_normal().string(),
                    fingerprint_of(spec.text)});
  for (const auto& file : spec.scenario_files) inputs.push_back(file_input("scenario", file));
  inputs.push_back(file_input("robot", robot.settings.file));
  if (!robot.settings.base.empty()) inputs.push_back(file_input("robot base", robot.settings.base));
  inputs.push_back(file_input("model", robot.settings.model));
  for (const auto& file : robot.model_files) inputs.push_back(file_input("model file", file));
  for (const auto& plugin : loaded_plugins()) inputs.push_back(file_input("plugin", plugin));
  // The stabilisers as made: their resolved options and the settings read off the robot.
  if (!context.stabilisers.empty()) {
    inputs.push_back({"stabilisers", "stabiliser settings", fingerprint_of(context.describe_stabilisers())});
  }
  // The stepping layers as made: their resolved options and the robot's settings they use.
  if (!context.stepping.empty()) {
    inputs.push_back({"stepping", "stepping settings", fingerprint_of(context.describe_stepping())});
  }
  inputs.push_back(program_input());
  if (root) {
    try {
      create_output_folder(o.out);
      if (o.restart) discard_journals(o.out);
      journal = std::make_unique<Journal>(o.out / "journal.csv", inputs, header);
      for (const auto& p : points) {
        if (!journal->done().count(p.key)) pending.push_back(p);
      }
    } catch (const std::exception& e) {  // the folder or its journal is refused
      failure = e.what();
    }
  }
  if (!mpi.all_ok(!failure)) {
    if (root) err << "pedilab run: " << *failure << '\n';
    return kExitBadInput;
  }
  pending = decode_indices(mpi.broadcast(encode_indices(pending)), points);
  const int threads = thread_count(o.threads >= 0 ? o.threads : spec.threads == 0 ? 0 : spec.threads);
  const int threads_per_rank = o.threads >= 0 || spec.threads > 0 ? threads : std::max(1, threads / local_ranks());
  if (root && pending.size() < points.size()) {
    err << fmt::format("pedilab run: resuming: {} of {} points already done\n", points.size() - pending.size(),
                       points.size());
  }
  std::unique_ptr<Progress> progress;
  if (root) progress = std::make_unique<Progress>("pedilab run", static_cast<long>(pending.size()));
  run_points(context, pending, threads_per_rank, mpi, journal.get(), progress.get());
  if (progress) progress->finish();
  std::optional<RobustnessTables> robustness;
  if (spec.robustness) {
    try {
      robustness = run_robustness(spec, context, settings.robot, o.out, threads_per_rank, mpi,
                                  spec.text + describe_inputs(inputs));
    } catch (const JournalMismatch&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("robustness: {}", e.what()));
    }
  }
  if (!root) return kExitOk;

  {
    std::optional<StudyRun> study;
    if (spec.study) {
      study = run_study(spec, context, *journal, threads_per_rank, points);
      err << fmt::format("pedilab run: study: {} candidates, {}\n", study->search_evaluations, study->search_status);
    }
    // results.csv: every point of this experiment, in point order.
    ResultsTable results;
    results.header = header;
    const std::vector<ColumnSpec> specs = context.column_specs();
    for (const ColumnSpec& c : specs) results.units.push_back(c.unit);
    std::map<int, const std::vector<std::string>*> ordered;
    for (const auto& p : points) ordered[p.index] = &journal->done().at(p.key);
    for (const auto& [index, cells] : ordered) results.rows.push_back(*cells);
    write_file_atomically(o.out / "results.csv", results.to_csv());
    write_file_atomically(o.out / "columns.json", columns_json(specs).dump(2) + "\n");

    ReportInput report;
    report.title = "pedilab experiment: " + spec.name;
    report.description = spec.description;
    // The comparison is over the experiment's grid; the study's points have their own section.
    report.results.header = results.header;
    for (std::size_t r = 0; r < results.rows.size(); ++r) {
      if (results.text(r, "variation").rfind("study", 0) != 0) report.results.rows.push_back(results.rows[r]);
    }
    report.summary = summary_figure(o.out, report.results);
    report.headline = headline_columns();
    report.comparison = comparison_columns();
    FigureContext figure_context{&spec, &context, settings.planner, settings.robot, o.out};
    report.agreement = cross_check_agreement(figure_context);
    for (const auto& [name, figure] : spec.figures) {
      FigureSection section = figure_makers().at(name)(figure, figure_context);
      report.figures.push_back({section.title, std::move(section.body)});
    }
    if (!spec.strips.empty()) {
      FigureSection section = make_strips(spec.strips, figure_context);
      report.figures.push_back({section.title, std::move(section.body)});
    }
    if (std::optional<FigureSection> ticks = tick_latency_section(report.results, o.out)) {
      report.sections.push_back({ticks->title, std::move(ticks->body)});
    }
    if (robustness) {
      FigureSection section = report_robustness(*spec.robustness, *robustness, o.out);
      report.sections.push_back({section.title, std::move(section.body)});
    }
    if (spec.study) {
      FigureSection section = analyse_study(*spec.study, *study, results, o.out);
      report.sections.push_back({section.title, std::move(section.body)});
    }
    report.environment = describe_environment(mpi.size(), threads_per_rank);
    report.experiment_file_name = o.experiment.filename().string();
    report.experiment_text = spec.text;
    const RenderedReport rendered = render_report(o.out, report);
    write_file_atomically(o.out / "report.md", rendered.markdown);
    write_file_atomically(o.out / "report.html", rendered.html);
    out << fmt::format("pedilab run: {} points of {} -> {}\n", results.rows.size(), spec.name,
                       (o.out / "report.html").string());
  }
  return kExitOk;
}

}  // namespace pedilab
