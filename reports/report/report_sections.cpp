#include "reports/report/report_sections.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/source_entry.hpp"

namespace pedilab {

// Generated from the files reports/sections/<name>_section.cpp (reports/CMakeLists.txt).
std::vector<SourceEntry<ReportSectionEntry>> report_section_sources();

const std::vector<ReportSectionEntry>& report_section_entries() {
  static const std::vector<ReportSectionEntry> entries = [] {
    std::vector<ReportSectionEntry> e;
    for (const SourceEntry<ReportSectionEntry>& source : report_section_sources()) {
      ReportSectionEntry entry = source.make();
      if (entry.name + "_section" != source.stem || !entry.make) {
        throw std::logic_error(fmt::format("reports/sections/{}.cpp: its entry is named '{}'{}; the file says '{}'",
                                           source.stem, entry.name, entry.make ? "" : " and makes nothing",
                                           std::string(source.stem).substr(0, std::string(source.stem).rfind('_'))));
      }
      e.push_back(std::move(entry));
    }
    std::sort(e.begin(), e.end(), [](const ReportSectionEntry& a, const ReportSectionEntry& b) {
      return a.rank != b.rank ? a.rank < b.rank : a.name < b.name;
    });
    return e;
  }();
  return entries;
}

}  // namespace pedilab
