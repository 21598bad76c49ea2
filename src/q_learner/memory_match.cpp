#include "bala/q_learner/memory_match.h"

#include <algorithm>

namespace bala {

MemoryMatch matchMemory(const EpisodicMemory& memory, const EpisodicMemory::Vector& unit) {
  MemoryMatch match;
  if (!unit.empty() && memory.size() > 0) match.distance = std::max(0.0f, 1.0f - memory.nearest(unit, &match.column));
  return match;
}

}  // namespace bala
