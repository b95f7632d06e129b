#include "experiments/run/study/study_analysis.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "experiments/output/output_folder.hpp"
#include "experiments/run/study/study_objective.hpp"
#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

struct StudyRow {
  std::size_t row;
  std::array<double, 4> q;
  std::optional<double> objective;
  std::optional<double> a, b;  // the Pareto columns
  bool front = false;
};

}  // namespace

FigureSection analyse_study(const StudySpec& study, const ResultsTable& results,
                            const std::filesystem::path& report_folder) {
  const char axis = study.axis == 0 ? 'x' : 'y';
  std::vector<StudyRow> rows;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    if (results.text(r, "variation").rfind("study", 0) != 0) continue;
    StudyRow s{r, {}, study_objective(study, results.header, results.rows[r]),
               results.number(r, study.pareto[0]), results.number(r, study.pareto[1])};
    for (int i = 0; i < 4; ++i) s.q[static_cast<std::size_t>(i)] = *results.number(r, fmt::format("q{}{}", axis, i + 1));
    rows.push_back(s);
  }
  // Non-dominated points (both Pareto columns minimised).
  for (auto& s : rows) {
    if (!s.a || !s.b) continue;
    s.front = std::none_of(rows.begin(), rows.end(), [&](const StudyRow& o) {
      return o.a && o.b && *o.a <= *s.a && *o.b <= *s.b && (*o.a < *s.a || *o.b < *s.b);
    });
  }
  const auto folder = report_folder / "figures" / "study";
  std::filesystem::create_directories(folder);
  std::string csv = fmt::format("point,q1,q2,q3,q4,objective,{},{},on_front\n", study.pareto[0], study.pareto[1]);
  std::string front_csv = fmt::format("q1,q2,q3,q4,{},{}\n", study.pareto[0], study.pareto[1]);
  std::vector<const StudyRow*> front;
  for (const auto& s : rows) {
    auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{}", *v) : std::string(); };
    csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", results.text(s.row, "point"), s.q[0], s.q[1], s.q[2], s.q[3],
                       opt(s.objective), opt(s.a), opt(s.b), s.front ? 1 : 0);
    if (s.front) front.push_back(&s);
  }
  std::sort(front.begin(), front.end(), [](const StudyRow* x, const StudyRow* y) { return *x->a < *y->a; });
  for (const StudyRow* s : front) {
    front_csv += fmt::format("{},{},{},{},{},{}\n", s->q[0], s->q[1], s->q[2], s->q[3], *s->a, *s->b);
  }
  write_file_atomically(report_folder / "study.csv", csv);
  std::ofstream(folder / "study.csv") << csv;
  std::ofstream(folder / "front.csv") << front_csv;

  // Pairwise heat maps: each pair of weights, the points coloured by the objective.
  std::string heat = gnuplot_preamble("heatmaps.png", 1500, 950);
  heat += "set key autotitle columnhead\nset logscale xy\nset logscale cb\nset palette rgb 33,13,10\n"
          "set datafile missing ''\nunset key\n";
  heat += fmt::format("set multiplot layout 2,3 title 'objective over the weights of the {} axis'\n", axis);
  for (int i = 1; i <= 4; ++i) {
    for (int j = i + 1; j <= 4; ++j) {
      heat += fmt::format("set xlabel 'q{0}'\nset ylabel 'q{1}'\nplot 'study.csv' using 'q{0}':'q{1}':'objective' "
                          "with points pt 7 ps 0.7 lc palette\n", i, j);
    }
  }
  heat += "unset multiplot\n";
  run_gnuplot(folder, "heatmaps", heat);
  std::string pareto = gnuplot_preamble("pareto.png", 1000, 750);
  pareto += fmt::format(
      "set key autotitle columnhead\nset xlabel '{0}'\nset ylabel '{1}'\nset title 'Pareto front: ZMP "
      "feasibility against COM goal accuracy'\nplot 'study.csv' using '{0}':'{1}' with points pt 7 ps 0.5 lc rgb "
      "'#999999' title 'all points', 'front.csv' using '{0}':'{1}' with linespoints pt 7 lc rgb '#d62728' title "
      "'Pareto front'\n",
      study.pareto[0], study.pareto[1]);
  run_gnuplot(folder, "pareto", pareto);

  FigureSection s;
  s.title = fmt::format("Weight-tuning study ({} on {}, {} axis, {})", study.planner, study.scenario, axis,
                        to_string(study.method));
  std::vector<std::string> terms;
  for (const auto& [column, weight] : study.objective) terms.push_back(fmt::format("{} x {}", weight, column));
  s.body.paragraph(fmt::format("{} points. Objective (minimised): {}. The table is study.csv.", rows.size(),
                               fmt::join(terms, " + ")));
  const StudyRow* best = nullptr;
  const StudyRow* paper = nullptr;
  for (const auto& r : rows) {
    if (r.objective && (!best || *r.objective < *best->objective)) best = &r;
    if (r.q == std::array<double, 4>{10.0, 0.1, 1.0, 20.0}) paper = &r;
  }
  std::vector<std::vector<std::string>> table;
  auto describe = [&](const char* name, const StudyRow* r) {
    if (!r) return;
    auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{:.4g}", *v) : std::string("failed"); };
    table.push_back({name, fmt::format("({:.3g}, {:.3g}, {:.3g}, {:.3g})", r->q[0], r->q[1], r->q[2], r->q[3]),
                     opt(r->objective), opt(r->a), opt(r->b)});
  };
  describe("best found", best);
  describe("paper (10, 0.1, 1, 20)", paper);
  s.body.table({"weights", "q1..q4", "objective", study.pareto[0], study.pareto[1]}, table);
  s.body.paragraph(fmt::format("{} points are on the Pareto front (front.csv).", front.size()));
  s.body.image("figures/study/heatmaps.png", "the objective over each pair of weights");
  s.body.image("figures/study/pareto.png", "Pareto front of ZMP feasibility against COM goal accuracy");
  return s;
}

}  // namespace pedilab
