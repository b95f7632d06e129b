#include "reports/report/driven_table.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "reports/report/column_spec.hpp"
#include "reports/report/driven_outcome.hpp"
#include "reports/report/fall_statistics.hpp"
#include "reports/report/mean_interval.hpp"
#include "reports/report/paired_drives.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

constexpr double kAlpha = 0.05;
constexpr double kNormal975 = 1.959963984540054;

// Whether `best` differs from every other variant by `p_of(best, other)`, Holm-corrected.
template <class PValue>
bool differs_from_all(std::size_t best, std::size_t variants, PValue p_of) {
  std::vector<double> p;
  for (std::size_t v = 0; v < variants; ++v) {
    if (v != best) p.push_back(p_of(v));
  }
  if (p.empty()) return false;
  const std::vector<double> adjusted = holm_adjusted(p);
  return std::all_of(adjusted.begin(), adjusted.end(), [](double q) { return q < kAlpha; });
}

struct Variant {
  std::string label;
  PointRows points;
};

// McNemar on the trials two variants share (same point, same trial index).
double fall_share_p(const ResultsTable& t, const Variant& a, const Variant& b, const std::string& stage) {
  const DiscordantTrials d = discordant_trials(t, a.points, b.points, stage);
  return mcnemar_exact_p(d.a_only, d.b_only);
}

struct MetricMean {
  std::optional<double> mean;
  std::optional<std::pair<double, double>> interval;  // an ensemble's
};

// The mean over the points of each point's value; with an ensemble, the interval of that mean from
// the points' standard errors (each from its t interval and its trials that ended standing),
// normal approximation: the trials' noise, the points taken as given.
MetricMean metric_mean(const ResultsTable& t, const Variant& v, const std::string& column, double scale,
                       bool ensemble) {
  double sum = 0.0, variance = 0.0;
  int n = 0;
  bool all_intervals = ensemble;
  for (const auto& [key, row] : v.points) {
    const auto value = t.number(row, column);
    if (!value) continue;
    sum += *value * scale;
    ++n;
    if (!ensemble) continue;
    const auto low = t.number(row, interval_column(column, "_ci_low")), high = t.number(row, interval_column(column, "_ci_high"));
    const auto trials = t.number(row, column.substr(0, column.find('.')) + ".completed");
    if (!low || !high || !trials || *trials < 2) {
      all_intervals = false;
      continue;
    }
    const double se = (*high - *low) * scale / (2.0 * student_t_quantile(0.95, static_cast<int>(*trials) - 1));
    variance += se * se;
  }
  MetricMean m;
  if (n == 0) return m;
  m.mean = sum / n;
  if (all_intervals) {
    const double half = kNormal975 * std::sqrt(variance) / n;
    m.interval = std::make_pair(*m.mean - half, *m.mean + half);
  }
  return m;
}

double metric_p(const ResultsTable& t, const Variant& a, const Variant& b, const std::string& column) {
  const auto [va, vb] = shared_values(t, a.points, b.points, column);
  return va.size() < 2 ? 1.0 : paired_t_test_p(va, vb);
}

std::string shown(double v) { return format_significant(v, 3); }

// Marks the best cell when paired tests put it apart from every other row.
template <class Better, class PValue>
void mark_best(std::vector<DrivenCell>& cells, Better better, PValue p_of) {
  std::optional<std::size_t> best;
  for (std::size_t v = 0; v < cells.size(); ++v) {
    if (cells[v].value && (!best || better(*cells[v].value, *cells[*best].value))) best = v;
  }
  if (best && differs_from_all(*best, cells.size(), [&](std::size_t v) { return p_of(*best, v); })) {
    cells[*best].best = true;
  }
}

