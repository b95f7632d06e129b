#pragma once
#include <iosfwd>

namespace pedilab {

struct ListOptions {
  bool options = false;  // each planner's options: key, default, range, meaning
  bool json = false;     // everything as one JSON object (names, descriptions, traits, options)
};

// `pedilab list`: every registered interval solver and planner with its family and description.
int run_list(const ListOptions& options, std::ostream& out);

}  // namespace pedilab
