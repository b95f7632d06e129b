#include "reports/report/driven_outcome.hpp"

namespace pedilab {

std::optional<DrivenOutcome> driven_outcome(const ResultsTable& results, std::size_t row, const std::string& stage) {
  DrivenOutcome o;
  if (is_ensemble(results, stage)) {
    const auto trials = results.number(row, stage + ".trials"), completed = results.number(row, stage + ".completed");
    if (!trials || !completed) return std::nullopt;
    o.trials = static_cast<int>(*trials);
    o.not_standing = o.trials - static_cast<int>(*completed);
    o.standing_by_trial = results.text(row, stage + ".standing_by_trial");
    return o;
  }
  const auto unfinished = results.number(row, stage + ".unfinished");
  if (!unfinished) return std::nullopt;
  o.trials = 1;
  o.not_standing = *unfinished > 0.5 ? 1 : 0;
  o.standing_by_trial = o.not_standing ? "F" : "S";
  return o;
}

bool is_ensemble(const ResultsTable& results, const std::string& stage) {
  return results.column(stage + ".trials").has_value();
}

std::vector<std::string> driven_stages_of(const ResultsTable& results) {
  std::vector<std::string> out;
  for (const char* stage : kDrivenStages) {
    const std::string s = stage;
    if (results.column(s + ".trials") || results.column(s + ".unfinished")) out.push_back(s);
  }
  return out;
}

bool any_drive_stage(const ResultsTable& results) { return !driven_stages_of(results).empty(); }

bool any_not_standing(const ResultsTable& results, std::size_t row) {
  for (const char* stage : kDrivenStages) {
    if (const auto o = driven_outcome(results, row, stage); o && o->not_standing > 0) return true;
  }
  return false;
}

}  // namespace pedilab
