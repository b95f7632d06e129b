#pragma once
// What a registered stepping layer declares about itself: `pedilab list` prints it, the
// conformance suite tests it.

#include <string>

namespace pedilab {

struct SteppingTraits {
  // The publications it follows and, in a few words, where it departs from them.
  std::string reference;
  // It reads the measured state: the conformance suite checks that a capture-point offset moves
  // its step the stabilising way (with it). False for `none`.
  bool feedback = true;
  // It may change the step's duration as well as its place (step-timing adaptation).
  bool moves_timing = false;
};

}  // namespace pedilab
