#include "reports/report/against_defaults_table.hpp"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "reports/report/driven_outcome.hpp"
#include "reports/report/fall_statistics.hpp"
#include "reports/report/mean_interval.hpp"
#include "reports/report/paired_drives.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

struct Group {
  std::string label, planner, family, options, grouping;  // grouping: the label after the planner
  PointRows points;
};

std::vector<Group> groups_of(const ResultsTable& t) {
  std::vector<Group> out;
  for (const auto& [label, rows] : headline_variants(t)) {
    const std::size_t r = rows.front();
    const std::string& planner = t.text(r, "planner");
    out.push_back({label, planner, t.text(r, "family"), t.text(r, "planner_options"),
                   label.size() >= planner.size() ? label.substr(planner.size()) : "", rows_by_point(t, rows)});
  }
  return out;
}

// The index of `v`'s defaults among `groups` (see the header), if any.
std::optional<std::size_t> defaults_of(const std::vector<Group>& groups, const Group& v) {
  std::optional<std::size_t> best;
  if (v.options.empty()) return best;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Group& d = groups[i];
    if (!d.options.empty() || d.family != v.family || d.grouping != v.grouping) continue;
    if (!v.planner.starts_with(d.planner + "-")) continue;
    if (!best || d.planner.size() > groups[*best].planner.size()) best = i;
  }
  return best;
}

std::string shown(double v) { return format_significant(v, 3); }

std::string signed_shown(double v) { return (v > 0 ? "+" : "") + shown(v); }

// One test column: its cells' text before the Holm-adjusted p is appended, and their raw p.
struct TestColumn {
  std::vector<std::string> text;
  std::vector<double> p;  // NaN: no test
};

void append_holm(TestColumn& c) {
  std::vector<double> raw;
  for (double p : c.p) {
    if (!std::isnan(p)) raw.push_back(p);
  }
  const std::vector<double> adjusted = holm_adjusted(raw);
  std::size_t k = 0;
  for (std::size_t i = 0; i < c.text.size(); ++i) {
    if (std::isnan(c.p[i])) continue;
    const double holm = adjusted[k++];
    c.text[i] += fmt::format(", p = {} (Holm {})", shown(c.p[i]), shown(holm));
    if (holm < 0.05) c.text[i] = "**" + c.text[i] + "**";
  }
}

constexpr const char* kMargin = "capture_margin_p5";

}  // namespace

std::vector<VariantPair> pair_with_defaults(const ResultsTable& results) {
  std::vector<VariantPair> out;
  const std::vector<Group> groups = groups_of(results);
  for (const Group& v : groups) {
    if (const auto d = defaults_of(groups, v)) out.push_back({v.label, groups[*d].label});
  }
  return out;
}

HeadlineTable make_against_defaults_table(const ResultsTable& results) {
  HeadlineTable out;
  const std::vector<std::string> stages = driven_stages_of(results);
  if (stages.empty()) return out;
  const std::vector<Group> groups = groups_of(results);
  std::vector<std::pair<const Group*, const Group*>> pairs;
  for (const Group& v : groups) {
    if (const auto d = defaults_of(groups, v)) pairs.emplace_back(&v, &groups[*d]);
  }
  if (pairs.empty()) return out;
  out.header = {"variant", "its defaults"};
  for (const auto& [v, d] : pairs) out.rows.push_back({v->label, d->label});
  for (const std::string& stage : stages) {
    out.header.push_back(stage + ": did not end standing, variant / defaults [%]");
    out.header.push_back(stage + ": discordant trials (only the variant's / only the defaults'), exact McNemar");
    TestColumn falls;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto& [v, d] = pairs[i];
      const FallCount fv = fall_count(results, v->points, stage), fd = fall_count(results, d->points, stage);
      const bool both = fv.trials > 0 && fd.trials > 0;
      out.rows[i].push_back(both ? fmt::format("{} / {} of {}", shown(100.0 * fv.not_standing / fv.trials),
                                               shown(100.0 * fd.not_standing / fd.trials), fv.trials)
                                 : std::string("n/a"));
      const DiscordantTrials dt = discordant_trials(results, v->points, d->points, stage);
      falls.text.push_back(fmt::format("{} / {}", dt.a_only, dt.b_only));
      falls.p.push_back(both ? mcnemar_exact_p(dt.a_only, dt.b_only) : std::nan(""));
    }
    append_holm(falls);
    for (std::size_t i = 0; i < pairs.size(); ++i) out.rows[i].push_back(falls.text[i]);
    const std::string column = stage + "." + kMargin;
    if (!results.column(column)) continue;
    out.header.push_back(stage + ": capture margin p5, variant minus defaults [mm, 95 % t over the points], paired t");
    TestColumn margin;
    for (const auto& [v, d] : pairs) {
      const auto [a, b] = shared_values(results, v->points, d->points, column);
      std::vector<double> difference;
      for (std::size_t k = 0; k < a.size(); ++k) difference.push_back(1e3 * (a[k] - b[k]));
      if (difference.size() < 2) {
        margin.text.push_back("n/a");
        margin.p.push_back(std::nan(""));
        continue;
      }
      const MeanInterval m = mean_interval(difference);
      margin.text.push_back(fmt::format("{} [{}, {}]", signed_shown(m.mean), signed_shown(m.low), signed_shown(m.high)));
      margin.p.push_back(paired_t_test_p(a, b));
    }
    append_holm(margin);
    for (std::size_t i = 0; i < pairs.size(); ++i) out.rows[i].push_back(margin.text[i]);
  }
  return out;
}

}  // namespace pedilab
