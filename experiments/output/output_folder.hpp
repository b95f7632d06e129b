#pragma once
// Results are written atomically: into a staging folder beside the target, renamed into place
// only when complete. On any error the staging folder is removed and nothing is left behind.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/csv/atomic_file.hpp"  // write_file_atomically, for the files written into a folder

namespace pedilab {

// An output folder that cannot be made where it was asked for (it is a file, or lies under one,
// or its parent cannot be created): refused input, exit status 2.
class OutputFolderRefused : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Checks, before any work, that `target` is or can become a folder: throws OutputFolderRefused
// when it or one of its ancestors is not a folder. Creates nothing.
void check_output_folder(const std::filesystem::path& target);

// Creates `target` (and its parents) as a folder; throws OutputFolderRefused if it cannot.
void create_output_folder(const std::filesystem::path& target);

class StagedOutputFolder {
 public:
  explicit StagedOutputFolder(std::filesystem::path target);
  ~StagedOutputFolder();
  StagedOutputFolder(const StagedOutputFolder&) = delete;
  StagedOutputFolder& operator=(const StagedOutputFolder&) = delete;

  // Where to write the results until commit().
  const std::filesystem::path& path() const { return staging_; }
  // Moves the staging folder to the target, replacing a previous result folder there.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace pedilab
