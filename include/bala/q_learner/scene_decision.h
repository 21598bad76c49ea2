// The decision of one frame from its averaged scores (doc/decision_rule.md, steps 2 and 5):
// the ranking of the scenes, the best one's lead over the second, and whether it is decided.
#pragma once

#include <cstddef>
#include <vector>

#include "bala/q_learner/asking_policy.h"

namespace bala {

struct SceneRanking {
  std::vector<std::size_t> order;  // columns by score, best first (ties: lower column first)
  int top = -1;                    // the best column, -1 without scenes
  float top_score = 0.0f;
  float margin = 0.0f;  // top score - second score (the top score when there is one scene)
};

SceneRanking rankScenes(const std::vector<float>& scores);

// The decided column, or -1 (none): the best scene scores at least threshold, leads the second
// by at least decision_margin, and the novelty is below novelty_threshold.
int decide(const SceneRanking& ranking, float novelty, float threshold, const AskingSettings& settings);

}  // namespace bala
