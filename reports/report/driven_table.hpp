#pragma once
// The report's lead table: what the driven robot did, per planner variant (x stabiliser ...),
// pooled over its points. Per drive stage: the share of drives (trials) that did not end standing
// with Wilson's 95 % interval, and the driven balance and tracking (capture margin p5, COM error
// RMS) as the mean over the points of each point's value (an ensemble's: the mean over its trials
// that ended standing) with, for an ensemble, a 95 % interval from the points' own intervals. A
// best value is bold only where paired tests say it differs from every other row's, Holm-corrected
// over the column's comparisons: exact McNemar on the same trials (the same point and trial index)
// for the fall share, a paired t-test over the shared points for the means.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/report/headline_table.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

struct DrivenColumn {
  std::string metric;  // the stage's column without the prefix: "capture_margin_p5"
  std::string title;
  double scale = 1.0;
  std::string unit;
  bool higher_is_better = false;
};

// The metric columns the table shows beside the fall share, per stage.
const std::vector<DrivenColumn>& driven_columns();

// One cell: its value (none: nothing measured), its 95 % interval where known, and whether paired
// tests set it apart as the column's best.
struct DrivenCell {
  std::optional<double> value;
  std::optional<std::pair<double, double>> interval;
  bool best = false;
  int trials = 0;  // the fall share's drives
};

struct DrivenColumnValues {
  std::string stage;                // "drive", "drive_online"
  const DrivenColumn* metric;       // null: the fall share [%]
  std::vector<DrivenCell> cells;    // one per variant
};

struct DrivenSummary {
  std::vector<std::string> variants;  // headline_variants' labels
  std::string heading;                // the variants' column heading ("planner / stabiliser")
  bool ensemble = false;              // some stage ran as an ensemble
  std::vector<DrivenColumnValues> columns;  // per stage: the fall share, then each metric present
};

// Empty (no variant) when no drive stage ran.
DrivenSummary make_driven_summary(const ResultsTable& results);

// The summary as the report's table: values to 3 significant digits with their intervals.
HeadlineTable driven_table(const DrivenSummary& summary);

// Empty rows when no drive stage ran.
HeadlineTable make_driven_table(const ResultsTable& results);

}  // namespace pedilab
