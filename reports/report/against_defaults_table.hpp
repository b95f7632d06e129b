#pragma once
// Each option variant (a tuned instance, an option setting) against its planner at the registered
// defaults, on the same drives: what tuning did to the driven robot, with the paired tests that
// say whether it did anything. Per drive stage: the two fall-or-stop shares, the discordant trials
// (the same point and trial index: only the variant's drive did not end standing, only the
// defaults' did) with exact McNemar; the capture margin p5's difference, variant minus defaults,
// over the shared points with its 95 % t interval and the paired t-test. Holm-corrects each test
// column over the table's rows.
//
// A variant's defaults: the variant of the same family (and stabiliser, stepping layer, replan rate
// group) without option overrides whose name, followed by '-', begins the variant's name, the
// longest such ("bcr-adaptive-tuned" -> "bcr-adaptive", not "bcr"). A variant without one is left
// out.

#include <string>
#include <vector>

#include "reports/report/headline_table.hpp"
#include "reports/report/results_table.hpp"

namespace pedilab {

struct VariantPair {
  std::string variant;   // the row label (with " / stabiliser" ... where the report groups so)
  std::string defaults;  // its defaults' row label
};

// The pairs, in order of the variants' first appearance.
std::vector<VariantPair> pair_with_defaults(const ResultsTable& results);

// Empty rows when no drive stage ran or no variant has defaults in the run.
HeadlineTable make_against_defaults_table(const ResultsTable& results);

}  // namespace pedilab
