#pragma once
// Numbers as the report shows them: rounded to the significant digits the measurement supports,
// with anything below 1e-9 in magnitude (rounding residue of a zero) shown as 0.

#include <string>

namespace pedilab {

// Below this magnitude a value is shown as 0.
inline constexpr double kShownAsZero = 1e-9;

// `v` rounded to `digits` significant digits: plain decimals for 1e-4 <= |v| < 1e6 (1917.2 ->
// "1920", 0.0012345 -> "0.00123"), scientific notation outside (1.23e-07); "0" for |v| < 1e-9,
// "n/a" for NaN, "inf" / "-inf" for infinities.
std::string format_significant(double v, int digits = 3);

}  // namespace pedilab
