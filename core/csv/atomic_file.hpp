#pragma once
// Results written so that nothing half-written is ever left behind: a file goes to a uniquely
// named sibling first and is renamed into place (readers see the old file or the whole new one).

#include <filesystem>
#include <string>

namespace pedilab {

// A hidden, unique sibling of `target` (".name.<tag>-<pid>-<n>"), for staging it.
std::filesystem::path unique_sibling(const std::filesystem::path& target, const std::string& tag);

// Writes `content` to `path` via a unique sibling and a rename; throws std::runtime_error naming
// the path if it cannot (the partial sibling removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace pedilab