DrivenColumnValues fall_column(const ResultsTable& t, const std::vector<Variant>& variants, const std::string& stage) {
  DrivenColumnValues c{stage, nullptr, {}};
  for (const Variant& v : variants) {
    const FallCount f = fall_count(t, v.points, stage);
    DrivenCell cell;
    cell.trials = f.trials;
    if (f.trials > 0) {
      const auto [low, high] = wilson_interval(f.not_standing, f.trials);
      cell.value = 100.0 * f.not_standing / f.trials;
      cell.interval = std::make_pair(100.0 * low, 100.0 * high);
    }
    c.cells.push_back(cell);
  }
  mark_best(c.cells, std::less<double>(), [&](std::size_t best, std::size_t v) {
    return fall_share_p(t, variants[best], variants[v], stage);
  });
  return c;
}

DrivenColumnValues metric_column(const ResultsTable& t, const std::vector<Variant>& variants, const std::string& stage,
                                 const DrivenColumn& metric) {
  const std::string column = stage + "." + metric.metric;
  const bool ensemble = is_ensemble(t, stage);
  DrivenColumnValues c{stage, &metric, {}};
  for (const Variant& v : variants) {
    const MetricMean m = metric_mean(t, v, column, metric.scale, ensemble);
    c.cells.push_back({m.mean, m.interval, false, 0});
  }
  const auto better = [&](double a, double b) { return metric.higher_is_better ? a > b : a < b; };
  mark_best(c.cells, better, [&](std::size_t best, std::size_t v) {
    return c.cells[v].value ? metric_p(t, variants[best], variants[v], column) : 0.0;
  });
  return c;
}

}  // namespace

const std::vector<DrivenColumn>& driven_columns() {
  static const std::vector<DrivenColumn> columns{
      {"capture_margin_p5", "capture margin p5", 1e3, "mm", true},
      {"touchdown_error_mean", "touchdown error", 1e3, "mm", false},
      {"rest_error", "rest error", 1e3, "mm", false},
      {"com_error_rms", "COM tracking error RMS", 1e3, "mm", false},
  };
  return columns;
}

DrivenSummary make_driven_summary(const ResultsTable& results) {
  DrivenSummary out;
  const std::vector<std::string> stages = driven_stages_of(results);
  if (stages.empty()) return out;
  out.heading = RowGrouping(results).heading();
  std::vector<Variant> variants;
  for (const auto& [label, rows] : headline_variants(results)) {
    variants.push_back({label, rows_by_point(results, rows)});
    out.variants.push_back(label);
  }
  for (const std::string& stage : stages) {
    out.ensemble = out.ensemble || is_ensemble(results, stage);
    out.columns.push_back(fall_column(results, variants, stage));
    for (const DrivenColumn& c : driven_columns()) {
      if (results.column(stage + "." + c.metric)) out.columns.push_back(metric_column(results, variants, stage, c));
    }
  }
  return out;
}

HeadlineTable driven_table(const DrivenSummary& summary) {
  HeadlineTable out;
  if (summary.variants.empty()) return out;
  out.header.push_back(summary.heading);
  for (const std::string& v : summary.variants) out.rows.push_back({v});
  for (const DrivenColumnValues& c : summary.columns) {
    out.header.push_back(c.metric ? fmt::format("{}: {} [{}, mean{}]", c.stage, c.metric->title, c.metric->unit,
                                                c.cells.empty() || !summary.ensemble ? "" : ", 95 % CI")
                                  : fmt::format("{}: did not end standing [% of drives, 95 % Wilson]", c.stage));
    for (std::size_t v = 0; v < c.cells.size(); ++v) {
      const DrivenCell& cell = c.cells[v];
      std::string text = "n/a";
      if (cell.value) {
        text = shown(*cell.value);
        if (cell.interval) text += fmt::format(" [{}, {}]", shown(cell.interval->first), shown(cell.interval->second));
        if (!c.metric) text += fmt::format(" of {}", cell.trials);
      }
      out.rows[v].push_back(cell.best ? "**" + text + "**" : text);
    }
  }
  return out;
}

HeadlineTable make_driven_table(const ResultsTable& results) { return driven_table(make_driven_summary(results)); }

}  // namespace pedilab
