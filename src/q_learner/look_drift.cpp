#include "bala/q_learner/look_drift.h"

#include <algorithm>

namespace bala {

float lookDrift(const std::deque<EpisodicMemory::Vector>& vectors, int frames) {
  if (frames < 0 || static_cast<int>(vectors.size()) <= frames || vectors.back().empty()) return -1.0f;
  const EpisodicMemory::Vector& now = vectors.back();
  const EpisodicMemory::Vector& before = vectors[vectors.size() - 1 - static_cast<std::size_t>(frames)];
  if (before.size() != now.size()) return -1.0f;
  return std::max(0.0f, 1.0f - EpisodicMemory::dot(now, before));
}

}  // namespace bala
