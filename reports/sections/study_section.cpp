// The study's section (reports/study/study_outcome.hpp); none without a study.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/csv/atomic_file.hpp"
#include "reports/gnuplot.hpp"
#include "reports/report/report_sections.hpp"
#include "reports/study/cross_validation_report.hpp"
#include "reports/study/study_outcome.hpp"

namespace pedilab {

namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
std::string shown(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("failed"); }

const StudyCandidateOutcome& candidate_of(const StudyOutcome& study, const std::string& id) {
  const auto c = std::find_if(study.candidates.begin(), study.candidates.end(),
                              [&](const StudyCandidateOutcome& k) { return k.id == id; });
  if (c == study.candidates.end()) throw std::logic_error("study: no candidate '" + id + "'");
  return *c;
}

// The final candidates in report order: best, paper, then the Pareto members.
std::vector<std::pair<std::string, std::string>> finals(const StudyOutcome& study) {
  std::vector<std::pair<std::string, std::string>> out{{"best", study.best}, {"paper", "paper"}};
  for (std::size_t i = 0; i < study.front.size(); ++i) out.emplace_back(fmt::format("pareto-{}", i + 1), study.front[i]);
  return out;
}

void write_csvs(const StudyOutcome& study, const std::filesystem::path& folder) {
  std::string csv = "candidate," + fmt::format("{}", fmt::join(study.dimensions, ","));
  for (const std::string& s : study.train) csv += ",objective." + s;
  csv += fmt::format(",train_objective,{},{},on_front\n", study.pareto[0], study.pareto[1]);
  for (const StudyCandidateOutcome& c : study.candidates) {
    std::vector<std::string> cells{c.id};
    for (double v : c.values) cells.push_back(number(v));
    for (double v : c.train_by_scenario) cells.push_back(number(v));
    cells.push_back(number(c.train.objective));
    cells.push_back(number(c.train.pareto[0]));
    cells.push_back(number(c.train.pareto[1]));
    cells.emplace_back(std::count(study.front.begin(), study.front.end(), c.id) ? "1" : "0");
    csv += fmt::format("{}\n", fmt::join(cells, ","));
  }
  write_file_atomically(folder / "study.csv", csv);

  std::string summary =
      "candidate,id," + fmt::format("{}", fmt::join(study.dimensions, ",")) + ",train_objective,test_objective";
  for (const auto& [column, weight] : study.objective) summary += ",train." + column + ",test." + column;
  summary += "\n";
  for (const auto& [role, id] : finals(study)) {
    const StudyCandidateOutcome& c = candidate_of(study, id);
    std::vector<std::string> cells{role, id};
    for (double v : c.values) cells.push_back(number(v));
    cells.push_back(number(c.train.objective));
    cells.push_back(c.test ? number(c.test->objective) : std::string());
    for (std::size_t t = 0; t < study.objective.size(); ++t) {
      cells.push_back(number(c.train.terms[t]));
      cells.push_back(c.test ? number(c.test->terms[t]) : std::string());
    }
    summary += fmt::format("{}\n", fmt::join(cells, ","));
  }
  write_file_atomically(folder / "study_summary.csv", summary);
}

// Main effects: the training objective against each variable, the paper's value and the best
// candidate's marked; log axes where the variable is sampled log-uniformly.
void plot_main_effects(const StudyOutcome& study, const std::filesystem::path& folder) {
  const std::size_t n = study.dimensions.size();
  const std::size_t cols = std::min<std::size_t>(n, 4), rows = (n + cols - 1) / cols;
  const StudyCandidateOutcome& paper = candidate_of(study, "paper");
  const StudyCandidateOutcome& best = candidate_of(study, study.best);
  std::string gp = gnuplot_preamble("main_effects.png", static_cast<int>(360 * cols + 80), static_cast<int>(300 * rows + 60));
  gp += "set logscale y\nset key off\nset datafile missing ''\n";
  std::vector<std::string> terms;
  for (std::size_t t = 0; t < study.objective.size(); ++t) {
    terms.push_back(fmt::format("{} x {}", study.objective[t].second, study.objective_labels[t]));
  }
  gp += fmt::format("set multiplot layout {},{} title 'training objective = {} against each weight (red: best, "
                    "black dashed line: the paper''s weight)'\n", rows, cols, fmt::join(terms, " + "));
  for (std::size_t i = 0; i < n; ++i) {
    gp += study.log_scale[i] ? "set logscale x\n" : "unset logscale x\n";
    gp += fmt::format("set xlabel '{} [1]'\nset ylabel 'objective [as its terms]'\nunset arrow\n", study.dimensions[i]);
    if (std::isfinite(paper.values[i])) {
      gp += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb 'black' dt 2\n", paper.values[i]);
    }
    gp += fmt::format("plot '../../study.csv' using '{0}':'train_objective' with points pt 7 ps 0.5 lc rgb '#1f77b4', "
                      "'+' using ({1}):({2}) every ::0::0 with points pt 7 ps 1.6 lc rgb '#d62728'\n",
                      study.dimensions[i], best.values[i], best.train.objective);
  }
  gp += "unset multiplot\n";
  run_gnuplot(folder, "main_effects", gp);
}

// The Pareto front: every candidate on the training scenarios, the front, and where the final
// candidates land on the test scenarios; the paper's weights and the best marked.
void plot_pareto(const StudyOutcome& study, const std::filesystem::path& folder) {
  std::string finals_csv = fmt::format("role,train_a,train_b,test_a,test_b\n");
  for (const auto& [role, id] : finals(study)) {
    const StudyCandidateOutcome& c = candidate_of(study, id);
    finals_csv += fmt::format("{},{},{},{},{}\n", role, number(c.train.pareto[0]), number(c.train.pareto[1]),
                              c.test ? number(c.test->pareto[0]) : "", c.test ? number(c.test->pareto[1]) : "");
  }
  std::ofstream(folder / "finals.csv") << finals_csv;
  std::string gp = gnuplot_preamble("pareto.png", 1100, 750);
  gp += fmt::format("set logscale xy\nset datafile missing ''\nset xlabel '{} (mean over scenarios)'\n"
                    "set ylabel '{} (mean over scenarios)'\nset title 'Pareto front: training candidates and the "
                    "final candidates on the test scenarios'\n", study.pareto_labels[0], study.pareto_labels[1]);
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

// Best and paper on train and test, objective and each term.
std::vector<std::vector<std::string>> final_rows(const StudyOutcome& study) {
  std::vector<std::vector<std::string>> table;
  for (const auto& [role, id] : finals(study)) {
    if (role != "best" && role != "paper") continue;
    const StudyCandidateOutcome& c = candidate_of(study, id);
    std::vector<std::string> row{role == "best" ? fmt::format("best ({})", id) : std::string("paper"), c.description,
                                 shown(c.train.objective), c.test ? shown(c.test->objective) : "-"};
    for (std::size_t t = 0; t < study.objective.size(); ++t) {
      row.push_back(shown(c.train.terms[t]));
      row.push_back(c.test ? shown(c.test->terms[t]) : "-");
    }
    table.push_back(row);
  }
  return table;
}

std::string verdict(const StudyOutcome& study) {
  const StudyCandidateOutcome& best = candidate_of(study, study.best);
  const StudyCandidateOutcome& paper = candidate_of(study, "paper");
  const double best_train = best.train.objective, paper_train = paper.train.objective;
  std::string out = fmt::format("On the training scenarios the best candidate's objective is {:.3g} against the "
                                "paper's {:.3g} ({:.2f}x).", best_train, paper_train, paper_train / best_train);
  if (best.test && paper.test) {
    const double best_test = best.test->objective, paper_test = paper.test->objective;
    out += fmt::format(" On the held-out scenarios: {:.3g} against {:.3g} ({:.2f}x); the generalisation gap "
                       "(test minus train objective of the best) is {:+.3g}.",
                       best_test, paper_test, paper_test / best_test, best_test - best_train);
  }
  return out;
}

std::optional<ReportSection> tuning_study(const SectionInput& in) {
  if (!in.study) return std::nullopt;
  const StudyOutcome& study = *in.study;
  const auto folder = in.folder / "figures" / "study";
  std::filesystem::create_directories(folder);
  write_csvs(study, in.folder);
  plot_main_effects(study, folder);
  plot_pareto(study, folder);

  ReportSection s;
  s.title = fmt::format("Tuning study ({} on {}, {})", study.planner, fmt::join(study.train, ", "), study.method);
  std::vector<std::string> terms;
  for (const auto& [column, weight] : study.objective) terms.push_back(fmt::format("{} x {}", weight, column));
  s.body.paragraph(fmt::format(
      "{} candidates searched ({}); objective (minimised, mean over the training scenarios, a failed scenario scores "
      "{}): {}. Variables: {}. Training scenarios: {}; held-out test scenarios{}: {}. Every candidate is in "
      "study.csv, the final ones in study_summary.csv.",
      study.search_evaluations, study.search_status, study.failure_penalty, fmt::join(terms, " + "),
      fmt::join(study.dimensions, ", "), fmt::join(study.train, ", "),
      study.test.empty() ? "" : " (never seen by the search)",
      study.test.empty() ? (study.folds.empty() ? "none" : "each training scenario once, cross-validated below")
                         : fmt::format("{}", fmt::join(study.test, ", "))));
  std::vector<std::string> header{"candidate", "variables", "train objective", "test objective"};
  for (const auto& [column, weight] : study.objective) {
    header.push_back(column + " (train)");
    header.push_back(column + " (test)");
  }
  s.body.table(header, final_rows(study));
  s.body.paragraph(verdict(study));
  add_cross_validation(study, in.folder, s.body);
  s.body.paragraph(fmt::format("{} candidates are on the training Pareto front; {} of them were evaluated on the test "
                               "scenarios (study_summary.csv).", study.front.size(), study.front.size()));
  s.body.image("figures/study/pareto.png", "Pareto front: the training candidates and the final candidates on the test scenarios");
  s.body.image("figures/study/main_effects.png", "the training objective against each variable");
  return s;
}

}  // namespace

ReportSectionEntry study_section() { return {"study", 40, tuning_study}; }

}  // namespace pedilab
