#include "experiments/run/robustness/robustness_report.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "experiments/output/output_folder.hpp"
#include "experiments/run/robustness/fall_statistics.hpp"
#include "reports/gnuplot.hpp"

namespace pedilab {

namespace {

constexpr int kImpulseBins = 6;

struct Outcomes {
  std::vector<bool> failed;          // by trial index
  std::vector<double> impulse;
  int falls = 0, fell = 0, other = 0;
};

std::string case_of(const ResultsTable& t, std::size_t r) {
  return t.text(r, "scenario") + " (" + t.text(r, "mode") + ")";
}

}  // namespace

bool trial_failed(const ResultsTable& trials, std::size_t row) { return trials.text(row, "end") != "completed"; }

FigureSection report_robustness(const RobustnessSpec& spec, const RobustnessTables& tables,
                                const std::filesystem::path& folder) {
  const ResultsTable& t = tables.trials;
  write_file_atomically(folder / "robustness.csv", t.to_csv());
  // planner -> case -> outcomes, in the spec's order.
  std::map<std::string, std::map<std::string, Outcomes>> by;
  std::vector<std::string> case_order;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string c = case_of(t, r);
    if (std::find(case_order.begin(), case_order.end(), c) == case_order.end()) case_order.push_back(c);
    Outcomes& o = by[t.text(r, "planner")][c];
    const auto trial = static_cast<std::size_t>(*t.number(r, "trial"));
    if (o.failed.size() <= trial) o.failed.resize(trial + 1), o.impulse.resize(trial + 1);
    o.failed[trial] = trial_failed(t, r);
    o.impulse[trial] = *t.number(r, "impulse");
    o.falls += o.failed[trial];
    o.fell += t.text(r, "fell") == "1";
    o.other += o.failed[trial] && t.text(r, "fell") != "1";
  }

