// The frame's verb vector against the episodic memory (doc/decision_rule.md, step 3): its cosine
// distance to the nearest remembered vector of any scene, and that vector's scene.
#pragma once

#include <cstddef>

#include "bala/q_learner/episodic_memory.h"

namespace bala {

struct MemoryMatch {
  float distance = -1.0f;  // 1 - the best cosine, at least 0; -1: no vector or nothing remembered
  std::size_t column = EpisodicMemory::kNotStored;  // the nearest vector's scene (kNotStored: none)

  // The frame is remembered as scene `top`: the nearest vector is top's, within memory_near.
  bool remembersAs(int top, float memory_near) const {
    return top >= 0 && distance >= 0.0f && distance <= memory_near && column == static_cast<std::size_t>(top);
  }
};

// unit: the frame's verb vector at unit length (empty: none).
MemoryMatch matchMemory(const EpisodicMemory& memory, const EpisodicMemory::Vector& unit);

}  // namespace bala
