#pragma once
// The pieces of the extension module _pedilab, one file per purpose (module.cpp assembles them),
// and the conversions they share. Every long call releases the GIL while C++ works; a Python
// planner called from there takes it back (python_planner.cpp).

#include <filesystem>
#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include "experiments/plan/planner_choice.hpp"
#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/registry/stepping_options.hpp"
#include "experiments/scenario/scenario.hpp"

namespace pedilab::python {

namespace py = pybind11;

void bind_solve(py::module_& m);
void bind_plan(py::module_& m);
void bind_drive(py::module_& m);
void bind_run(py::module_& m);
void bind_python_planner(py::module_& m);
void bind_conformance(py::module_& m);

// A scenario given as a path (str or os.PathLike) or as a dict with the scenario file's
// structure, loaded; .second names it in messages. Throws ConfigError naming the key.
std::pair<Scenario, std::string> load_scenario_argument(const py::handle& scenario);

// The planner `name` with the option values of `options` (a dict of option: number, or None).
PlannerChoice planner_choice(const std::string& name, const py::handle& options);

// A dict of option: number (or None: no values) as option values; ConfigError naming `key`.
OptionValues option_values_argument(const py::handle& options, const std::string& key);

// The stabiliser `name` (None: the robot's default) with the option values of `options`.
StabiliserChoice stabiliser_choice(const py::handle& name, const py::handle& options);
// The stepping layer `name` (None: none) with the option values of `options`.
SteppingChoice stepping_choice(const py::handle& name, const py::handle& options);

// A path argument that may be None (empty path) or os.PathLike.
std::filesystem::path path_argument(const py::handle& value);

}  // namespace pedilab::python
