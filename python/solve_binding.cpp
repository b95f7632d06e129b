// pedilab.solve: one interval problem, the same keys in and out as `pedilab solve`.
#include "experiments/cli/solve_command.hpp"
#include "python/bindings.hpp"
#include "python/json_convert.hpp"

namespace pedilab::python {

namespace {

py::dict solve(const py::dict& problem, const std::string& solver) {
  const IntervalProblem p = interval_problem_from_json(to_json(problem, ""));
  SolveReport r;
  {
    py::gil_scoped_release release;
    r = solve_interval(solver, p);
  }
  py::dict out;
  for (const auto& [key, value] : r.values) out[key] = value;
  out["form"] = r.form;
  out["solver"] = r.solver;
  out["status"] = r.status;
  out["detail"] = r.detail;
  out["iterations"] = r.iterations;
  out["constraint_violation"] = r.constraint_violation;
  return out;
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def("solve", &solve, py::arg("problem"), py::arg("solver") = "bcr",
        "Solves one interval (the keys of `pedilab solve`: omega, T, beta, x0, v0, dxZ0, dxZT, dxGT, dvT, q) with\n"
        "the named interval solver; returns xZ0, xZT, xGT, vT, C1, C2, form, solver, status, detail,\n"
        "iterations, constraint_violation. A bad key or value raises ValueError naming it; an unsolved\n"
        "problem is returned with its status (the CLI then exits 1).");
}

}  // namespace pedilab::python
