#include "reports/report/column_units.hpp"

namespace pedilab {

namespace {

bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

std::string column_unit(const std::string& c) {
  if (c.ends_with("_violation_integral")) return "mm s";
  if (c.ends_with("_us")) return "us";
  if (has(c, "torque_ratio")) return "1";
  if (has(c, "fell") || has(c, "unsolved") || has(c, "fallbacks") || has(c, "iterations") || has(c, "failures") ||
      has(c, "over_rating") || has(c, "samples") || c.ends_with(".intervals")) {
    return "count";
  }
  if (has(c, "_time") || c.ends_with(".duration")) return "s";
  if (has(c, "jerk")) return "m/s^3";
  if (has(c, "acceleration")) return "m/s^2";
  if (has(c, "velocity") || has(c, "speed")) return "m/s";
  if (has(c, "tau_peak")) return "N m";
  if (has(c, "fz_")) return "N";
  if (has(c, "gap") || has(c, "error") || has(c, "margin") || has(c, "jump") || has(c, "slip")) return "m";
  return "";
}

std::string column_label(const std::string& column) {
  const std::string unit = column_unit(column);
  return unit.empty() ? column : column + " [" + unit + "]";
}

}  // namespace pedilab