  std::string summary = "planner,scenario,mode,trials,falls,fall_rate,ci_low,ci_high,fell,other_failures\n";
  std::vector<std::vector<std::string>> table;
  for (const std::string& planner : spec.planners) {
    for (const std::string& c : case_order) {
      const Outcomes& o = by[planner][c];
      const int n = static_cast<int>(o.failed.size());
      const auto [lo, hi] = wilson_interval(o.falls, n);
      const std::string scenario = c.substr(0, c.find(" ("));
      const std::string mode = c.substr(c.find('(') + 1, c.size() - c.find('(') - 2);
      summary += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", planner, scenario, mode, n, o.falls,
                             static_cast<double>(o.falls) / n, lo, hi, o.fell, o.other);
      table.push_back({planner, c, std::to_string(n), std::to_string(o.falls),
                       fmt::format("{:.0f} % [{:.0f}, {:.0f}]", 100.0 * o.falls / n, 100.0 * lo, 100.0 * hi),
                       std::to_string(o.other)});
    }
  }
  write_file_atomically(folder / "robustness_summary.csv", summary);

  std::string paired = "scenario,mode,planner_a,planner_b,trials,a_only_fell,b_only_fell,mcnemar_p\n";
  for (const std::string& c : case_order) {
    for (std::size_t i = 0; i < spec.planners.size(); ++i) {
      for (std::size_t j = i + 1; j < spec.planners.size(); ++j) {
        const Outcomes& a = by[spec.planners[i]][c];
        const Outcomes& b = by[spec.planners[j]][c];
        const std::size_t n = std::min(a.failed.size(), b.failed.size());
        int a_only = 0, b_only = 0;
        for (std::size_t k = 0; k < n; ++k) {
          a_only += a.failed[k] && !b.failed[k];
          b_only += b.failed[k] && !a.failed[k];
        }
        const std::string scenario = c.substr(0, c.find(" ("));
        const std::string mode = c.substr(c.find('(') + 1, c.size() - c.find('(') - 2);
        paired += fmt::format("{},{},{},{},{},{},{},{}\n", scenario, mode, spec.planners[i], spec.planners[j], n,
                              a_only, b_only, mcnemar_exact_p(a_only, b_only));
      }
    }
  }
  write_file_atomically(folder / "paired.csv", paired);

  const auto figures = folder / "figures" / "robustness";
  std::filesystem::create_directories(figures);
  // Fall rate against the impulse: equal bins over the drawn range, per planner and case.
  const double lo_i = spec.push.impulse.first, hi_i = std::max(spec.push.impulse.second, lo_i + 1e-9);
  std::string gp = gnuplot_preamble("fall_rate.png", 1200, static_cast<int>(330 * case_order.size() + 80));
  gp += fmt::format("set multiplot layout {},1 title 'fall rate against the push impulse (bins; bars: Wilson 95 %% "
                    "intervals)'\nset yrange [-0.05:1.05]\nset xlabel 'push impulse [N s]'\nset ylabel 'fall rate'\n",
                    case_order.size());
  for (const std::string& c : case_order) {
    std::string plot = fmt::format("set title '{}'\nplot ", c);
    for (std::size_t p = 0; p < spec.planners.size(); ++p) {
      const std::string& planner = spec.planners[p];
      const Outcomes& o = by[planner][c];
      std::string data = "impulse,rate,low,high\n";
      for (int b = 0; b < kImpulseBins; ++b) {
        const double from = lo_i + (hi_i - lo_i) * b / kImpulseBins, to = lo_i + (hi_i - lo_i) * (b + 1) / kImpulseBins;
        int n = 0, k = 0;
        for (std::size_t i = 0; i < o.failed.size(); ++i) {
          if (o.impulse[i] >= from && (o.impulse[i] < to || b == kImpulseBins - 1)) ++n, k += o.failed[i];
        }
        if (n == 0) continue;
        const auto [low, high] = wilson_interval(k, n);
        data += fmt::format("{},{},{},{}\n", 0.5 * (from + to), static_cast<double>(k) / n, low, high);
      }
      const std::string file = fmt::format("fall_{}_{}.csv", p, &c - &case_order.front());
      std::ofstream(figures / file) << data;
      plot += fmt::format("{}'{}' using 'impulse':'rate':'low':'high' with yerrorlines lw 1.5 title '{}'",
                          p ? ", " : "", file, planner);
    }
    gp += plot + "\n";
  }
  gp += "unset multiplot\n";
  run_gnuplot(figures, "fall_rate", gp);

  FigureSection s;
  s.title = "Robustness: fall rates over randomised pushes and model errors";
  s.body.paragraph(fmt::format(
      "{} trials per planner, scenario and mode (seed {}); the same disturbances in trial i for every planner (paired "
      "trials). One push per trial on the trunk: impulse U[{}, {}] N s over {} s, direction U[{}, {}] deg, at "
      "U[{}, {}] of the scenario's duration. Model errors: link masses x U[1 -/+ {}], trunk COM offset up to {} mm, "
      "friction {}, servo gains x U[1 -/+ {}], reference latency U[{}, {}] ms, COM noise {} mm (online). COM "
      "measured by the {} estimator. A trial counts as a fall when the robot does not end it standing (a fall, or a "
      "plan or IK failure). robustness.csv has every trial, paired.csv the exact McNemar test of every pair of "
      "planners on the same trials.",
      spec.trials, spec.seed, spec.push.impulse.first, spec.push.impulse.second, spec.push.duration,
      spec.push.direction_deg.first, spec.push.direction_deg.second, spec.push.time_share.first,
      spec.push.time_share.second, spec.perturb.mass_scale, 1e3 * spec.perturb.trunk_com_offset,
      spec.perturb.friction ? fmt::format("U[{}, {}]", spec.perturb.friction->first, spec.perturb.friction->second)
                            : std::string("the robot's"),
      spec.perturb.servo_gain_scale, 1e3 * spec.perturb.latency.first, 1e3 * spec.perturb.latency.second,
      1e3 * spec.perturb.com_noise, spec.estimator));
  s.body.table({"planner", "scenario (mode)", "trials", "falls", "fall rate [95 % interval]", "plan/IK failures"}, table);
  s.body.image("figures/robustness/fall_rate.png", "fall rate against the push impulse");

  if (tables.capacity) {
    const ResultsTable& cap = *tables.capacity;
    write_file_atomically(folder / "capacity.csv", cap.to_csv());
    std::string polar = gnuplot_preamble("capacity.png", 1100, static_cast<int>(520 * ((case_order.size() + 1) / 2) + 60));
    polar += fmt::format("set multiplot layout {},2 title 'push capacity [N s] per direction (largest impulse "
                         "survived, nominal robot)'\nset polar\nset angles degrees\nset size square\nunset xtics\n"
                         "unset ytics\nset grid polar 45\nset border 0\n", (case_order.size() + 1) / 2);
    for (const std::string& c : case_order) {
      std::string plot = fmt::format("set title '{}'\nplot ", c);
      for (std::size_t p = 0; p < spec.planners.size(); ++p) {
        std::string data = "direction,impulse\n";
        std::string first;
        for (std::size_t r = 0; r < cap.rows.size(); ++r) {
          if (cap.text(r, "planner") != spec.planners[p] || case_of(cap, r) != c) continue;
          const auto impulse = cap.number(r, "impulse_max");
          if (!impulse) continue;
          const std::string line = fmt::format("{},{}\n", *cap.number(r, "direction_deg"), *impulse);
          if (first.empty()) first = line;
          data += line;
        }
        data += first;  // close the curve
        const std::string file = fmt::format("capacity_{}_{}.csv", p, &c - &case_order.front());
        std::ofstream(figures / file) << data;
        plot += fmt::format("{}'{}' using 'direction':'impulse' with linespoints lw 1.5 title '{}'", p ? ", " : "", file,
                            spec.planners[p]);
      }
      polar += plot + "\n";
    }
    polar += "unset multiplot\n";
    run_gnuplot(figures, "capacity", polar);
    s.body.paragraph(fmt::format("Push capacity: the largest impulse (over {} s, at {} of the duration) the nominal "
                                 "robot survives, by bisection to {} N s, in {} directions (capacity.csv).",
                                 spec.push.duration, spec.capacity->time_share, spec.capacity->tolerance,
                                 spec.capacity->directions));
    s.body.image("figures/robustness/capacity.png", "push capacity per direction");
  }
  return s;
}

}  // namespace pedilab
