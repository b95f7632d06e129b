#include "reports/study/cross_validation_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/csv/atomic_file.hpp"
#include "reports/study/held_out_comparison.hpp"

namespace pedilab {

namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }
std::string shown(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); }
std::string with_interval(const MeanInterval& m) {
  if (!std::isfinite(m.low)) return shown(m.mean);
  return fmt::format("{:.4g} [{:.4g}, {:.4g}]", m.mean, m.low, m.high);
}

void write_csv(const StudyOutcome& study, const std::filesystem::path& folder) {
  std::string csv = "scenario,fold,tuned,tuned_objective,reference_objective";
  for (const auto& [column, weight] : study.objective) csv += ",tuned." + column + ",reference." + column;
  csv += "\n";
  for (const StudyHeldOutOutcome& h : study.held_out) {
    std::vector<std::string> cells{h.scenario, fmt::format("{}", h.fold + 1), h.tuned, number(h.tuned_score.objective),
                                   number(h.reference_score.objective)};
    for (std::size_t t = 0; t < study.objective.size(); ++t) {
      cells.push_back(number(h.tuned_score.terms[t]));
      cells.push_back(number(h.reference_score.terms[t]));
    }
    csv += fmt::format("{}\n", fmt::join(cells, ","));
  }
  write_file_atomically(folder / "cross_validation.csv", csv);
}

std::vector<std::vector<std::string>> fold_rows(const StudyOutcome& study) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < study.folds.size(); ++f) {
    const StudyFoldOutcome& fold = study.folds[f];
    double tuned = 0.0, reference = 0.0;
    for (const StudyHeldOutOutcome& h : study.held_out) {
      if (h.fold != static_cast<int>(f)) continue;
      tuned += h.tuned_score.objective / static_cast<double>(fold.held_out.size());
      reference += h.reference_score.objective / static_cast<double>(fold.held_out.size());
    }
    rows.push_back({fmt::format("{}", f + 1), fmt::format("{}", fmt::join(fold.held_out, ", ")),
                    fold.best, shown(fold.train_objective), shown(tuned),
                    shown(reference)});
  }
  return rows;
}

std::vector<std::vector<std::string>> comparison_rows(const HeldOutComparison& c) {
  std::vector<std::vector<std::string>> rows;
  for (const HeldOutTerm& t : c.terms) {
    std::string trials = "-";
    if (t.mcnemar_p) {
      trials = fmt::format("{}/{} against {}/{} fell; {} only tuned, {} only reference; McNemar p = {:.3g}", t.tuned_fell,
                           t.trials, t.reference_fell, t.trials, t.tuned_only_fell, t.reference_only_fell, *t.mcnemar_p);
    }
    rows.push_back({t.name, with_interval(t.tuned), with_interval(t.reference), with_interval(t.difference),
                    fmt::format("{:.3g}", t.p), trials});
  }
  return rows;
}

std::string verdict(const StudyOutcome& study, const HeldOutComparison& c) {
  const HeldOutTerm& objective = c.terms.front();
  std::string out = fmt::format(
      "Held out, the folds' choices score {:.4g} against the reference's {:.4g} (mean over {} scenarios); the paired "
      "difference is {:+.4g}, 95 % interval [{:.4g}, {:.4g}], paired t p = {:.3g}: ",
      objective.tuned.mean, objective.reference.mean, objective.tuned.count, objective.difference.mean,
      objective.difference.low, objective.difference.high, objective.p);
  if (!(objective.p < 0.05)) {
    out += "tuning is not shown to differ from the reference on motions it never saw.";
  } else {
    out += objective.difference.mean < 0.0 ? "tuning lowers the objective on motions it never saw."
                                           : "tuning raises the objective on motions it never saw (it over-fits).";
  }
  if (c.equivalent) {
    out += fmt::format(" Equivalence within +/-{:.4g} (two one-sided tests at 5 %: the 90 % interval [{:.4g}, {:.4g}] "
                       "inside it): {}.", study.equivalence_margin, c.objective_difference90.low,
                       c.objective_difference90.high,
                       *c.equivalent ? "met, the reference is as good as tuning within the margin"
                                     : "not shown, the interval reaches beyond the margin");
  }
  return out;
}

}  // namespace

void add_cross_validation(const StudyOutcome& study, const std::filesystem::path& folder, Document& body) {
  if (study.folds.empty()) return;
  write_csv(study, folder);
  const HeldOutComparison comparison = compare_held_out(study);
  body.paragraph(fmt::format(
      "Cross-validation over {} folds (scenario i in fold i mod {}): each fold's candidate is the one with the least "
      "objective on the other folds' scenarios, scored on its own, which its choice never saw; the reference "
      "(\"paper\") beside it. Per held-out scenario in cross_validation.csv.", study.folds.size(), study.folds.size()));
  body.table({"fold", "held-out scenarios", "chosen on the other folds (study.csv)", "its objective there", "held-out objective",
              "reference held out"},
             fold_rows(study));
  body.table({"term", "tuned (held out, mean [95 % t])", "reference", "tuned - reference [95 %]", "paired t p",
              "trials (pooled, paired)"},
             comparison_rows(comparison));
  body.paragraph(verdict(study, comparison));
}

}  // namespace pedilab
