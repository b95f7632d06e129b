#pragma once
#include <iosfwd>

namespace pedilab {

// `pedilab list`: every registered interval solver and planner with its one-line description.
int run_list(std::ostream& out);

}  // namespace pedilab
