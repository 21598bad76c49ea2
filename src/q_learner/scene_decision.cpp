#include "bala/q_learner/scene_decision.h"

#include <algorithm>
#include <numeric>

namespace bala {

SceneRanking rankScenes(const std::vector<float>& scores) {
  SceneRanking ranking;
  ranking.order.resize(scores.size());
  std::iota(ranking.order.begin(), ranking.order.end(), 0);
  std::stable_sort(ranking.order.begin(), ranking.order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  if (ranking.order.empty()) return ranking;
  ranking.top = static_cast<int>(ranking.order[0]);
  ranking.top_score = scores[ranking.order[0]];
  ranking.margin = ranking.order.size() >= 2 ? ranking.top_score - scores[ranking.order[1]] : ranking.top_score;
  return ranking;
}

int decide(const SceneRanking& ranking, float novelty, float threshold, const AskingSettings& settings) {
  const bool decided = ranking.top >= 0 && ranking.top_score >= threshold &&
                       ranking.margin >= settings.decision_margin && novelty < settings.novelty_threshold;
  return decided ? ranking.top : -1;
}

}  // namespace bala
