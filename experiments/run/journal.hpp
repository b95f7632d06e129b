#pragma once
// The resume journal of an experiment run (<out>/journal.csv): one line per finished point,
// appended with a single write() on an O_APPEND descriptor, so a killed run loses at most the
// points in flight and never a written row. Its first line ties it to the experiment text and
// the result columns; a rerun of the same command skips the points it holds.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pedilab {

class Journal {
 public:
  // Opens (creating or resuming) the journal; throws std::runtime_error if it belongs to another
  // experiment or column set. A trailing partial line (a write cut short) is dropped.
  Journal(const std::filesystem::path& path, const std::string& fingerprint,
          const std::vector<std::string>& header);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Finished points: key -> the row's cells.
  const std::map<std::string, std::vector<std::string>>& done() const { return done_; }

  // Appends one finished point (cells already formatted, no commas or newlines in them).
  void append(const std::string& key, const std::vector<std::string>& cells);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::map<std::string, std::vector<std::string>> done_;
};

std::string fingerprint_of(const std::string& text);  // FNV-1a 64, hex

}  // namespace pedilab
