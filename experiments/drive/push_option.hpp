#pragma once
// The text form of a push, `T,FX,FY,DUR` (start [s], force x and y [N], duration [s]), as the
// `--push` option takes it.

#include <stdexcept>
#include <string>

#include "core/driver/drive_settings.hpp"

namespace pedilab {

// Throws std::invalid_argument with a message naming what is wrong (not the option).
Push parse_push(const std::string& text);

}  // namespace pedilab
