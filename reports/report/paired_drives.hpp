#pragma once
// Two planner variants' drives paired as the report's tests pair them: by point (the same scenario
// and variation is the same motion) and, within an ensemble, by trial index (trial i the same
// disturbance for every variant).

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reports/report/results_table.hpp"

namespace pedilab {

// A variant's rows by point key ("scenario|variation"; the first row of a key).
using PointRows = std::map<std::string, std::size_t>;
PointRows rows_by_point(const ResultsTable& results, const std::vector<std::size_t>& rows);

// A variant's drives of `stage` over its points: how many, and how many did not end standing.
struct FallCount {
  int trials = 0, not_standing = 0;
};
FallCount fall_count(const ResultsTable& results, const PointRows& points, const std::string& stage);

// The trials of `stage` where only a's drive did not end standing, and where only b's did, over
// the points and trial indices both ran.
struct DiscordantTrials {
  int a_only = 0, b_only = 0;
};
DiscordantTrials discordant_trials(const ResultsTable& results, const PointRows& a, const PointRows& b,
                                   const std::string& stage);

// `column`'s values at the points where both have one, in a's point order.
std::pair<std::vector<double>, std::vector<double>> shared_values(const ResultsTable& results, const PointRows& a,
                                                                  const PointRows& b, const std::string& column);

}  // namespace pedilab
