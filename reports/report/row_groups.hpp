#pragma once
// How the report groups results.csv's rows: by planner variant, and by planner variant x
// stabiliser (x stepping layer, x replan rate) when the rows were driven with more than one
// stabiliser (stepping layer, replan rate), so that no table, marker or headline row mixes them.

#include <string>
#include <vector>

#include "reports/report/results_table.hpp"

namespace pedilab {

// The distinct non-empty `stabiliser` cells, in order of first appearance.
std::vector<std::string> stabilisers_of(const ResultsTable& results);
// The distinct non-empty `stepping` cells, in order of first appearance.
std::vector<std::string> stepping_of(const ResultsTable& results);
// The distinct non-empty `replan_every` cells (none in a results.csv from before it), in order.
std::vector<std::string> replan_rates_of(const ResultsTable& results);

struct RowGrouping {
  bool by_stabiliser = false;  // more than one stabiliser drove the rows
  bool by_stepping = false;    // more than one stepping layer drove the rows
  bool by_replan = false;      // more than one replan rate drove the rows

  explicit RowGrouping(const ResultsTable& results)
      : by_stabiliser(stabilisers_of(results).size() > 1),
        by_stepping(stepping_of(results).size() > 1),
        by_replan(replan_rates_of(results).size() > 1) {}
  // "bcr", or "bcr / dcm-tracking" when grouping by stabiliser, "bcr / capture-point" by stepping
  // layer, "bcr / dcm-tracking / capture-point" by both; "... / replan 0" by replan rate.
  std::string label(const ResultsTable& results, std::size_t row) const;
  // "planner", "planner / stabiliser", ...: the column heading of the labels.
  std::string heading() const {
    return std::string("planner") + (by_stabiliser ? " / stabiliser" : "") + (by_stepping ? " / stepping" : "") +
           (by_replan ? " / replan every [s]" : "");
  }
};

}  // namespace pedilab
