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

#include "core/config/robot_problems.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/stepping/step_limits.hpp"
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
#include "experiments/run/robustness/describe_robustness.hpp"
#include "experiments/run/robustness/robustness_run.hpp"
#include "experiments/run/study/describe_study.hpp"
#include "experiments/run/study/study_objective.hpp"
#include "experiments/run/study/study_run.hpp"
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

// Phase 1, load: everything read and checked before any work (the spec, the robot, the planners,
// stages, stabilisers and stepping layers, the points). Filled in place: the context points at
// the spec.
struct LoadedExperiment {
  ExperimentSpec spec;
  LoadedRobot robot;
  StageSettings settings;
  std::vector<ExperimentPoint> points;
  EvaluationContext context;
  std::vector<std::string> header;
};

void load_spec_and_robot(const RunOptions& o, bool root, std::ostream& err, LoadedExperiment& x) {
  x.spec = load_experiment(o.experiment, default_registries(), default_stages().names(), default_stages().unavailable());
  if (root) {
    for (const std::string& line : x.spec.skipped) err << "pedilab run: " << line << "\n";
  }
  if (!x.spec.strips.empty() && root) check_strips_renderable();  // without GL, exit 1 before any work
  try {
    x.robot = load_robot(x.spec.robot.empty() ? default_robot_settings_path() : x.spec.robot, o.package_path);
  } catch (const ConfigError& e) {  // a refused robot keeps its line per problem
    rethrow_prefixed(e, "robot: ");
  }
  if (root) {
    for (const std::string& note : x.robot.notes) err << "pedilab run: note: " << note << "\n";
  }
}

// The study's objective and Pareto columns against the header: a study whose columns only an
// unbuilt stage gives goes as that stage went; one naming a column no stage has is refused.
int check_study_columns(const RunOptions& o, bool root, std::ostream& err, LoadedExperiment& x) {
  if (!x.spec.study) return kExitOk;
  const auto missing = missing_study_columns(*x.spec.study, x.header);
  if (missing.empty()) return kExitOk;
  if (!x.spec.unbuilt_stages.empty()) {
    if (root) {
      err << fmt::format("pedilab run: {}: study: skipped with the stages {}: no column '{}' without them\n",
                         o.experiment.string(), fmt::join(x.spec.unbuilt_stages, ", "), missing.front());
    }
    x.spec.study.reset();
    x.points = expand_points(x.spec);  // without the study's
    return kExitOk;
  }
  if (root) {
    err << fmt::format("pedilab run: {}:{}: study: no result column '{}' with these stages (known: {})\n",
                       o.experiment.string(), line_mentioning(x.spec.text, missing.front()), missing.front(),
                       fmt::join(x.header, ", "));
  }
  return kExitBadInput;
}

// The generated motions' longest step against the robot's step reach (legs straight at the block's
// COM height): a ConfigError naming the block; unchecked without a leg reach (no robot model).
void check_generated_reach(const RunOptions& o, const LoadedExperiment& x) {
  if (x.robot.planner.leg_reach <= 0.0) return;
  for (const MotionGenerator& g : x.spec.motion_generators) {
    const double longest = longest_generated_step(g), reach = step_reach(x.robot.planner.leg_reach, g.com_height);
    if (longest > reach) {
      throw ConfigError(fmt::format("{}:{}: {}: a step of up to {:.3f} m from the stance foot (step_length, step_width, "
                                    "side_kick) is beyond the robot's step reach {:.3f} m (legs straight at com_height {} m)",
                                    o.experiment.string(), g.line, g.key, longest, reach, g.com_height));
    }
  }
}

// The generated motions as files in the run folder (rank 0, after the folder is made).
void write_generated_scenarios(const RunOptions& o, const ExperimentSpec& spec) {
  if (spec.generated_scenarios.empty()) return;
  std::filesystem::create_directories(o.out / "scenarios");
  for (const GeneratedScenario& s : spec.generated_scenarios) {
    write_file_atomically(o.out / "scenarios" / (s.name + ".yaml"), s.text);
  }
}

