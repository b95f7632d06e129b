#pragma once
// The resume journal of an experiment run (<out>/journal.csv): one line per finished point,
// appended with a single write() on an O_APPEND descriptor, so a killed run loses at most the
// points in flight and never a written row. Its first lines tie it to the run's inputs (every file
// it read and the pedilab that computed it, each with a fingerprint of its content) and to the
// result columns; a rerun of the same command skips the points it holds, and a rerun whose
// inputs changed is refused, naming what changed (no stale row is ever reused).
//
//   # pedilab journal <fingerprint of all inputs>
//   # input,<kind>,<fingerprint>,<name>       one per input (experiment, scenario, robot, model, pedilab)
//   key,<column>,...
//   <key>,<cell>,...                          one per finished point
// RFC 4180 throughout (core/csv/csv.hpp).

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pedilab {

// An input of a run: a file (name: its path) or the program itself (name: its version and commit).
struct JournalInput {
  std::string kind;
  std::string name;
  std::string fingerprint;
  bool operator==(const JournalInput&) const = default;
};

// A file as an input: its absolute path and the fingerprint of its content. Throws
// std::runtime_error if it cannot be read.
JournalInput file_input(const std::string& kind, const std::filesystem::path& file);
// The running pedilab: version and build commit.
JournalInput program_input();

// The journal in the folder belongs to other inputs or columns: refused (exit status 2), and the
// message names what changed.
class JournalMismatch : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Journal {
 public:
  // Opens (creating or resuming) the journal; throws JournalMismatch if it belongs to other inputs
  // or another column set. A trailing partial line (a write cut short) is dropped.
  Journal(const std::filesystem::path& path, const std::vector<JournalInput>& inputs,
          const std::vector<std::string>& header);
  // A journal tied to one fingerprint only (the robustness tables: their experiment's journal
  // names the inputs).
  Journal(const std::filesystem::path& path, const std::string& fingerprint,
          const std::vector<std::string>& header);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Finished points: key -> the row's cells.
  const std::map<std::string, std::vector<std::string>>& done() const { return done_; }

  // Appends one finished point (cells already formatted; quoted here where they must be).
  void append(const std::string& key, const std::vector<std::string>& cells);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::map<std::string, std::vector<std::string>> done_;
};

std::string fingerprint_of(const std::string& text);  // FNV-1a 64, hex

// One text standing for all the inputs (for fingerprints of tables derived from the same run).
std::string describe_inputs(const std::vector<JournalInput>& inputs);

}  // namespace pedilab
