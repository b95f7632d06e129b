// pedilab.run: `pedilab run` in this process (one rank), its results.csv read back as columns.
#include <sstream>

#include <fmt/format.h>

#include "experiments/cli/exit_codes.hpp"
#include "experiments/cli/run_command.hpp"
#include "python/bindings.hpp"
#include "python/tables.hpp"

namespace pedilab::python {

namespace {

// Returns (columns of results.csv, what the run said on stderr: skipped variants, the study).
py::tuple run(const py::object& experiment, const py::object& out, int threads, bool restart) {
  RunOptions o;
  o.experiment = path_argument(experiment);
  o.out = path_argument(out);
  o.threads = threads > 0 ? threads : -1;  // 0: the file's, or all cores
  o.restart = restart;
  std::ostringstream said, err;
  int status = kExitOk;
  {
    // Released for the whole run: the runner's worker threads take it in turn to call Python planners.
    py::gil_scoped_release release;
    int argc = 0;
    char** argv = nullptr;
    const MpiSession mpi(&argc, &argv);  // not under mpirun: one process, MPI untouched
    status = run_experiment_command(o, mpi, said, err);
  }
  if (status != kExitOk) {
    // The few refusals the command reports itself instead of throwing (e.g. a study column).
    std::string message = err.str();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    if (status == kExitBadInput) throw py::value_error(message);
    throw std::runtime_error(message);
  }
  return py::make_tuple(csv_columns(o.out / "results.csv"), err.str());
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("experiment"), py::arg("out"), py::arg("threads") = 0, py::arg("restart") = false,
        "`pedilab run` (see pedilab.run)");
}

}  // namespace pedilab::python
