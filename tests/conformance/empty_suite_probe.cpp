// Proof that a trait-driven suite instantiated over no planners fails rather than passing
// silently: this executable instantiates a suite over an empty list of names and is registered
// with CTest as a test that must fail.
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

class OverNoPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(OverNoPlanner, WouldCheckAPlanner) { SUCCEED(); }

INSTANTIATE_TEST_SUITE_P(Registry, OverNoPlanner, ::testing::ValuesIn(std::vector<std::string>{}));

}  // namespace
