#include "experiments/run/study/study_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "experiments/output/output_folder.hpp"
#include "experiments/run/study/study_points.hpp"
#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
std::string shown(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("failed"); }

const Candidate& candidate_of(const StudyRun& run, const std::string& id) {
  return std::find_if(run.candidates.begin(), run.candidates.end(), [&](const auto& c) { return c.first == id; })->second;
}

// Each study search row's objective, by candidate id and scenario.
std::map<std::string, std::map<std::string, double>> objectives_by_scenario(const StudySpec& study,
                                                                          const ResultsTable& results) {
  std::map<std::string, std::map<std::string, double>> out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    StudyPhase phase{};
    std::string id;
    if (!parse_study_label(results.text(r, "variation"), phase, id) || phase != StudyPhase::Search) continue;
    out[id][results.text(r, "scenario")] = score_row(study, results.header, results.rows[r]).objective;
  }
  return out;
}

// The final candidates in report order: best, paper, then the Pareto members.
std::vector<std::pair<std::string, std::string>> finals(const StudyRun& run) {
  std::vector<std::pair<std::string, std::string>> out{{"best", run.best}, {"paper", "paper"}};
  for (std::size_t i = 0; i < run.front.size(); ++i) out.emplace_back(fmt::format("pareto-{}", i + 1), run.front[i]);
  return out;
}

void write_csvs(const StudySpec& study, const StudyRun& run, const ResultsTable& results,
                const std::filesystem::path& folder) {
  const auto names = study.dimension_names();
  const auto per_scenario = objectives_by_scenario(study, results);
  std::string csv = "candidate," + fmt::format("{}", fmt::join(names, ","));
  for (const std::string& s : study.train) csv += ",objective." + s;
  csv += fmt::format(",train_objective,{},{},on_front\n", study.pareto[0], study.pareto[1]);
  for (const auto& [id, candidate] : run.candidates) {
    const StudyScore& score = run.train.at(id);
    std::vector<std::string> cells{id};
    for (double v : candidate) cells.push_back(number(v));
    for (const std::string& s : study.train) cells.push_back(number(per_scenario.at(id).at(s)));
    cells.push_back(number(score.objective));
    cells.push_back(number(score.pareto[0]));
    cells.push_back(number(score.pareto[1]));
    cells.emplace_back(std::count(run.front.begin(), run.front.end(), id) ? "1" : "0");
    csv += fmt::format("{}\n", fmt::join(cells, ","));
  }
  write_file_atomically(folder / "study.csv", csv);

  std::string summary = "candidate,id," + fmt::format("{}", fmt::join(names, ",")) + ",train_objective,test_objective";
  for (const auto& [column, weight] : study.objective) summary += ",train." + column + ",test." + column;
  summary += "\n";
  for (const auto& [role, id] : finals(run)) {
    std::vector<std::string> cells{role, id};
    for (double v : candidate_of(run, id)) cells.push_back(number(v));
    const StudyScore& train = run.train.at(id);
    const auto test = run.test.find(id);
    cells.push_back(number(train.objective));
    cells.push_back(test == run.test.end() ? std::string() : number(test->second.objective));
    for (std::size_t t = 0; t < study.objective.size(); ++t) {
      cells.push_back(number(train.terms[t]));
      cells.push_back(test == run.test.end() ? std::string() : number(test->second.terms[t]));
    }
    summary += fmt::format("{}\n", fmt::join(cells, ","));
  }
  write_file_atomically(folder / "study_summary.csv", summary);
}

