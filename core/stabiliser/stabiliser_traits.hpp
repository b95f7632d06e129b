#pragma once
// What a registered stabiliser declares about itself: the report and `pedilab list` print it, the
// conformance suite tests it.

#include <string>

namespace pedilab {

struct StabiliserTraits {
  // The publications it follows and, in a few words, where it departs from them.
  std::string reference;
  // Closed loop: it reads the measurement (the conformance suite checks that a DCM error moves
  // its desired ZMP the stabilising way). False for `none`.
  bool feedback = true;
};

}  // namespace pedilab
