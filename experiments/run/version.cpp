#include "experiments/run/version.hpp"

#include <Eigen/Core>
#include <fmt/format.h>

#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/build_info.hpp"

namespace pedilab {

namespace {

std::string or_unknown(const char* text) { return *text ? std::string(text) : std::string("unknown"); }

// An optional dependency configured out of this build (PEDILAB_WITH_<X>=OFF) has no version.
std::string or_not_built(const char* text) { return text && *text ? std::string(text) : std::string("not built"); }

}  // namespace

const char* pedilab_version() { return PEDILAB_VERSION; }
const char* pedilab_commit() { return PEDILAB_COMMIT; }

std::string compiler_description() {
#if defined(__clang__)
  const std::string compiler = fmt::format("Clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  const std::string compiler = fmt::format("GCC {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  const std::string compiler = "unknown compiler";
#endif
  return fmt::format("{} ({} build)", compiler, or_unknown(PEDILAB_BUILD_TYPE));
}

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  return {
      {"Eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"MuJoCo", or_not_built(mujoco_version())},
      {"Ipopt", or_not_built(PEDILAB_IPOPT_VERSION)},
      {"NLopt", or_not_built(PEDILAB_NLOPT_VERSION)},
      {"Ceres", or_not_built(PEDILAB_CERES_VERSION)},
      {"yaml-cpp", or_unknown(PEDILAB_YAML_CPP_VERSION)},
      {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
      {"nlohmann-json", or_unknown(PEDILAB_NLOHMANN_JSON_VERSION)},
      {"MPI", or_not_built(PEDILAB_MPI_VERSION)},
  };
}

std::string version_text() {
  std::string out = fmt::format("pedilab {}\ncommit: {}\ncompiler: {}\n", pedilab_version(), pedilab_commit(),
                                compiler_description());
  for (const auto& [name, version] : dependency_versions()) out += fmt::format("{}: {}\n", name, version);
  return out;
}

}  // namespace pedilab
