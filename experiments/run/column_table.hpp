#pragma once
// A stage's columns as rows: (name, unit, meaning, getter). The one list from which the stage's
// columns(), the cells it writes for a point and columns.json all come, so that a column is added
// in one place and names, values and units cannot drift apart. The getter reads the cell from
// the stage's Source, the struct that holds what one point's measurement produced.

#include <cstddef>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "experiments/run/stage.hpp"

namespace pedilab {

// What a row's cells are, for the statistics of an ensemble of trials
// (experiments/run/stages/ensemble_columns.hpp): a number (its mean and interval), a word (its
// counts), or a trial's outcome (fell, stopped: the ensemble's fall rate stands for it).
enum class CellKind { Number, Word, TrialOutcome };

template <class Source>
class ColumnTable {
 public:
  using Getter = std::function<Cell(const Source&)>;

  // Every row's name starts with `prefix` ("lipm.", "drive_online.", ...).
  explicit ColumnTable(std::string prefix) : prefix_(std::move(prefix)) {}

  ColumnTable& add(std::string name, std::string unit, std::string meaning, Getter get,
                   CellKind kind = CellKind::Number) {
    rows_.push_back({{prefix_ + name, std::move(unit), std::move(meaning)}, std::move(get), kind});
    return *this;
  }
  ColumnTable& add_word(std::string name, std::string meaning, Getter get) {
    return add(std::move(name), "", std::move(meaning), std::move(get), CellKind::Word);
  }
  ColumnTable& add_outcome(std::string name, std::string unit, std::string meaning, Getter get) {
    return add(std::move(name), std::move(unit), std::move(meaning), std::move(get), CellKind::TrialOutcome);
  }

  std::vector<ColumnSpec> specs() const {
    std::vector<ColumnSpec> specs;
    for (const Row& r : rows_) specs.push_back(r.spec);
    return specs;
  }
  std::vector<CellKind> kinds() const {
    std::vector<CellKind> kinds;
    for (const Row& r : rows_) kinds.push_back(r.kind);
    return kinds;
  }

  // The position of the row named PREFIX + `name` among the cells (a failure's cell, written
  // without the rest). Throws std::logic_error for a name no row has: a bug.
  std::size_t index(std::string_view name) const {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (rows_[i].spec.name.size() == prefix_.size() + name.size() && rows_[i].spec.name.ends_with(name)) return i;
    }
    throw std::logic_error("ColumnTable: no column " + prefix_ + std::string(name));
  }

  // One cell per row, in the rows' order.
  void fill(const Source& source, std::span<Cell> cells) const {
    for (std::size_t i = 0; i < rows_.size(); ++i) cells[i] = rows_[i].get(source);
  }

 private:
  struct Row {
    ColumnSpec spec;
    Getter get;
    CellKind kind;
  };
  std::string prefix_;
  std::vector<Row> rows_;
};

}  // namespace pedilab
