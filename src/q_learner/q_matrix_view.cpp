#include "bala/q_learner/q_matrix_view.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace bala {

bool parseRowOrder(const std::string& name, RowOrder* order) {
  if (name == "active") *order = RowOrder::kActiveFirst;
  else if (name == "strongest") *order = RowOrder::kStrongest;
  else return false;
  return true;
}

QMatrixRows selectRows(const QMatrix& q, const std::vector<ActiveState>& window, std::size_t max_rows, RowOrder order) {
  QMatrixRows rows;
  rows.columns = q.columns();
  std::unordered_map<std::uint32_t, float> activation;
  for (const ActiveState& state : window) activation[state.id] = std::max(activation[state.id], state.activation);

  std::vector<std::uint32_t> chosen;
  std::unordered_set<std::uint32_t> taken;
  auto by_value_then_id = [](const std::pair<std::uint32_t, float>& a, const std::pair<std::uint32_t, float>& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  };
  if (order == RowOrder::kActiveFirst) {
    std::vector<std::pair<std::uint32_t, float>> active(activation.begin(), activation.end());
    std::sort(active.begin(), active.end(), by_value_then_id);
    for (const auto& entry : active) {
      if (chosen.size() >= max_rows) break;
      chosen.push_back(entry.first);
      taken.insert(entry.first);
    }
  }
  if (chosen.size() < max_rows) {
    std::unordered_map<std::uint32_t, float> strength;  // largest stored value of each row
    q.forEachValue([&](std::uint32_t id, std::size_t, float value) {
      auto it = strength.find(id);
      if (it == strength.end()) strength.emplace(id, value);
      else it->second = std::max(it->second, value);
    });
    std::vector<std::pair<std::uint32_t, float>> strongest;
    for (const auto& entry : strength)
      if (!taken.count(entry.first)) strongest.push_back(entry);
    const std::size_t wanted = std::min(strongest.size(), max_rows - chosen.size());
    std::partial_sort(strongest.begin(), strongest.begin() + static_cast<std::ptrdiff_t>(wanted), strongest.end(),
                      by_value_then_id);
    for (std::size_t i = 0; i < wanted; ++i) chosen.push_back(strongest[i].first);
  }

  for (std::uint32_t id : chosen) {
    rows.ids.push_back(id);
    const auto it = activation.find(id);
    rows.activations.push_back(it == activation.end() ? 0.0f : it->second);
    for (std::size_t c = 0; c < rows.columns; ++c) rows.values.push_back(q.value(id, c));
  }
  return rows;
}

}  // namespace bala
