// Parsing of `T,FX,FY,DUR`.
#include "experiments/drive/push_option.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace pedilab {

Push parse_push(const std::string& text) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(',', begin);
    const std::string field = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(v)) {
      throw std::invalid_argument(fmt::format("'{}': '{}' is not a number (expected T,FX,FY,DUR)", text, field));
    }
    values.push_back(v);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  if (values.size() != 4) {
    throw std::invalid_argument(fmt::format("'{}': expected 4 numbers T,FX,FY,DUR, got {}", text, values.size()));
  }
  if (values[0] < 0.0) throw std::invalid_argument(fmt::format("'{}': the start time T must be >= 0", text));
  if (!(values[3] > 0.0)) throw std::invalid_argument(fmt::format("'{}': the duration DUR must be > 0", text));
  return {values[0], values[3], {values[1], values[2]}};
}

}  // namespace pedilab
