#include "reports/report/significant.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedilab {

std::string format_significant(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::abs(v) < kShownAsZero) return "0";
  digits = digits < 1 ? 1 : digits;
  // The decimal exponent after rounding (999.6 rounds to 1000 at 3 digits: exponent 3, not 2).
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));
  const double unit = std::pow(10.0, exponent - digits + 1);
  const double rounded = std::round(v / unit) * unit;
  exponent = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  if (exponent < -4 || exponent >= 6) return fmt::format("{:.{}e}", rounded, digits - 1);
  const int decimals = digits - 1 - exponent;
  return fmt::format("{:.{}f}", rounded, decimals > 0 ? decimals : 0);
}

}  // namespace pedilab
