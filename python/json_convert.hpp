#pragma once
// JSON values <-> Python objects: metrics.json documents become dicts, Python dicts (a scenario,
// a solve problem) become JSON for the readers the command line uses, so both read the same keys.

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace pedilab::python {

namespace py = pybind11;

py::object to_python(const nlohmann::json& value);

// None, bool, int, float (NaN kept: the readers refuse it naming the key), str, dicts with str
// keys, lists, tuples and numpy arrays or scalars. Throws ConfigError "path: ..." for anything else.
nlohmann::json to_json(const py::handle& value, const std::string& path);

}  // namespace pedilab::python
