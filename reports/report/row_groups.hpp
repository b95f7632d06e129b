#pragma once
// How the report groups results.csv's rows: by planner variant, and by planner variant x
// stabiliser when the rows were driven with more than one stabiliser, so that no table, marker or
// headline row mixes stabilisers.

#include <string>
#include <vector>

#include "reports/report/results_table.hpp"

namespace pedilab {

// The distinct non-empty `stabiliser` cells, in order of first appearance.
std::vector<std::string> stabilisers_of(const ResultsTable& results);

struct RowGrouping {
  bool by_stabiliser = false;  // more than one stabiliser drove the rows

  explicit RowGrouping(const ResultsTable& results) : by_stabiliser(stabilisers_of(results).size() > 1) {}
  // "bcr", or "bcr / dcm-tracking" when grouping by stabiliser.
  std::string label(const ResultsTable& results, std::size_t row) const;
  // "planner" or "planner / stabiliser": the column heading of the labels.
  std::string heading() const { return by_stabiliser ? "planner / stabiliser" : "planner"; }
};

}  // namespace pedilab
