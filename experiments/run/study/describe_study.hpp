#pragma once
// A study's run said as the report layer's plain data (reports/study/study_outcome.hpp): its
// candidates, scores and the columns' labels.

#include "experiments/run/study/study_run.hpp"
#include "reports/report/results_table.hpp"
#include "reports/study/study_outcome.hpp"

namespace pedilab {

// `results`: the run's rows, the study's among them (each candidate's objective per scenario),
// with their units (the labels).
StudyOutcome study_outcome(const StudySpec& study, const StudyRun& run, const ResultsTable& results);

}  // namespace pedilab
