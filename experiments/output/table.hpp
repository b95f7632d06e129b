#pragma once
// A table as a front end hands it on: written as CSV by `pedilab plan`, given to Python as a list
// of dicts by the module. The cells keep their type, so each consumer formats them its own way.

#include <string>
#include <variant>
#include <vector>

namespace pedilab {

using TableCell = std::variant<double, int, std::string>;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<TableCell>> rows;
};

}  // namespace pedilab
