#include "experiments/run/stage.hpp"

#include <fmt/format.h>

namespace pedilab {

std::string format_cell(const Cell& cell) {
  if (const double* v = std::get_if<double>(&cell)) return fmt::format("{}", *v);
  if (const std::string* s = std::get_if<std::string>(&cell)) {
    std::string out = *s;
    for (char& c : out) c = (c == ',' || c == '\n') ? ';' : c;
    return out;
  }
  return "";
}

bool is_timing_column(const std::string& name) {
  // The tick stage measures the machine's timing in every column (a deadline miss, a late plan).
  return (name.size() > 3 && name.compare(name.size() - 3, 3, "_us") == 0) || name.rfind("tick.", 0) == 0;
}

}  // namespace pedilab
