#pragma once
// Tables for Python: a front end's Table as a list of dicts (one per row, its cells typed), and a
// CSV file read by the project's reader as columns (numbers as float64 arrays, text as objects).

#include <filesystem>

#include <pybind11/pybind11.h>

#include "experiments/output/table.hpp"

namespace pedilab::python {

namespace py = pybind11;

py::list table_rows(const Table& table);

// {column: array}: a column whose non-empty cells are all numbers is float64 (empty cells NaN),
// any other column an object array of str.
py::dict csv_columns(const std::filesystem::path& file);

}  // namespace pedilab::python
