// The dynamic Q matrix: rows are states (knowledge-graph node ids), columns are learned
// scenes. Sparse in rows (a row exists once its id has been seen) and growable in columns.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace bala {

// One entry of a window: a state id and its activation (already multiplied by its kind factor).
struct ActiveState {
  std::uint32_t id = 0;
  float activation = 0.0f;  // > 0
};

class QMatrix {
 public:
  // max_rows bounds memory against a flood of ids; past it, new ids get no row (they read as 0).
  explicit QMatrix(std::size_t max_rows = 1000000) : max_rows_(max_rows) {}

  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return row_of_.size(); }
  std::size_t maxRows() const { return max_rows_; }

  // Appends an all-zero column and returns its index.
  std::size_t addColumn() {
    norm2_.push_back(0.0);
    return columns_++;
  }
  // Removes column `column`; the columns after it shift down by one.
  void removeColumn(std::size_t column);
  // Removes every row and column.
  void clear();

  // Allocates a row for `id` if there is none and room is left. Returns whether a row exists.
  bool ensureRow(std::uint32_t id);
  bool hasRow(std::uint32_t id) const { return row_of_.count(id) != 0; }

  // Q value of (id, column); 0 for a state without a row or a column past the row's end.
  float value(std::uint32_t id, std::size_t column) const;
  // Sets a value, allocating the row when needed (values are kept as given; callers clamp).
  // Returns false when the row cannot be allocated (max_rows reached).
  bool set(std::uint32_t id, std::size_t column, float value);
  // Largest value of the row over all columns (0 without a row): "does any scene know this state".
  float rowMax(std::uint32_t id) const;

  // Per-column cosine between the window and the column:
  //   score[c] = sum_i a_i Q[i][c] / (|a| |Q[.][c]|)   (0 for an empty window or an all-zero column),
  // which compares the window's pattern with the column's and ignores their scales. States
  // without a row count in |a| (unknown states dilute every score).
  std::vector<float> scores(const std::vector<ActiveState>& window) const;
  // The two halves of one score, shared with the learner's pending changes: the window's part of
  // the denominator (sum_i a_i^2), and the score from the dot product sum_i a_i Q[i][c] with the
  // column's sum of squares (0 when the window or the column is empty).
  static double windowMass(const std::vector<ActiveState>& window);
  static float score(double dot, double window_mass, double column_norm2);
  // Sum of squares of column `column` (kept up to date by set()).
  double columnNorm2(std::size_t column) const { return column < norm2_.size() ? norm2_[column] : 0.0; }
  // Ids with a non-zero value in column `column`.
  std::vector<std::uint32_t> idsInColumn(std::size_t column) const;

  // Visits every stored non-zero value as (id, column, value); for persistence and tests.
  template <typename Visitor>
  void forEachValue(Visitor&& visit) const {
    for (const auto& entry : row_of_) {
      const std::vector<float>& row = rows_[entry.second];
      for (std::size_t c = 0; c < row.size(); ++c)
        if (row[c] != 0.0f) visit(entry.first, c, row[c]);
    }
  }

 private:
  const std::vector<float>* rowOf(std::uint32_t id) const;

  std::size_t max_rows_;
  std::size_t columns_ = 0;
  std::unordered_map<std::uint32_t, std::uint32_t> row_of_;  // state id -> index into rows_
  std::vector<std::vector<float>> rows_;                     // may be shorter than columns_ (zeros)
  std::vector<double> norm2_;                                // per column: sum of squared values
};

}  // namespace bala
