#include "reports/report/column_units.hpp"

#include <map>

namespace pedilab {

namespace {

bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

std::string column_unit(const std::string& c) {
  if (c.ends_with("_violation_integral")) return "mm s";
  if (c.ends_with("_us")) return "us";
  if (has(c, "torque_ratio")) return "1";
  if (has(c, "fell") || has(c, "unsolved") || has(c, "fallbacks") || has(c, "iterations") || has(c, "failures") ||
      has(c, "over_rating") || has(c, "samples") || c.ends_with(".intervals") || c.ends_with("_misses") ||
      c.ends_with(".ahead_late") || c.ends_with(".ticks")) {
    return "count";
  }
  if (has(c, "_time") || c.ends_with(".duration")) return "s";
  if (has(c, "jerk")) return "m/s^3";
  if (has(c, "acceleration")) return "m/s^2";
  if (has(c, "velocity") || has(c, "speed")) return "m/s";
  if (has(c, "tau_peak")) return "N m";
  if (has(c, "heading")) return "deg";
  if (has(c, "fz_")) return "N";
  if (has(c, "gap") || has(c, "error") || has(c, "margin") || has(c, "jump") || has(c, "slip")) return "m";
  return "";
}

std::string column_meaning(const std::string& c) {
  static const std::map<std::string, std::string> fixed{
      {"point", "index of the point in the experiment (row order)"},
      {"planner", "planner variant (the experiment's name for it)"},
      {"family", "family of the registered planner"},
      {"planner_options", "the variant's option overrides"},
      {"stabiliser", "balance stabiliser variant the driving stages ran (the experiment's name; empty: not driven)"},
      {"stabiliser_options", "the stabiliser's options as changed from its registered defaults"},
      {"stepping", "stepping layer variant the online drives ran (the experiment's name; inactive in playback; empty: "
                   "not driven)"},
      {"stepping_options", "the stepping layer's options as changed from its registered defaults"},
      {"replan_every", "the online drives' replanning within intervals: boundary (at the interval boundaries only) or "
                       "the period [s] (0: every control tick); empty: not driven"},
      {"scenario", "scenario name"},
      {"variation", "label of the variation applied to the scenario"},
      {"T", "interval (step) duration T [s]"},
      {"beta", "ZMP motion parameter beta"},
      {"lift", "swing foot lift height [m]"},
      {"com_height", "COM height [m]"},
      {"alpha_x", "ZMP position parameter alpha, x"},
      {"alpha_y", "ZMP position parameter alpha, y"},
  };
  if (const auto f = fixed.find(c); f != fixed.end()) return f->second;
  if (c.size() == 4 && c[0] == 'q' && (c[1] == 'x' || c[1] == 'y') && c[2] >= '1' && c[2] <= '4') {
    return std::string("relaxation weight q") + c[2] + ", " + c[1] + " axis";
  }
  static const std::map<std::string, std::string> stages{
      {"lipm", "LIPM plan"}, {"wb", "whole-body check (IK, inverse dynamics)"}, {"drive", "simulated drive"},
      {"tick", "control tick latency"},
      {"study", "weight study"}};
  std::string rest = c;
  std::string meaning;
  if (const std::size_t dot = rest.find('.'); dot != std::string::npos) {
    const auto s = stages.find(rest.substr(0, dot));
    meaning = s != stages.end() ? s->second : rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    if (rest.size() > 2 && (rest[0] == 'x' || rest[0] == 'y') && rest[1] == '.') {
      meaning += std::string(", ") + rest[0] + " axis";
      rest = rest.substr(2);
    }
    meaning += ": ";
  }
  for (char& ch : rest) {
    if (ch == '_' || ch == '.') ch = ' ';
  }
  return meaning + rest;
}

std::string column_label(const std::string& column) {
  const std::string unit = column_unit(column);
  return unit.empty() ? column : column + " [" + unit + "]";
}

}  // namespace pedilab
