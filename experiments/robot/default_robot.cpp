#include "experiments/robot/default_robot.hpp"

#include <algorithm>
#include <system_error>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/run/build_info.hpp"

namespace pedilab {

namespace {

namespace fs = std::filesystem;

// The folder of the running executable (empty if unknown).
fs::path executable_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// Whether `path` lies inside `folder` (both made canonical where they exist).
bool inside(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path f = fs::weakly_canonical(folder, ec);
  if (ec || f.empty()) return false;
  const auto [end, unused] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
  return end == f.end();
}

fs::path& host_default_robot() {
  static fs::path path;
  return path;
}

}  // namespace

void set_default_robot_settings_path(const fs::path& path) { host_default_robot() = path; }

fs::path default_robot_settings_path() {
  if (!host_default_robot().empty()) return host_default_robot();
  const fs::path exe_dir = executable_folder();
  std::error_code ec;
  if (!exe_dir.empty()) {
    const fs::path installed = exe_dir.parent_path() / "share" / "pedilab" / "models" / "ut-mu2" / "robot.yaml";
    if (fs::is_regular_file(installed, ec)) return installed;
    // Running from the build tree (the CLI, a test executable): the source tree's models.
    if (inside(exe_dir, PEDILAB_BUILD_BIN_DIR) && fs::is_regular_file(PEDILAB_SOURCE_ROBOT, ec)) {
      return PEDILAB_SOURCE_ROBOT;
    }
  }
  throw ConfigError(fmt::format("no default robot: {} does not exist (and {} is no build tree's executable); give --robot",
                                (exe_dir.parent_path() / "share/pedilab/models/ut-mu2/robot.yaml").string(),
                                (exe_dir / "pedilab").string()));
}

}  // namespace pedilab
