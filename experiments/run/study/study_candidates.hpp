#pragma once
// A study's candidates: one value per dimension of its variables, mapped from the unit cube (log
// or linear within each dimension's bounds), sampled (grid, random, Latin hypercube, Sobol) and
// applied to experiment points.

#include <span>
#include <string>
#include <vector>

#include "experiments/run/points.hpp"
#include "experiments/run/study/study_spec.hpp"

namespace pedilab {

// Values in the order of StudySpec::dimension_names(). A NaN leaves that dimension as the
// scenario has it (the reference candidate's interval settings).
using Candidate = std::vector<double>;

// Unit-cube coordinates in [0, 1]^d -> values, and back (clamped into the cube).
Candidate candidate_at(const StudySpec& study, std::span<const double> unit);
std::vector<double> unit_of(const StudySpec& study, const Candidate& candidate);

// The reference candidate: the paper's weights, the planner's option defaults, NaN (the
// scenario's own) for interval settings.
Candidate reference_candidate(const StudySpec& study);

// The sampler's candidates (grid, random, lhs, sobol), the reference not included. Deterministic
// for the study's seed.
std::vector<Candidate> sampled_candidates(const StudySpec& study);

// "weights.y=[10 0.1 1 20] beta=0.8": the candidate as the points' labels show it.
std::string describe_candidate(const StudySpec& study, const Candidate& candidate);

// Sets the candidate's variables on a point of the study's planner.
void apply_candidate(const StudySpec& study, const Candidate& candidate, ExperimentPoint& point);

}  // namespace pedilab
