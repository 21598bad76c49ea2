// How much the look changed (doc/decision_rule.md, step 6: a novel look is asked about once it
// holds still): the cosine distance 1 - cos(v_t, v_{t-frames}) between the newest unit verb
// vector and the one `frames` frames earlier.
#pragma once

#include <deque>

#include "bala/q_learner/episodic_memory.h"

namespace bala {

// vectors: the recent frames' unit verb vectors, newest last (empty: that frame had none).
// -1 when there are not frames + 1 of them, either is empty, or their lengths differ.
float lookDrift(const std::deque<EpisodicMemory::Vector>& vectors, int frames);

}  // namespace bala
