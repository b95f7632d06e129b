#pragma once
// The stages an experiment may name, built by name (lipm, whole-body, drive, drive-online, tick).

#include "experiments/run/stage.hpp"

namespace pedilab {

const StageRegistry& default_stages();

}  // namespace pedilab
