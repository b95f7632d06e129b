#include "experiments/run/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "core/csv/csv.hpp"
#include "experiments/run/version.hpp"

namespace pedilab {

namespace {

constexpr const char* kFirst = "# pedilab journal ";
constexpr const char* kInput = "# input";
constexpr const char* kRestart = "rerun with --restart to discard them, or use another --out";

void write_all(int fd, const std::string& data, const std::filesystem::path& path) {
  // One write() for the whole line: appends of a regular file are not interleaved or torn by a
  // signal on Linux; a short write (disk full) is reported.
  const ssize_t n = ::write(fd, data.data(), data.size());
  if (n != static_cast<ssize_t>(data.size())) {
    throw std::runtime_error(fmt::format("{}: cannot append: {}", path.string(), std::strerror(errno)));
  }
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  std::string content((std::istreambuf_iterator<char>(in)), {});
  if (in.bad()) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
  return content;
}

// What differs between the inputs a journal was written with and this run's: one clause naming
// the changed file (or program), for the refusal.
std::string what_changed(const std::vector<JournalInput>& before, const std::vector<JournalInput>& now) {
  const auto find = [](const std::vector<JournalInput>& list, const JournalInput& wanted) -> const JournalInput* {
    for (const JournalInput& i : list) {
      if (i.kind == wanted.kind && i.name == wanted.name) return &i;
    }
    return nullptr;
  };
  const auto of_kind = [](const std::vector<JournalInput>& list, const std::string& kind) -> const JournalInput* {
    for (const JournalInput& i : list) {
      if (i.kind == kind) return &i;
    }
    return nullptr;
  };
  // Another experiment file altogether.
  if (const JournalInput* e = of_kind(now, "experiment")) {
    const JournalInput* old = of_kind(before, "experiment");
    if (!old) return "holds the results of another experiment (or of an older pedilab)";
    if (old->name != e->name) return fmt::format("holds the results of another experiment ({})", old->name);
  }
  for (const JournalInput& i : now) {
    if (i.name.empty()) continue;  // a bare fingerprint: nothing to name
    const JournalInput* old = find(before, i);
    if (old && old->fingerprint == i.fingerprint) continue;
    if (i.kind == "pedilab") {
      const JournalInput* was = of_kind(before, "pedilab");
      return fmt::format("was computed by another pedilab ({}; this is {})", was ? was->name : "unknown", i.name);
    }
    if (old) return fmt::format("{} changed since its rows were computed", i.name);
    return fmt::format("was computed without {} {}", i.kind, i.name);
  }
  for (const JournalInput& i : before) {
    if (!i.name.empty() && !find(now, i)) return fmt::format("was computed with {} {}, which this run does not read", i.kind, i.name);
  }
  return "holds the results of another experiment (or an edited file)";
}

}  // namespace

std::string fingerprint_of(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

JournalInput file_input(const std::string& kind, const std::filesystem::path& file) {
  return {kind, std::filesystem::absolute(file).lexically_normal().string(), fingerprint_of(read_all(file))};
}

JournalInput program_input() {
  const std::string name = fmt::format("pedilab {} commit {}", pedilab_version(), pedilab_commit());
  return {"pedilab", name, fingerprint_of(name)};
}

std::string describe_inputs(const std::vector<JournalInput>& inputs) {
  std::string out;
  for (const JournalInput& i : inputs) out += csv_record({kInput, i.kind, i.fingerprint, i.name});
  return out;
}

Journal::Journal(const std::filesystem::path& path, const std::string& fingerprint,
                 const std::vector<std::string>& header)
    : Journal(path, std::vector<JournalInput>{{"inputs", "", fingerprint}}, header) {}

Journal::Journal(const std::filesystem::path& path, const std::vector<JournalInput>& inputs,
                 const std::vector<std::string>& header)
    : path_(path) {
  const std::string first = kFirst + fingerprint_of(describe_inputs(inputs));
  std::vector<std::string> columns{"key"};
  columns.insert(columns.end(), header.begin(), header.end());
  std::string preamble = first + "\n";
  for (const JournalInput& i : inputs) {
    if (!i.name.empty()) preamble += csv_record({kInput, i.kind, i.fingerprint, i.name});
  }
  preamble += csv_record(columns);
  if (std::filesystem::exists(path)) {
    const std::string content = read_all(path);
    CsvRecords parsed = parse_csv(content);
    if (parsed.terminated_size < content.size()) std::filesystem::resize_file(path, parsed.terminated_size);
    parsed.records.resize(parsed.terminated);  // a cut-short line
    std::size_t at = 0;
    const auto& records = parsed.records;
    const bool same = !records.empty() && records[0].size() == 1 && records[0][0] == first;
    if (!same) {
      std::vector<JournalInput> before;
      for (at = 1; at < records.size() && !records[at].empty() && records[at][0] == kInput; ++at) {
        if (records[at].size() == 4) before.push_back({records[at][1], records[at][3], records[at][2]});
      }
      throw JournalMismatch(fmt::format("{}: {}; {}", path.string(), what_changed(before, inputs), kRestart));
    }
    for (at = 1; at < records.size() && !records[at].empty() && records[at][0] == kInput; ++at) {
    }
    if (at >= records.size() || records[at] != columns) {
      throw JournalMismatch(fmt::format("{}: its columns differ from this run's; {}", path.string(), kRestart));
    }
    for (++at; at < records.size(); ++at) {
      std::vector<std::string> cells = records[at];
      if (cells.size() != header.size() + 1) continue;  // cannot happen with whole-line appends
      const std::string key = cells.front();
      cells.erase(cells.begin());
      done_[key] = std::move(cells);
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  if (std::filesystem::file_size(path) == 0) write_all(fd_, preamble, path_);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const std::string& key, const std::vector<std::string>& cells) {
  std::vector<std::string> record{key};
  record.insert(record.end(), cells.begin(), cells.end());
  write_all(fd_, csv_record(record), path_);
  done_[key] = cells;
}

}  // namespace pedilab
