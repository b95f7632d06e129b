#include "experiments/output/output_folder.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace fs = std::filesystem;

namespace {

std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}-{}", ::getpid(), counter.fetch_add(1));
}

fs::path sibling(const fs::path& target, const std::string& tag) {
  const fs::path absolute = fs::absolute(target);
  return absolute.parent_path() / fmt::format(".{}.{}-{}", absolute.filename().string(), tag, unique_suffix());
}

}  // namespace

void check_output_folder(const fs::path& target) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(target, ec);
  if (ec) throw OutputFolderRefused(fmt::format("{}: cannot be an output folder: {}", target.string(), ec.message()));
  for (fs::path at = absolute; !at.empty(); at = at.parent_path()) {
    const fs::file_status s = fs::status(at, ec);
    if (s.type() == fs::file_type::not_found) {
      if (at == at.parent_path()) break;
      continue;
    }
    if (ec) throw OutputFolderRefused(fmt::format("{}: cannot be an output folder: {}: {}", target.string(), at.string(), ec.message()));
    if (s.type() != fs::file_type::directory) {
      throw OutputFolderRefused(at == absolute
                                    ? fmt::format("{}: exists and is not a folder", target.string())
                                    : fmt::format("{}: cannot be an output folder: {} is not a folder",
                                                  target.string(), at.string()));
    }
    return;  // the nearest existing ancestor is a folder
  }
}

void create_output_folder(const fs::path& target) {
  check_output_folder(target);
  std::error_code ec;
  fs::create_directories(target, ec);
  if (ec) throw OutputFolderRefused(fmt::format("{}: cannot create the output folder: {}", target.string(), ec.message()));
}

StagedOutputFolder::StagedOutputFolder(fs::path target) : target_(fs::absolute(std::move(target))) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  check_output_folder(target_);
  create_output_folder(target_.parent_path());
  staging_ = sibling(target_, "staging");
  fs::create_directories(staging_);
}

StagedOutputFolder::~StagedOutputFolder() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedOutputFolder::commit() {
  if (fs::exists(target_)) {
    const fs::path old = sibling(target_, "replaced");
    fs::rename(target_, old);
    fs::rename(staging_, target_);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, target_);
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = sibling(path, "partial");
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
