// gtest of the memory match (memory_match.h): the distance to the nearest remembered verb vector
// of any scene, its scene, and when the frame counts as remembered as the best scene.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bala/q_learner/memory_match.h"

using namespace bala;

namespace {

EpisodicMemory::Vector unit(std::vector<float> v) {
  EXPECT_TRUE(EpisodicMemory::normalise(&v));
  return v;
}

EpisodicMemory twoScenes() {
  EpisodicMemory memory;
  memory.addColumn();
  memory.addColumn();
  memory.exemplars(0).push_back(unit({1.0f, 0.0f, 0.0f}));
  memory.exemplars(1).push_back(unit({0.0f, 1.0f, 0.0f}));
  memory.exemplars(1).push_back(unit({0.0f, 0.0f, 1.0f}));
  return memory;
}

TEST(MemoryMatch, FindsTheNearestVectorOfAnyScene) {
  const MemoryMatch match = matchMemory(twoScenes(), unit({0.1f, 0.0f, 1.0f}));
  EXPECT_EQ(match.column, 1u);
  EXPECT_NEAR(match.distance, 1.0f - 1.0f / std::sqrt(1.01f), 1e-6);
  EXPECT_FLOAT_EQ(matchMemory(twoScenes(), unit({1.0f, 0.0f, 0.0f})).distance, 0.0f);
}

TEST(MemoryMatch, NoVectorOrNothingRememberedIsNoMatch) {
  const MemoryMatch none = matchMemory(twoScenes(), {});
  EXPECT_EQ(none.distance, -1.0f);
  EXPECT_EQ(none.column, EpisodicMemory::kNotStored);
  EpisodicMemory empty;
  empty.addColumn();
  EXPECT_EQ(matchMemory(empty, unit({1.0f, 0.0f})).distance, -1.0f);
  EXPECT_FALSE(none.remembersAs(0, 1.0f));
}

TEST(MemoryMatch, AVectorOfAnotherLengthIsFarFromEverything) {
  const MemoryMatch match = matchMemory(twoScenes(), unit({1.0f, 0.0f}));
  EXPECT_FLOAT_EQ(match.distance, 3.0f);  // 1 - (-2): no exemplar of its length
  EXPECT_EQ(match.column, EpisodicMemory::kNotStored);
  EXPECT_FALSE(match.remembersAs(0, 0.1f));
}

TEST(MemoryMatch, RememberedAsTheBestSceneOnlyWithinMemoryNearOfOneOfItsVectors) {
  const MemoryMatch match = matchMemory(twoScenes(), unit({0.0f, 1.0f, 0.1f}));  // distance about 0.005
  EXPECT_TRUE(match.remembersAs(1, 0.1f));
  EXPECT_FALSE(match.remembersAs(0, 0.1f)) << "the nearest vector is another scene's";
  EXPECT_FALSE(match.remembersAs(-1, 0.1f)) << "no scenes";
  EXPECT_FALSE(match.remembersAs(1, 0.001f)) << "farther than memory_near";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
