#include "experiments/output/output_folder.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace fs = std::filesystem;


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
  staging_ = unique_sibling(target_, "staging");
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
    const fs::path old = unique_sibling(target_, "replaced");
    fs::rename(target_, old);
    fs::rename(staging_, target_);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, target_);
  }
  committed_ = true;
}

}  // namespace pedilab