int load_phase(const RunOptions& o, bool root, std::ostream& err, LoadedExperiment& x) {
  load_spec_and_robot(o, root, err, x);
  check_generated_reach(o, x);
  x.settings.dt = x.spec.dt;
  x.settings.robot = x.robot.model;
  x.settings.planner = x.robot.planner;
  x.settings.ensemble = x.spec.ensemble;
  x.points = expand_points(x.spec);
  try {
    x.context = make_context(x.spec, x.settings, x.points);
  } catch (const std::invalid_argument& e) {  // a combination of options a planner refuses
    throw ConfigError(fmt::format("{}: planners: {}", o.experiment.string(), e.what()));
  }
  if (x.spec.drives() || x.spec.robustness) {  // ConfigError: exit 2
    x.context.add_stabilisers(x.robot.settings, x.settings.robot);
    x.context.add_stepping();
  }
  x.header = x.context.header();
  return check_study_columns(o, root, err, x);
}

// Phase 2, journal: every input the rows depend on (the experiment, its scenarios, the robot, its
// model and the files the model reads, the plugins, the stabilisers and stepping layers as made,
// and the pedilab computing them), so that a rerun whose inputs changed reuses no row
// (JournalMismatch); rank 0 owns the output folder and the journal, the others learn what is left.
std::vector<JournalInput> journal_inputs(const LoadedExperiment& x) {
  std::vector<JournalInput> inputs;
  inputs.push_back({"experiment", std::filesystem::absolute(x.spec.file).lexically_normal().string(),
                    fingerprint_of(x.spec.text)});
  for (const auto& file : x.spec.scenario_files) inputs.push_back(file_input("scenario", file));
  for (const GeneratedScenario& s : x.spec.generated_scenarios) {
    inputs.push_back({"scenario", "generated " + s.name, fingerprint_of(s.text)});
  }
  inputs.push_back(file_input("robot", x.robot.settings.file));
  if (!x.robot.settings.base.empty()) inputs.push_back(file_input("robot base", x.robot.settings.base));
  inputs.push_back(file_input("model", x.robot.settings.model));
  for (const auto& file : x.robot.model_files) inputs.push_back(file_input("model file", file));
  for (const auto& plugin : loaded_plugins()) inputs.push_back(file_input("plugin", plugin));
  if (!x.context.stabilisers.empty()) {  // their resolved options and the settings read off the robot
    inputs.push_back({"stabilisers", "stabiliser settings", fingerprint_of(x.context.describe_stabilisers())});
  }
  if (!x.context.stepping.empty()) {  // their resolved options and the robot's settings they use
    inputs.push_back({"stepping", "stepping settings", fingerprint_of(x.context.describe_stepping())});
  }
  inputs.push_back(program_input());
  return inputs;
}

struct OpenJournal {
  std::vector<JournalInput> inputs;
  std::unique_ptr<Journal> journal;  // rank 0's
  std::vector<ExperimentPoint> pending;
};

int journal_phase(const RunOptions& o, const MpiSession& mpi, std::ostream& err, const LoadedExperiment& x,
                  OpenJournal& j) {
  const bool root = mpi.rank() == 0;
  j.inputs = journal_inputs(x);
  std::optional<std::string> failure;
  if (root) {
    try {
      create_output_folder(o.out);
      if (o.restart) discard_journals(o.out);
      write_generated_scenarios(o, x.spec);
      j.journal = std::make_unique<Journal>(o.out / "journal.csv", j.inputs, x.header);
      for (const auto& p : x.points) {
        if (!j.journal->done().count(p.key)) j.pending.push_back(p);
      }
    } catch (const std::exception& e) {  // the folder or its journal is refused
      failure = e.what();
    }
  }
  if (!mpi.all_ok(!failure)) {
    if (root) err << "pedilab run: " << *failure << '\n';
    return kExitBadInput;
  }
  j.pending = decode_indices(mpi.broadcast(encode_indices(j.pending)), x.points);
  if (root && j.pending.size() < x.points.size()) {
    err << fmt::format("pedilab run: resuming: {} of {} points already done\n", x.points.size() - j.pending.size(),
                       x.points.size());
  }
  return kExitOk;
}

// Phase 3, execute: the pending points on every thread of every rank, then the robustness trials.
std::optional<RobustnessTables> execute_phase(const RunOptions& o, const MpiSession& mpi, const LoadedExperiment& x,
                                              const OpenJournal& j, int threads_per_rank) {
  std::unique_ptr<Progress> progress;
  if (mpi.rank() == 0) progress = std::make_unique<Progress>("pedilab run", static_cast<long>(j.pending.size()));
  run_points(x.context, j.pending, threads_per_rank, mpi, j.journal.get(), progress.get());
  if (progress) progress->finish();
  if (!x.spec.robustness) return std::nullopt;
  try {
    return run_robustness(x.spec, x.context, x.settings.robot, o.out, threads_per_rank, mpi,
                          x.spec.text + describe_inputs(j.inputs));
  } catch (const JournalMismatch&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("robustness: {}", e.what()));
  }
}

