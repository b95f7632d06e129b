#include "experiments/run/replan_every.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

std::optional<double> parse_replan_every(std::string_view text) {
  if (text == "boundary") return std::nullopt;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc{} || stop != end || !std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(
        fmt::format("must be 'boundary' or seconds >= 0 (0: every control tick), got '{}'", text));
  }
  return value;
}

std::string replan_every_label(const std::optional<double>& replan_every) {
  return replan_every ? fmt::format("{}", *replan_every) : std::string("boundary");
}

}  // namespace pedilab
