// Which rows of the Q matrix a view shows (QMatrixView, the viz node's heat map): at most
// max_rows, either the latest window's states (strongest activation first) topped up with
// the strongest remaining rows, or only the strongest rows (largest value in any column).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bala/q_learner/q_matrix.h"

namespace bala {

enum class RowOrder { kActiveFirst, kStrongest };

// "active" or "strongest"; false for anything else.
bool parseRowOrder(const std::string& name, RowOrder* order);

struct QMatrixRows {
  std::vector<std::uint32_t> ids;
  std::vector<float> activations;  // in the window (0 when not in it), parallel to ids
  std::vector<float> values;       // row-major, ids.size() x columns
  std::size_t columns = 0;
};

// Ties are broken by the smaller id, so a view is deterministic.
QMatrixRows selectRows(const QMatrix& q, const std::vector<ActiveState>& window, std::size_t max_rows, RowOrder order);

}  // namespace bala
