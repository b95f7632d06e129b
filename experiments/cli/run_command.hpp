#pragma once
// `pedilab run EXPERIMENT.yaml --out DIR`: every point of the experiment through its stages, on
// all cores and (under mpirun) all ranks, resumable; writes results.csv, the figures, study.csv
// and report.md / report.html into DIR.

#include <filesystem>
#include <iosfwd>
#include <vector>

#include "experiments/run/mpi_session.hpp"

namespace pedilab {

struct RunOptions {
  std::filesystem::path experiment;
  std::filesystem::path out;
  int threads = -1;  // overrides the file's `threads` when >= 0
  bool restart = false;  // discard the journals of a previous run in `out` first
  std::vector<std::filesystem::path> package_path;  // --package-path: a URDF robot's package:// folders
};

int run_experiment_command(const RunOptions& options, const MpiSession& mpi, std::ostream& out,
                           std::ostream& err);

}  // namespace pedilab
