#include "reports/report/table_column.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace pedilab {

const char* aggregate_name(Aggregate a) {
  switch (a) {
    case Aggregate::Max: return "max";
    case Aggregate::Min: return "min";
    case Aggregate::Median: return "median";
    case Aggregate::Sum: return "total";
    case Aggregate::Mean: return "mean";
  }
  return "";
}

std::string column_heading(const TableColumn& c) {
  return c.unit.empty() ? fmt::format("{} [{}]", c.title, aggregate_name(c.aggregate))
                        : fmt::format("{} [{}, {}]", c.title, c.unit, aggregate_name(c.aggregate));
}

std::optional<double> summarise_rows(const ResultsTable& t, const std::vector<std::size_t>& rows,
                                     const TableColumn& c) {
  std::vector<double> values;
  for (std::size_t r : rows) {
    if (auto v = t.number(r, c.column)) values.push_back(*v * c.scale);
  }
  if (values.empty()) return std::nullopt;
  double out = 0.0;
  switch (c.aggregate) {
    case Aggregate::Max: out = *std::max_element(values.begin(), values.end()); break;
    case Aggregate::Min: out = *std::min_element(values.begin(), values.end()); break;
    case Aggregate::Sum:
    case Aggregate::Mean:
      for (double v : values) out += v;
      if (c.aggregate == Aggregate::Mean) out /= static_cast<double>(values.size());
      break;
    case Aggregate::Median: {
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      out = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
      break;
    }
  }
  return out;
}

}  // namespace pedilab
