// pedilab.check_planner: the conformance checks (experiments/conformance) on any registered
// planner, a Python one included, over the shipped scenarios or the given ones.
#include "core/robot/model_planner_settings.hpp"
#include "experiments/conformance/conformance_checks.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include <pybind11/stl.h>

#include "python/bindings.hpp"

namespace pedilab::python {

namespace {

py::dict check_planner(const std::string& name, const py::iterable& scenarios, const py::object& robot) {
  std::vector<std::filesystem::path> files;
  for (const auto& s : scenarios) files.push_back(path_argument(s));
  const std::filesystem::path robot_file = path_argument(robot);
  ConformanceReport report;
  {
    py::gil_scoped_release release;  // a Python planner takes it back while it plans
    const auto model = RobotModel::load(robot_file.empty() ? default_robot_settings_path() : robot_file);
    report = check_planner_conformance(default_registries().planners.at(name), planner_settings_for(*model), files);
  }
  py::list failures;
  for (const ConformanceFailure& f : report.failures) {
    py::dict d;
    d["check"] = f.check;
    d["scenario"] = f.scenario;
    d["message"] = f.message;
    failures.append(d);
  }
  py::dict out;
  out["planner"] = report.planner;
  out["scenarios"] = py::cast(report.scenarios);
  out["checks"] = py::cast(report.checks);
  out["failures"] = failures;
  return out;
}

}  // namespace

void bind_conformance(py::module_& m) {
  m.def("check_planner", &check_planner, py::arg("name"), py::arg("scenarios"), py::arg("robot") = py::none(),
        "the conformance checks on a registered planner (see pedilab.check_planner)");
}

}  // namespace pedilab::python
