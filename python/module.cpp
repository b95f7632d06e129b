// The extension module _pedilab: what the package `pedilab` (pedilab/__init__.py) re-exports.
// Errors: refused input (a bad key or value, an unknown name: what the CLI exits 2 for) raises
// ValueError, a failed run (numerical error, a diverging simulation, I/O, a Python planner's
// exception) RuntimeError; both carry the CLI's one-line message (experiments/cli/exit_status).
#include <pybind11/stl.h>

#include "experiments/cli/exit_codes.hpp"
#include "experiments/cli/exit_status.hpp"
#include "experiments/cli/list_command.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/version.hpp"
#include "experiments/whole_body/whole_body_output.hpp"
#include "python/bindings.hpp"
#include "python/json_convert.hpp"

namespace pedilab::python {

namespace {

template <class R>
std::vector<std::pair<std::string, std::string>> names_of(const R& registry) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : registry.entries()) out.emplace_back(e.name, e.description);
  return out;
}

void translate(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const py::error_already_set&) {
    throw;  // a Python exception: pybind11 restores it as it was
  } catch (const py::builtin_exception&) {
    throw;
  } catch (...) {
    const ExitReport report = report_current_exception();
    PyErr_SetString(report.status == kExitBadInput ? PyExc_ValueError : PyExc_RuntimeError, report.message.c_str());
  }
}

}  // namespace

}  // namespace pedilab::python

PYBIND11_MODULE(_pedilab, m) {
  using namespace pedilab;
  using namespace pedilab::python;
  m.doc() = "pedilab's C++ core: planning, whole-body check, simulated drive, experiment runner";
  py::register_exception_translator(&translate);
  m.def("version", [] { return std::string(pedilab_version()); });
  m.def("commit", [] { return std::string(pedilab_commit()); });
  m.def("version_text", &version_text, "what `pedilab --version` prints");
  m.def("planners", [] { return names_of(default_registries().planners); },
        "the registered planners as (name, description)");
  m.def("stabilisers", [] { return names_of(default_registries().stabilisers); },
        "the registered balance stabilisers as (name, description)");
  m.def("stepping_layers", [] { return names_of(default_registries().stepping); },
        "the registered stepping layers as (name, description)");
  m.def("interval_solvers", [] { return names_of(default_registries().solvers); },
        "the registered interval solvers as (name, description)");
  m.def("registry", [] { return to_python(registries_json(default_registries())); },
        "what `pedilab list --json` prints: every solver, planner, stabiliser and stepping layer with traits and options");
  m.def("set_default_robot", [](const std::string& path) { set_default_robot_settings_path(path); },
        "the robot.yaml used when none is given (the package sets it at import)");
  m.def("default_robot", [] { return default_robot_settings_path().string(); });
  bind_solve(m);
  bind_plan(m);
  bind_drive(m);
  bind_run(m);
  bind_python_planner(m);
  bind_conformance(m);
}
