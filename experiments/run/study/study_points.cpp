#include "experiments/run/study/study_points.hpp"

#include <fmt/format.h>

#include "experiments/run/points.hpp"

namespace pedilab {

namespace {

constexpr const char* kSearchTag = "study:";
constexpr const char* kTestTag = "study-test:";

int scenario_index(const ExperimentSpec& spec, const std::string& name) {
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    if (spec.scenarios[i].name == name) return static_cast<int>(i);
  }
  throw std::logic_error("no scenario " + name);  // validated at load
}

}  // namespace

std::vector<ExperimentPoint> candidate_points(const ExperimentSpec& spec, const Candidate& candidate,
                                              const std::string& id, std::span<const std::string> scenarios,
                                              StudyPhase phase, int first) {
  const StudySpec& study = *spec.study;
  const PlannerVariant& variant = *spec.variant_named(study.planner);
  const std::string label = fmt::format("{}{} {}", phase == StudyPhase::Search ? kSearchTag : kTestTag, id,
                                        describe_candidate(study, candidate));
  std::vector<ExperimentPoint> out;
  for (const std::string& scenario : scenarios) {
    ExperimentPoint p;
    p.index = first + static_cast<int>(out.size());
    p.planner = variant.name;
    p.registered = variant.planner;
    p.options = variant.options;
    p.stabiliser = first_stabiliser(spec);
    p.stepping = first_stepping(spec);
    p.scenario = scenario_index(spec, scenario);
    p.label = label;
    apply_candidate(study, candidate, p);
    p.key = point_key(p, scenario);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<ExperimentPoint> initial_study_points(const ExperimentSpec& spec, int first) {
  const StudySpec& study = *spec.study;
  std::vector<ExperimentPoint> out =
      candidate_points(spec, reference_candidate(study), "paper", study.train, StudyPhase::Search, first);
  const std::vector<Candidate> sampled = sampled_candidates(study);
  for (std::size_t i = 0; i < sampled.size(); ++i) {
    auto points = candidate_points(spec, sampled[i], fmt::format("s{}", i + 1), study.train, StudyPhase::Search,
                                   first + static_cast<int>(out.size()));
    out.insert(out.end(), points.begin(), points.end());
  }
  return out;
}

bool parse_study_label(const std::string& label, StudyPhase& phase, std::string& id) {
  std::size_t start = 0;
  if (label.rfind(kSearchTag, 0) == 0) {
    phase = StudyPhase::Search;
    start = std::string(kSearchTag).size();
  } else if (label.rfind(kTestTag, 0) == 0) {
    phase = StudyPhase::Test;
    start = std::string(kTestTag).size();
  } else {
    return false;
  }
  id = label.substr(start, label.find(' ', start) - start);
  return true;
}

}  // namespace pedilab
