// gtest of the frame's decision (scene_decision.h): the ranking of the scenes and its ties, the
// best scene's margin, and each condition of the decision.
#include <gtest/gtest.h>

#include <vector>

#include "bala/q_learner/scene_decision.h"

using namespace bala;

namespace {

TEST(SceneDecision, RanksBestFirstWithTiesInColumnOrder) {
  const SceneRanking ranking = rankScenes({0.2f, 0.6f, 0.2f, 0.5f});
  EXPECT_EQ(ranking.order, (std::vector<std::size_t>{1, 3, 0, 2}));
  EXPECT_EQ(ranking.top, 1);
  EXPECT_FLOAT_EQ(ranking.top_score, 0.6f);
  EXPECT_FLOAT_EQ(ranking.margin, 0.6f - 0.5f);
}

TEST(SceneDecision, OneSceneLeadsByItsScoreAndNoSceneRanksNothing) {
  const SceneRanking one = rankScenes({0.7f});
  EXPECT_EQ(one.top, 0);
  EXPECT_FLOAT_EQ(one.margin, 0.7f);
  const SceneRanking none = rankScenes({});
  EXPECT_EQ(none.top, -1);
  EXPECT_TRUE(none.order.empty());
  EXPECT_EQ(none.top_score, 0.0f);
  EXPECT_EQ(none.margin, 0.0f);
  EXPECT_EQ(decide(none, 0.0f, 0.0f, AskingSettings()), -1);
}

TEST(SceneDecision, DecidesOnlyAConfidentLeadingFamiliarScene) {
  AskingSettings s;
  s.decision_margin = 0.15f;
  s.novelty_threshold = 0.4f;
  const SceneRanking ranking = rankScenes({0.3f, 0.8f});  // margin 0.5
  EXPECT_EQ(decide(ranking, 0.1f, 0.5f, s), 1);
  EXPECT_EQ(decide(ranking, 0.1f, 0.8f, s), 1) << "the threshold is reached";
  EXPECT_EQ(decide(ranking, 0.1f, 0.81f, s), -1) << "below the threshold";
  EXPECT_EQ(decide(ranking, 0.4f, 0.5f, s), -1) << "novel";
  EXPECT_EQ(decide(ranking, 0.39f, 0.5f, s), 1);
  EXPECT_EQ(decide(rankScenes({0.7f, 0.8f}), 0.1f, 0.5f, s), -1) << "a lead of 0.1 under decision_margin";
  s.decision_margin = 0.0f;
  EXPECT_EQ(decide(rankScenes({0.8f, 0.8f}), 0.1f, 0.5f, s), 0) << "a tie decides the lower column";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
