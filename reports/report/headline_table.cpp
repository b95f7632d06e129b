#include "reports/report/headline_table.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>

#include "core/planning/planner_traits.hpp"
#include "reports/report/row_groups.hpp"
#include "reports/report/significant.hpp"

namespace pedilab {

namespace {

constexpr int kHeadlineDigits = 3;

// How good a value is: smaller is better.
double badness(double v, Better better) {
  switch (better) {
    case Better::Lower: return v;
    case Better::Higher: return -v;
    case Better::NearerZero: return std::abs(v);
    case Better::None: break;
  }
  return 0.0;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::size_t>>> headline_variants(const ResultsTable& results) {
  const std::string cross_check = kCrossCheckFamily;
  const RowGrouping grouping(results);
  std::vector<std::pair<std::string, std::vector<std::size_t>>> out;
  for (std::size_t r = 0; r < results.rows.size(); ++r) {
    if (results.text(r, "family") == cross_check) continue;
    const std::string planner = grouping.label(results, r);
    auto it = out.begin();
    while (it != out.end() && it->first != planner) ++it;
    if (it == out.end()) {
      out.push_back({planner, {}});
      it = out.end() - 1;
    }
    it->second.push_back(r);
  }
  return out;
}

HeadlineTable make_headline_table(const ResultsTable& results, const std::vector<TableColumn>& columns) {
  std::vector<TableColumn> present;
  for (const TableColumn& c : columns) {
    if (results.column(c.column) && present.size() + 1 < kHeadlineColumnsMax) present.push_back(c);
  }
  HeadlineTable t;
  t.header.push_back(RowGrouping(results).heading());
  for (const TableColumn& c : present) t.header.push_back(column_heading(c));
  const auto variants = headline_variants(results);
  std::vector<std::vector<std::optional<double>>> values(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    t.rows.push_back({variants[v].first});
    for (const TableColumn& c : present) {
      values[v].push_back(summarise_rows(results, variants[v].second, c));
      t.rows.back().push_back(values[v].back() ? format_significant(*values[v].back(), kHeadlineDigits) : "n/a");
    }
  }
  for (std::size_t c = 0; c < present.size(); ++c) {
    if (present[c].better == Better::None) continue;
    // Compare what is shown: values that round alike are equally good.
    std::optional<double> best;
    std::string best_shown;
    bool all_same = true;
    std::optional<std::string> first_shown;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (!values[v][c]) continue;
      const std::string& shown = t.rows[v][c + 1];
      if (!first_shown) first_shown = shown;
      all_same = all_same && shown == *first_shown;
      // strtod reads "inf" and "-inf" too.
      const double b = badness(std::strtod(shown.c_str(), nullptr), present[c].better);
      if (!best || b < *best) {
        best = b;
        best_shown = shown;
      }
    }
    if (!best || all_same) continue;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      std::string& cell = t.rows[v][c + 1];
      if (values[v][c] && cell == best_shown) cell = "**" + cell + "**";
    }
  }
  return t;
}

}  // namespace pedilab
