#pragma once
// The paper's figures an experiment file may ask for, as data: each one's key, the key of the
// values it sweeps (its case's `T: [...]` or `beta: [...]`; none for the others) and the stage
// whose machinery it draws from (built or the figure is skipped with it). The spec reader walks
// this table; the makers (experiments/run/figures/figure_registry.hpp) are registered under the
// same keys, which tests/run checks.

#include <array>
#include <string_view>

namespace pedilab {

struct FigureKind {
  std::string_view key;
  std::string_view sweep_key;  // empty: the figure draws one case
  std::string_view stage;      // "lipm" or "whole-body"
};

inline constexpr std::array<FigureKind, 7> kFigureKinds = {{
    {"fig6", "", "lipm"},
    {"fig7", "", "whole-body"},
    {"fig10", "T", "whole-body"},
    {"fig12", "", "lipm"},
    {"fig14", "", "whole-body"},
    {"fig15", "", "whole-body"},
    {"fig16", "beta", "lipm"},
}};

// The kind of `key`, or nullptr for a key no figure has.
inline const FigureKind* figure_kind(std::string_view key) {
  for (const FigureKind& f : kFigureKinds) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

}  // namespace pedilab
