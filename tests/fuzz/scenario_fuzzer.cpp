// libFuzzer target for the scenario parser: any input must either parse or be refused with a
// ConfigError; anything else (a crash, another exception, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pedilab::Scenario s = pedilab::parse_scenario(text, "fuzz.yaml");
    if (s.steps.empty()) __builtin_trap();  // the parser promises at least one step
  } catch (const pedilab::ConfigError&) {
  }
  return 0;
}
