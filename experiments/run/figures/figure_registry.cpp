#include "experiments/run/figures/figure_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/source_entry.hpp"

namespace pedilab {

// Generated from the files experiments/run/figures/<stage>/<key>_figure.cpp (experiments/CMakeLists.txt).
std::vector<SourceEntry<FigureEntry>> figure_sources();

namespace {

constexpr std::string_view kFileSuffix = "_figure";

std::string key_of_file(std::string_view stem) {
  if (stem.size() <= kFileSuffix.size() || !stem.ends_with(kFileSuffix)) {
    throw std::logic_error(fmt::format("experiments/run/figures: {}.cpp: a figure's file is named <key>_figure.cpp", stem));
  }
  return std::string(stem.substr(0, stem.size() - kFileSuffix.size()));
}

std::string stage_of_folder(std::string folder) {
  std::replace(folder.begin(), folder.end(), '_', '-');
  return folder;
}

FigureEntry entry_of(const SourceEntry<FigureEntry>& source) {
  const std::string key = key_of_file(source.stem);
  const std::string stage = stage_of_folder(source.folder);
  if (!source.make) return {key, "", stage, {}};
  FigureEntry entry = source.make();
  if (entry.key != key || entry.stage != stage || !entry.make) {
    throw std::logic_error(fmt::format("experiments/run/figures/{}/{}.cpp: its entry says key '{}', stage '{}'{}; the "
                                       "file's place says key '{}', stage '{}'",
                                       source.folder, source.stem, entry.key, entry.stage,
                                       entry.make ? "" : " and has no maker", key, stage));
  }
  return entry;
}

}  // namespace

const std::vector<FigureEntry>& figure_entries() {
  static const std::vector<FigureEntry> entries = [] {
    std::vector<FigureEntry> e;
    for (const SourceEntry<FigureEntry>& source : figure_sources()) e.push_back(entry_of(source));
    std::sort(e.begin(), e.end(), [](const FigureEntry& a, const FigureEntry& b) { return PaperFigureOrder{}(a.key, b.key); });
    return e;
  }();
  return entries;
}

const FigureEntry* figure_entry(std::string_view key) {
  for (const FigureEntry& f : figure_entries()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

PlanRun plan_case(const FigureContext& context, const std::string& planner, const Scenario& scenario) {
  const Planner& p = context.evaluation->variant_planner(planner);
  auto workspace = p.make_workspace();
  return run_plan(planner, p, *workspace, scenario);
}

}  // namespace pedilab
