#pragma once
// Results are written atomically: into a staging folder beside the target, renamed into place
// only when complete. On any error the staging folder is removed and nothing is left behind.

#include <filesystem>
#include <string>

namespace pedilab {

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

// Writes a file via a temporary sibling and rename (readers never see it half-written).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace pedilab
