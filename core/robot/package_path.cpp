#include "core/robot/package_path.hpp"

#include <cstdlib>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

namespace pedilab {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

std::string joined(const std::vector<fs::path>& folders) {
  std::string out;
  for (const fs::path& f : folders) out += (out.empty() ? "" : ":") + f.string();
  return out;
}

ResolvedFile existing(const fs::path& file) {
  const fs::path normal = fs::absolute(file).lexically_normal();
  std::error_code ec;
  if (fs::is_regular_file(normal, ec)) return {normal, ""};
  if (fs::exists(normal, ec)) return {normal, fmt::format("not a regular file: {}", normal.string())};
  return {normal, fmt::format("file not found: {}", normal.string())};
}

// The folder of package `name`: `name` directly under a search folder, or a search folder named so.
fs::path package_folder(const std::string& name, const std::vector<fs::path>& search) {
  std::error_code ec;
  for (const fs::path& folder : search) {
    if (fs::is_directory(folder / name, ec)) return folder / name;
    if (folder.lexically_normal().filename() == name && fs::is_directory(folder, ec)) return folder;
  }
  return {};
}

}  // namespace

std::vector<fs::path> package_search_path(const std::vector<fs::path>& given) {
  std::vector<fs::path> search = given;
  if (const char* env = std::getenv("PEDILAB_PACKAGE_PATH")) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const std::size_t colon = rest.find(':');
      const std::string_view entry = rest.substr(0, colon);
      if (!entry.empty()) search.emplace_back(std::string(entry));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  return search;
}

ResolvedFile resolve_model_file(const std::string& uri, const fs::path& base, const std::vector<fs::path>& search) {
  const std::string_view text(uri);
  if (text.starts_with(kPackageScheme)) {
    const std::string_view rest = text.substr(kPackageScheme.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string_view::npos || slash + 1 == rest.size()) {
      return {{}, "a package:// URI names a package and a file in it (package://NAME/PATH)"};
    }
    const std::string name(rest.substr(0, slash));
    if (search.empty()) {
      return {{}, fmt::format("package '{}': no package path (--package-path DIR or PEDILAB_PACKAGE_PATH)", name)};
    }
    const fs::path folder = package_folder(name, search);
    if (folder.empty()) return {{}, fmt::format("package '{}' not found in the package path ({})", name, joined(search))};
    return existing(folder / std::string(rest.substr(slash + 1)));
  }
  if (text.starts_with(kFileScheme)) {
    const fs::path file(std::string(text.substr(kFileScheme.size())));
    return existing(file.is_absolute() ? file : base / file);
  }
  if (const std::size_t scheme = text.find("://"); scheme != std::string_view::npos) {
    return {{}, fmt::format("unsupported URI scheme '{}'", text.substr(0, scheme + 3))};
  }
  const fs::path file(uri);
  return existing(file.is_absolute() ? file : base / file);
}

}  // namespace pedilab
