#include "core/csv/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace fs = std::filesystem;

fs::path unique_sibling(const fs::path& target, const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  const fs::path absolute = fs::absolute(target);
  return absolute.parent_path() /
         fmt::format(".{}.{}-{}-{}", absolute.filename().string(), tag, ::getpid(), counter.fetch_add(1));
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = unique_sibling(path, "partial");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error(fmt::format("{}: cannot write", path.string()));
    }
  }
  fs::rename(tmp, path);
}

}  // namespace pedilab
