#pragma once
// A planner's resolved options as JSON for metrics.json: numbers, integers and booleans by kind.

#include <nlohmann/json.hpp>

#include "core/planning/options.hpp"

namespace pedilab {

nlohmann::json options_json(const OptionDescriptors& descriptors, const OptionValues& values);

}  // namespace pedilab