// Main effects: the training objective against each variable, the paper's value and the best
// candidate's marked; log axes where the variable is sampled log-uniformly.
void plot_main_effects(const StudySpec& study, const StudyRun& run, const ResultsTable& results,
                       const std::filesystem::path& folder) {
  const auto names = study.dimension_names();
  std::vector<bool> log_scale;
  for (const StudyVariable& v : study.variables) {
    for (std::size_t d = 0; d < v.dimensions(); ++d) log_scale.push_back(v.scale == VariableScale::Log);
  }
  const std::size_t n = names.size();
  const std::size_t cols = std::min<std::size_t>(n, 4), rows = (n + cols - 1) / cols;
  const Candidate paper = candidate_of(run, "paper");
  const Candidate best = candidate_of(run, run.best);
  std::string gp = gnuplot_preamble("main_effects.png", static_cast<int>(360 * cols + 80), static_cast<int>(300 * rows + 60));
  gp += "set logscale y\nset key off\nset datafile missing ''\n";
  std::vector<std::string> terms;
  for (const auto& [column, weight] : study.objective) terms.push_back(fmt::format("{} x {}", weight, results.label(column)));
  gp += fmt::format("set multiplot layout {},{} title 'training objective = {} against each weight (red: best, "
                    "black dashed line: the paper''s weight)'\n", rows, cols, fmt::join(terms, " + "));
  for (std::size_t i = 0; i < n; ++i) {
    gp += log_scale[i] ? "set logscale x\n" : "unset logscale x\n";
    gp += fmt::format("set xlabel '{} [1]'\nset ylabel 'objective [as its terms]'\nunset arrow\n", names[i]);
    if (std::isfinite(paper[i])) {
      gp += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb 'black' dt 2\n", paper[i]);
    }
    gp += fmt::format("plot '../../study.csv' using '{0}':'train_objective' with points pt 7 ps 0.5 lc rgb '#1f77b4', "
                      "'+' using ({1}):({2}) every ::0::0 with points pt 7 ps 1.6 lc rgb '#d62728'\n",
                      names[i], best[i], run.train.at(run.best).objective);
  }
  gp += "unset multiplot\n";
  run_gnuplot(folder, "main_effects", gp);
}

// The Pareto front: every candidate on the training scenarios, the front, and where the final
// candidates land on the test scenarios; the paper's weights and the best marked.
void plot_pareto(const StudySpec& study, const StudyRun& run, const ResultsTable& results,
                 const std::filesystem::path& folder) {
  std::string finals_csv = fmt::format("role,train_a,train_b,test_a,test_b\n");
  for (const auto& [role, id] : finals(run)) {
    const StudyScore& train = run.train.at(id);
    const auto test = run.test.find(id);
    finals_csv += fmt::format("{},{},{},{},{}\n", role, number(train.pareto[0]), number(train.pareto[1]),
                              test == run.test.end() ? "" : number(test->second.pareto[0]),
                              test == run.test.end() ? "" : number(test->second.pareto[1]));
  }
  std::ofstream(folder / "finals.csv") << finals_csv;
  std::string gp = gnuplot_preamble("pareto.png", 1100, 750);
  gp += fmt::format("set logscale xy\nset datafile missing ''\nset xlabel '{} (mean over scenarios)'\n"
                    "set ylabel '{} (mean over scenarios)'\nset title 'Pareto front: training candidates and the "
                    "final candidates on the test scenarios'\n", results.label(study.pareto[0]),
                    results.label(study.pareto[1]));
  gp += fmt::format(
      "plot '../../study.csv' using '{0}':'{1}' with points pt 7 ps 0.4 lc rgb '#bbbbbb' title 'candidates (train)', "
      "'../../study.csv' using (column('on_front') > 0 ? column('{0}') : 1/0):'{1}' with points pt 7 ps 0.8 "
      "lc rgb '#1f77b4' title 'Pareto front (train)', "
      "'finals.csv' using 'test_a':'test_b' with points pt 5 ps 1.0 lc rgb '#2ca02c' title 'final candidates (test)', "
      "'finals.csv' every ::1::1 using 'train_a':'train_b' with points pt 3 ps 2.5 lw 2 lc rgb 'black' title 'paper (train)', "
      "'finals.csv' every ::1::1 using 'test_a':'test_b' with points pt 8 ps 2.5 lw 2 lc rgb 'black' title 'paper (test)', "
      "'finals.csv' every ::0::0 using 'test_a':'test_b' with points pt 9 ps 2.5 lc rgb '#d62728' title 'best (test)'\n",
      study.pareto[0], study.pareto[1]);
  run_gnuplot(folder, "pareto", gp);
}

}  // namespace

