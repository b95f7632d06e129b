#include "python/tables.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include "reports/report/results_table.hpp"
#include "python/numpy_arrays.hpp"

namespace pedilab::python {

py::list table_rows(const Table& table) {
  py::list rows;
  for (const auto& row : table.rows) {
    py::dict d;
    for (std::size_t c = 0; c < row.size(); ++c) {
      d[py::str(table.header[c])] = std::visit([](const auto& v) -> py::object { return py::cast(v); }, row[c]);
    }
    rows.append(d);
  }
  return rows;
}

py::dict csv_columns(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  const ResultsTable table = ResultsTable::from_csv(text.str());
  const std::size_t rows = table.rows.size();
  py::dict columns;
  for (const std::string& name : table.header) {
    bool numeric = true;
    for (std::size_t r = 0; r < rows && numeric; ++r) numeric = table.text(r, name).empty() || table.number(r, name);
    if (numeric) {
      std::vector<double> values(rows);
      for (std::size_t r = 0; r < rows; ++r) values[r] = table.number(r, name).value_or(std::numeric_limits<double>::quiet_NaN());
      columns[py::str(name)] = adopt(std::move(values), {static_cast<py::ssize_t>(rows)});
    } else {
      py::array texts(py::dtype("O"), std::vector<py::ssize_t>{static_cast<py::ssize_t>(rows)});
      auto* objects = static_cast<PyObject**>(texts.mutable_data());
      for (std::size_t r = 0; r < rows; ++r) {
        Py_XDECREF(objects[r]);
        objects[r] = py::str(table.text(r, name)).release().ptr();
      }
      columns[py::str(name)] = texts;
    }
  }
  return columns;
}

}  // namespace pedilab::python
