#include "bala/q_learner/q_matrix.h"

#include <algorithm>
#include <cmath>

namespace bala {

void QMatrix::removeColumn(std::size_t column) {
  if (column >= columns_) return;
  for (std::vector<float>& row : rows_)
    if (row.size() > column) row.erase(row.begin() + static_cast<std::ptrdiff_t>(column));
  norm2_.erase(norm2_.begin() + static_cast<std::ptrdiff_t>(column));
  --columns_;
}

void QMatrix::clear() {
  row_of_.clear();
  rows_.clear();
  norm2_.clear();
  columns_ = 0;
}

bool QMatrix::ensureRow(std::uint32_t id) {
  if (row_of_.count(id)) return true;
  if (row_of_.size() >= max_rows_) return false;
  row_of_.emplace(id, static_cast<std::uint32_t>(rows_.size()));
  rows_.emplace_back();
  return true;
}

const std::vector<float>* QMatrix::rowOf(std::uint32_t id) const {
  const auto it = row_of_.find(id);
  return it == row_of_.end() ? nullptr : &rows_[it->second];
}

float QMatrix::value(std::uint32_t id, std::size_t column) const {
  const std::vector<float>* row = rowOf(id);
  return (row && column < row->size()) ? (*row)[column] : 0.0f;
}

bool QMatrix::set(std::uint32_t id, std::size_t column, float value) {
  if (column >= columns_ || !ensureRow(id)) return false;
  std::vector<float>& row = rows_[row_of_.at(id)];
  if (row.size() <= column) {
    if (value == 0.0f) return true;  // implicit zero already
    row.resize(columns_, 0.0f);
  }
  norm2_[column] = std::max(0.0, norm2_[column] + static_cast<double>(value) * value -
                                      static_cast<double>(row[column]) * row[column]);
  row[column] = value;
  return true;
}

std::vector<std::uint32_t> QMatrix::idsInColumn(std::size_t column) const {
  std::vector<std::uint32_t> ids;
  for (const auto& entry : row_of_) {
    const std::vector<float>& row = rows_[entry.second];
    if (column < row.size() && row[column] != 0.0f) ids.push_back(entry.first);
  }
  return ids;
}

float QMatrix::rowMax(std::uint32_t id) const {
  const std::vector<float>* row = rowOf(id);
  if (!row || row->empty()) return 0.0f;
  return *std::max_element(row->begin(), row->end());
}

double QMatrix::windowMass(const std::vector<ActiveState>& window) {
  double mass = 0.0;
  for (const ActiveState& state : window) mass += static_cast<double>(state.activation) * state.activation;
  return mass;
}

float QMatrix::score(double dot, double window_mass, double column_norm2) {
  if (window_mass <= 0.0 || column_norm2 <= 0.0) return 0.0f;
  return static_cast<float>(std::clamp(dot / std::sqrt(window_mass * column_norm2), 0.0, 1.0));
}

std::vector<float> QMatrix::scores(const std::vector<ActiveState>& window) const {
  std::vector<double> sums(columns_, 0.0);
  for (const ActiveState& state : window) {
    const std::vector<float>* row = rowOf(state.id);
    if (!row) continue;
    const std::size_t n = std::min(row->size(), columns_);
    for (std::size_t c = 0; c < n; ++c) sums[c] += static_cast<double>(state.activation) * (*row)[c];
  }
  const double mass = windowMass(window);
  std::vector<float> out(columns_, 0.0f);
  for (std::size_t c = 0; c < columns_; ++c) out[c] = score(sums[c], mass, norm2_[c]);
  return out;
}

}  // namespace bala