FigureSection analyse_study(const StudySpec& study, const StudyRun& run, const ResultsTable& results,
                            const std::filesystem::path& report_folder) {
  const auto folder = report_folder / "figures" / "study";
  std::filesystem::create_directories(folder);
  write_csvs(study, run, results, report_folder);
  plot_main_effects(study, run, results, folder);
  plot_pareto(study, run, results, folder);

  FigureSection s;
  s.title = fmt::format("Tuning study ({} on {}, {})", study.planner, fmt::join(study.train, ", "), to_string(study.method));
  std::vector<std::string> terms;
  for (const auto& [column, weight] : study.objective) terms.push_back(fmt::format("{} x {}", weight, column));
  s.body.paragraph(fmt::format(
      "{} candidates searched ({}); objective (minimised, mean over the training scenarios, a failed scenario scores "
      "{}): {}. Variables: {}. Training scenarios: {}; held-out test scenarios{}: {}. Every candidate is in "
      "study.csv, the final ones in study_summary.csv.",
      run.search_evaluations, run.search_status, study.failure_penalty, fmt::join(terms, " + "),
      fmt::join(study.dimension_names(), ", "), fmt::join(study.train, ", "),
      study.test.empty() ? "" : " (never seen by the search)", study.test.empty() ? "none" : fmt::format("{}", fmt::join(study.test, ", "))));
  std::vector<std::string> header{"candidate", "variables", "train objective", "test objective"};
  for (const auto& [column, weight] : study.objective) {
    header.push_back(column + " (train)");
    header.push_back(column + " (test)");
  }
  std::vector<std::vector<std::string>> table;
  for (const auto& [role, id] : finals(run)) {
    if (role != "best" && role != "paper") continue;
    const StudyScore& train = run.train.at(id);
    const auto test = run.test.find(id);
    std::vector<std::string> row{role == "best" ? fmt::format("best ({})", id) : "paper",
                                 describe_candidate(study, candidate_of(run, id)), shown(train.objective),
                                 test == run.test.end() ? "-" : shown(test->second.objective)};
    for (std::size_t t = 0; t < study.objective.size(); ++t) {
      row.push_back(shown(train.terms[t]));
      row.push_back(test == run.test.end() ? "-" : shown(test->second.terms[t]));
    }
    table.push_back(row);
  }
  s.body.table(header, table);
  const double best_train = run.train.at(run.best).objective, paper_train = run.train.at("paper").objective;
  std::string verdict = fmt::format("On the training scenarios the best candidate's objective is {:.3g} against the "
                                    "paper's {:.3g} ({:.2f}x).", best_train, paper_train, paper_train / best_train);
  if (run.test.count(run.best)) {
    const double best_test = run.test.at(run.best).objective, paper_test = run.test.at("paper").objective;
    verdict += fmt::format(" On the held-out scenarios: {:.3g} against {:.3g} ({:.2f}x); the generalisation gap "
                           "(test minus train objective of the best) is {:+.3g}.",
                           best_test, paper_test, paper_test / best_test, best_test - best_train);
  }
  s.body.paragraph(verdict);
  s.body.paragraph(fmt::format("{} candidates are on the training Pareto front; {} of them were evaluated on the test "
                               "scenarios (study_summary.csv).", run.front.size(), run.front.size()));
  s.body.image("figures/study/pareto.png", "Pareto front: the training candidates and the final candidates on the test scenarios");
  s.body.image("figures/study/main_effects.png", "the training objective against each variable");
  return s;
}

}  // namespace pedilab
