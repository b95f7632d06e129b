#include "experiments/run/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::stringstream ss(line);
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string joined(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

void write_all(int fd, const std::string& data, const std::filesystem::path& path) {
  // One write() for the whole line: appends of a regular file are not interleaved or torn by a
  // signal on Linux; a short write (disk full) is reported.
  const ssize_t n = ::write(fd, data.data(), data.size());
  if (n != static_cast<ssize_t>(data.size())) {
    throw std::runtime_error(fmt::format("{}: cannot append: {}", path.string(), std::strerror(errno)));
  }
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

Journal::Journal(const std::filesystem::path& path, const std::string& fingerprint,
                 const std::vector<std::string>& header)
    : path_(path) {
  const std::string first = "# pedilab journal " + fingerprint;
  const std::string columns = "key," + joined(header);
  if (std::filesystem::exists(path)) {
    std::ifstream in(path);
    std::string content((std::istreambuf_iterator<char>(in)), {});
    const std::size_t complete = content.rfind('\n') == std::string::npos ? 0 : content.rfind('\n') + 1;
    if (complete < content.size()) std::filesystem::resize_file(path, complete);  // a cut-short line
    std::stringstream lines(content.substr(0, complete));
    std::string line;
    std::getline(lines, line);
    if (line != first) {
      throw std::runtime_error(fmt::format(
          "{}: holds the results of another experiment (or an edited file); use another --out",
          path.string()));
    }
    std::getline(lines, line);
    if (line != columns) throw std::runtime_error(fmt::format("{}: its columns differ from this run's", path.string()));
    while (std::getline(lines, line)) {
      auto cells = split(line);
      if (cells.size() != header.size() + 1) continue;  // cannot happen with whole-line appends
      const std::string key = cells.front();
      cells.erase(cells.begin());
      done_[key] = std::move(cells);
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  if (!std::filesystem::exists(path) || std::filesystem::file_size(path) == 0) {
    write_all(fd_, first + "\n" + columns + "\n", path_);
  }
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const std::string& key, const std::vector<std::string>& cells) {
  write_all(fd_, key + "," + joined(cells) + "\n", path_);
  done_[key] = cells;
}

}  // namespace pedilab
