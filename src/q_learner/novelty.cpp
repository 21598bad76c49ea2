#include "bala/q_learner/novelty.h"

#include <algorithm>

namespace bala {

void NoveltyMonitor::configure(const NoveltySettings& settings) {
  settings_ = settings;
  while (static_cast<int>(history_.size()) > std::max(1, settings_.history_frames)) history_.pop_front();
}

float NoveltyMonitor::unknownMass(const QMatrix& q, const std::vector<ActiveState>& window) const {
  double mass = 0.0, unknown = 0.0;
  const float level = std::max(settings_.familiar_level, 1e-6f);
  for (const ActiveState& state : window) {
    mass += state.activation;
    const float known = q.rowMax(state.id);  // familiarity to any scene
    const float familiarity = std::clamp(known / level, 0.0f, 1.0f);
    unknown += state.activation * (1.0f - familiarity);
  }
  return mass > 0.0 ? static_cast<float>(unknown / mass) : 0.0f;
}

float NoveltyMonitor::instability() const {
  const std::size_t n = history_.size();
  if (n < 3 || history_.back().empty()) return 0.0f;
  int flips = 0, compared = 0;
  auto top = [](const std::vector<float>& s) {
    return static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
  };
  for (std::size_t t = 1; t < n; ++t) {
    const bool any = *std::max_element(history_[t].begin(), history_[t].end()) > 0.0f;
    const bool any_before = *std::max_element(history_[t - 1].begin(), history_[t - 1].end()) > 0.0f;
    if (!any || !any_before) continue;
    ++compared;
    if (top(history_[t]) != top(history_[t - 1])) ++flips;
  }
  const float flip_rate = compared > 0 ? static_cast<float>(flips) / compared : 0.0f;
  return std::min(1.0f, flip_rate / std::max(settings_.flip_rate_ref, 1e-6f));
}

float NoveltyMonitor::farFromMemory(float memory_distance) const {
  if (!(memory_distance >= 0.0f)) return -1.0f;
  const float span = std::max(settings_.memory_far - settings_.memory_near, 1e-6f);
  return std::clamp((memory_distance - settings_.memory_near) / span, 0.0f, 1.0f);
}

NoveltyParts NoveltyMonitor::update(const QMatrix& q, const std::vector<ActiveState>& window,
                                    const std::vector<float>& scores, float memory_distance) {
  if (!history_.empty() && history_.back().size() != scores.size()) history_.clear();  // columns changed
  history_.push_back(scores);
  while (static_cast<int>(history_.size()) > std::max(1, settings_.history_frames)) history_.pop_front();

  NoveltyParts parts;
  const float best = scores.empty() ? 0.0f : *std::max_element(scores.begin(), scores.end());
  parts.unknown_mass = unknownMass(q, window);
  parts.low_score = 1.0f - std::clamp(best, 0.0f, 1.0f);
  parts.instability = instability();
  parts.far_from_memory = farFromMemory(memory_distance);
  parts.memory_distance = parts.far_from_memory >= 0.0f ? memory_distance : -1.0f;
  const float w_memory = parts.far_from_memory >= 0.0f ? settings_.weight_memory : 0.0f;
  const float total = settings_.weight_unknown + settings_.weight_low_score + settings_.weight_unstable + w_memory;
  if (total > 0.0f) {
    parts.score = (settings_.weight_unknown * parts.unknown_mass + settings_.weight_low_score * parts.low_score +
                   settings_.weight_unstable * parts.instability + w_memory * std::max(parts.far_from_memory, 0.0f)) /
                  total;
  }
  parts.score = std::clamp(parts.score, 0.0f, 1.0f);
  return parts;
}

}  // namespace bala