// Phase 4, report (rank 0): results.csv (every point, in point order) and columns.json.
ResultsTable write_results(const RunOptions& o, const LoadedExperiment& x, const Journal& journal) {
  ResultsTable results;
  results.header = x.header;
  const std::vector<ColumnSpec> specs = x.context.column_specs();
  for (const ColumnSpec& c : specs) results.units.push_back(c.unit);
  std::map<int, const std::vector<std::string>*> ordered;
  for (const auto& p : x.points) ordered[p.index] = &journal.done().at(p.key);
  for (const auto& [index, cells] : ordered) results.rows.push_back(*cells);
  write_file_atomically(o.out / "results.csv", results.to_csv());
  write_file_atomically(o.out / "columns.json", columns_json(specs).dump(2) + "\n");
  return results;
}

// The report: the comparison over the experiment's grid (the study's points have their own
// section), the figures, strips, and what the robustness trials and the study found for their
// sections (the sections are the report writer's: reports/report/report_sections.hpp).
void write_report(const RunOptions& o, const MpiSession& mpi, const LoadedExperiment& x, const ResultsTable& results,
                  const std::optional<RobustnessTables>& robustness, const std::optional<StudyRun>& study,
                  int threads_per_rank, std::ostream& out) {
  ReportInput report;
  report.title = "pedilab experiment: " + x.spec.name;
  report.description = x.spec.description;
  report.results.header = results.header;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    if (results.text(r, "variation").rfind("study", 0) != 0) report.results.rows.push_back(results.rows[r]);
  }
  report.summary = summary_figure(o.out, report.results);
  report.headline = headline_columns();
  report.comparison = comparison_columns();
  FigureContext figure_context{&x.spec, &x.context, x.settings.planner, x.settings.robot, o.out};
  report.agreement = cross_check_agreement(figure_context);
  for (const auto& [name, figure] : x.spec.figures) {
    report.figures.push_back(figure_entry(name)->make(figure, figure_context));  // the reader checked it is built
  }
  if (!x.spec.strips.empty()) {
    report.figures.push_back(make_strips(x.spec.strips, figure_context));
  }
  if (robustness) {
    report.robustness = RobustnessResults{robustness_design(*x.spec.robustness), *robustness};
  }
  if (study) {
    report.study = study_outcome(*x.spec.study, *study, results);
  }
  report.environment = describe_environment(mpi.size(), threads_per_rank);
  report.experiment_file_name = o.experiment.filename().string();
  report.experiment_text = x.spec.text;
  const RenderedReport rendered = render_report(o.out, report);
  write_file_atomically(o.out / "report.md", rendered.markdown);
  write_file_atomically(o.out / "report.html", rendered.html);
  out << fmt::format("pedilab run: {} points of {} -> {}\n", results.rows.size(), x.spec.name,
                     (o.out / "report.html").string());
}

}  // namespace

// Exceptions escape to run_guarded (exit_status.hpp): refused input exits 2 (rank 0 alone says
// so), a failed run 1 (naming the rank under MPI).
int run_experiment_command(const RunOptions& o, const MpiSession& mpi, std::ostream& out, std::ostream& err) {
  const bool root = mpi.rank() == 0;
  check_output_folder(o.out);  // before any work
  LoadedExperiment x;
  if (const int status = load_phase(o, root, err, x); status != kExitOk) return status;
  OpenJournal journal;
  if (const int status = journal_phase(o, mpi, err, x, journal); status != kExitOk) return status;
  const int threads = thread_count(o.threads >= 0 ? o.threads : x.spec.threads == 0 ? 0 : x.spec.threads);
  const int threads_per_rank = o.threads >= 0 || x.spec.threads > 0 ? threads : std::max(1, threads / local_ranks());
  const std::optional<RobustnessTables> robustness = execute_phase(o, mpi, x, journal, threads_per_rank);
  if (!root) return kExitOk;
  std::optional<StudyRun> study;
  if (x.spec.study) {
    study = run_study(x.spec, x.context, *journal.journal, threads_per_rank, x.points);
    err << fmt::format("pedilab run: study: {} candidates, {}\n", study->search_evaluations, study->search_status);
  }
  const ResultsTable results = write_results(o, x, *journal.journal);
  write_report(o, mpi, x, results, robustness, study, threads_per_rank, out);
  return kExitOk;
}

}  // namespace pedilab
