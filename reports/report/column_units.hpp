#pragma once
// The unit of a results.csv column, read off its name (results.csv holds SI units, the ZMP
// violation integrals in mm s and timings in us), for axis labels of plots of any column.

#include <string>

namespace pedilab {

// "mm s", "us", "s", "m", "m/s", "m/s^2", "m/s^3", "1" (ratios), "count"; "" if unknown.
std::string column_unit(const std::string& column);

// What a column holds, in words, read off its name: the point's own columns (planner, scenario,
// the interval settings and weights) by name, a stage's metrics as "<stage>[, <axis> axis]: <metric>".
std::string column_meaning(const std::string& column);

// "column [unit]", or the column alone when its unit is unknown.
std::string column_label(const std::string& column);

}  // namespace pedilab
