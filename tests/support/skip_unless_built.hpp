#pragma once
// Skips the current test, with the reason, when this build lacks the backend of a registered name
// (PEDILAB_WITH_<X>=OFF lists its names as unavailable).
#include <gtest/gtest.h>

#include "experiments/registry/default_registries.hpp"

#define PEDILAB_SKIP_UNLESS_SOLVER_BUILT(name)                                                  \
  if (const std::string* why_unbuilt = ::pedilab::default_registries().solvers.unavailable_reason(name)) \
  GTEST_SKIP() << (name) << ": " << *why_unbuilt

#define PEDILAB_SKIP_UNLESS_PLANNER_BUILT(name)                                                  \
  if (const std::string* why_unbuilt = ::pedilab::default_registries().planners.unavailable_reason(name)) \
  GTEST_SKIP() << (name) << ": " << *why_unbuilt
