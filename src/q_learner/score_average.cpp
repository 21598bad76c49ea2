#include "bala/q_learner/score_average.h"

#include <algorithm>

namespace bala {

std::vector<float> ScoreAverage::add(const std::vector<float>& raw) {
  if (!history_.empty() && history_.back().size() != raw.size()) history_.clear();  // the scenes changed
  history_.push_back(raw);
  while (static_cast<int>(history_.size()) > std::max(1, frames_)) history_.pop_front();
  if (history_.size() == 1) return raw;
  std::vector<float> mean(raw.size(), 0.0f);
  for (const std::vector<float>& frame : history_)
    for (std::size_t c = 0; c < raw.size(); ++c) mean[c] += frame[c];
  for (float& value : mean) value /= static_cast<float>(history_.size());
  return mean;
}

}  // namespace bala
