#pragma once
// The tests' name for the conformance checks' independent LIPM integrator.

#include "experiments/conformance/lipm_integration.hpp"

namespace pedilab::test {

using pedilab::Integrated;
using pedilab::integrate_lipm;

}  // namespace pedilab::test
