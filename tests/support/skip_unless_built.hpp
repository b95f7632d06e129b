#pragma once
// Skips the current test, with the reason, when this build lacks the backend of a registered name
// (PEDILAB_WITH_<X>=OFF lists its names as unavailable), or the robot layer (PEDILAB_WITH_MUJOCO=OFF).
#include <gtest/gtest.h>

#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/robot_layer.hpp"

#define PEDILAB_SKIP_UNLESS_SOLVER_BUILT(name)                                                  \
  if (const std::string* why_unbuilt = ::pedilab::default_registries().solvers.unavailable_reason(name)) \
  GTEST_SKIP() << (name) << ": " << *why_unbuilt

#define PEDILAB_SKIP_UNLESS_PLANNER_BUILT(name)                                                  \
  if (const std::string* why_unbuilt = ::pedilab::default_registries().planners.unavailable_reason(name)) \
  GTEST_SKIP() << (name) << ": " << *why_unbuilt

#define PEDILAB_SKIP_UNLESS_ROBOT_LAYER_BUILT()                                 \
  if (const char* why_unbuilt = ::pedilab::robot_layer_unbuilt_reason()) \
  GTEST_SKIP() << "the robot layer: " << why_unbuilt
