#pragma once
// Reads an experiment file's `study:` block (its keys: study_spec.hpp) against the experiment as
// read so far: its scenarios and planners. A study planner that is registered but not one of the
// experiment's becomes an extra planner of `spec`. Every refusal names the file, line and key.

#include <yaml-cpp/yaml.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/run/study/study_spec.hpp"

namespace pedilab {

struct ExperimentSpec;
struct Registries;

StudySpec read_study(const YamlReader& r, const YAML::Node& node, ExperimentSpec& spec, const Registries& registries);

}  // namespace pedilab
