#include "bala/q_learner/episodic_memory.h"

#include <algorithm>
#include <cmath>

namespace bala {

float EpisodicMemory::dot(const Vector& a, const Vector& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += static_cast<double>(a[i]) * b[i];
  return static_cast<float>(sum);
}

bool EpisodicMemory::normalise(Vector* v) {
  double norm2 = 0.0;
  for (float x : *v) {
    if (!std::isfinite(x)) return false;
    norm2 += static_cast<double>(x) * x;
  }
  if (v->empty() || !(norm2 > 0.0)) return false;
  const float scale = static_cast<float>(1.0 / std::sqrt(norm2));
  for (float& x : *v) x *= scale;
  return true;
}

void EpisodicMemory::removeColumn(std::size_t column) {
  if (column < scenes_.size()) scenes_.erase(scenes_.begin() + static_cast<std::ptrdiff_t>(column));
}

std::size_t EpisodicMemory::dim() const {
  for (const auto& scene : scenes_)
    if (!scene.empty()) return scene.front().size();
  return 0;
}

std::size_t EpisodicMemory::size() const {
  std::size_t n = 0;
  for (const auto& scene : scenes_) n += scene.size();
  return n;
}

float EpisodicMemory::nearest(const Vector& unit, std::size_t* column) const {
  float best = -2.0f;
  for (std::size_t c = 0; c < scenes_.size(); ++c)
    for (const Vector& e : scenes_[c]) {
      if (e.size() != unit.size()) continue;
      const float similarity = dot(e, unit);
      if (similarity > best) {
        best = similarity;
        if (column) *column = c;
      }
    }
  return best;
}

std::size_t EpisodicMemory::add(std::vector<Vector>* list, const Vector& unit, std::size_t capacity) {
  if (capacity == 0) return kNotStored;
  if (list->size() < capacity) {
    list->push_back(unit);
    return list->size() - 1;
  }
  std::size_t slot = 0;
  float best = -3.0f;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const float similarity = dot((*list)[i], unit);
    if (similarity > best) {
      best = similarity;
      slot = i;
    }
  }
  (*list)[slot] = unit;
  return slot;
}

}  // namespace bala
