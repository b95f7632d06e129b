#pragma once
// The tuning section's cross-validation part (study: {folds: k}): each fold's choice, the held-out
// comparison against the reference with its tests (reports/study/held_out_comparison.hpp) and the
// verdict, said with its numbers; cross_validation.csv (one row per held-out scenario) into the
// report folder. Nothing without folds.

#include <filesystem>

#include "reports/report/document.hpp"
#include "reports/study/study_outcome.hpp"

namespace pedilab {

void add_cross_validation(const StudyOutcome& study, const std::filesystem::path& folder, Document& body);

}  // namespace pedilab
