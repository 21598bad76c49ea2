// gtest of the look drift (look_drift.h): the cosine distance of the newest verb vector to the
// one `frames` frames earlier, and the frames without one.
#include <gtest/gtest.h>

#include <deque>

#include "bala/q_learner/look_drift.h"

using namespace bala;

namespace {

using Vectors = std::deque<EpisodicMemory::Vector>;

TEST(LookDrift, ComparesTheNewestVectorWithTheOneFramesEarlier) {
  const Vectors vectors = {{1.0f, 0.0f}, {0.0f, 1.0f}, {0.6f, 0.8f}};
  EXPECT_NEAR(lookDrift(vectors, 2), 1.0f - 0.6f, 1e-6);
  EXPECT_NEAR(lookDrift(vectors, 1), 1.0f - 0.8f, 1e-6);
  EXPECT_FLOAT_EQ(lookDrift({{0.0f, 1.0f}, {0.0f, 1.0f}}, 1), 0.0f) << "a look that holds still";
  EXPECT_FLOAT_EQ(lookDrift({{-1.0f, 0.0f}, {1.0f, 0.0f}}, 1), 2.0f) << "the opposite look";
}

TEST(LookDrift, NoneWithoutBothVectors) {
  EXPECT_EQ(lookDrift({}, 1), -1.0f);
  EXPECT_EQ(lookDrift({{1.0f, 0.0f}, {1.0f, 0.0f}}, 2), -1.0f) << "not frames + 1 vectors yet";
  EXPECT_EQ(lookDrift({{1.0f, 0.0f}, {}}, 1), -1.0f) << "the newest frame has no vector";
  EXPECT_EQ(lookDrift({{}, {1.0f, 0.0f}}, 1), -1.0f) << "the earlier frame had none";
  EXPECT_EQ(lookDrift({{1.0f, 0.0f, 0.0f}, {1.0f, 0.0f}}, 1), -1.0f) << "lengths differ";
  EXPECT_EQ(lookDrift({{1.0f, 0.0f}}, -1), -1.0f);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
