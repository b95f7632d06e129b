#include "reports/report/paired_drives.hpp"

#include "reports/report/driven_outcome.hpp"

namespace pedilab {

PointRows rows_by_point(const ResultsTable& results, const std::vector<std::size_t>& rows) {
  PointRows out;
  for (std::size_t r : rows) out.emplace(results.text(r, "scenario") + "|" + results.text(r, "variation"), r);
  return out;
}

FallCount fall_count(const ResultsTable& results, const PointRows& points, const std::string& stage) {
  FallCount f;
  for (const auto& [key, row] : points) {
    if (const auto o = driven_outcome(results, row, stage)) {
      f.trials += o->trials;
      f.not_standing += o->not_standing;
    }
  }
  return f;
}

DiscordantTrials discordant_trials(const ResultsTable& results, const PointRows& a, const PointRows& b,
                                   const std::string& stage) {
  DiscordantTrials d;
  for (const auto& [key, row] : a) {
    const auto other = b.find(key);
    if (other == b.end()) continue;
    const auto oa = driven_outcome(results, row, stage), ob = driven_outcome(results, other->second, stage);
    if (!oa || !ob || oa->standing_by_trial.size() != ob->standing_by_trial.size()) continue;
    for (std::size_t i = 0; i < oa->standing_by_trial.size(); ++i) {
      const bool fa = oa->standing_by_trial[i] == 'F', fb = ob->standing_by_trial[i] == 'F';
      d.a_only += fa && !fb;
      d.b_only += fb && !fa;
    }
  }
  return d;
}

std::pair<std::vector<double>, std::vector<double>> shared_values(const ResultsTable& results, const PointRows& a,
                                                                  const PointRows& b, const std::string& column) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (const auto& [key, row] : a) {
    const auto other = b.find(key);
    if (other == b.end()) continue;
    const auto x = results.number(row, column), y = results.number(other->second, column);
    if (!x || !y) continue;
    out.first.push_back(*x);
    out.second.push_back(*y);
  }
  return out;
}

}  // namespace pedilab
