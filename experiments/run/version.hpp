#pragma once
// What this pedilab is: its version (the CMake project version), the commit it was built from
// (recorded at configure time; "unknown" outside a git checkout), the compiler and the versions of
// its dependencies. `pedilab --version` prints them; results carry the version and the commit.

#include <string>
#include <utility>
#include <vector>

namespace pedilab {

const char* pedilab_version();  // e.g. "0.1.0"
const char* pedilab_commit();   // a full hash, "<hash>-dirty", or "unknown"
std::string compiler_description();  // e.g. "GCC 12.2.0 (Release build)"

// Name and version of every dependency: Eigen, MuJoCo (the library's mj_versionString), Ipopt,
// NLopt (the library's nlopt_version), Ceres, yaml-cpp, fmt, nlohmann-json, MPI.
std::vector<std::pair<std::string, std::string>> dependency_versions();

// The text of `pedilab --version`: "pedilab VERSION" then "key: value" lines.
std::string version_text();

// Schema versions of the files a run writes (bumped when their layout changes).
inline constexpr int kMetricsSchemaVersion = 2;  // metrics.json of plan and drive (2: torque limits per joint)
inline constexpr int kResultsSchemaVersion = 1;  // results.csv (+ columns.json)

}  // namespace pedilab
