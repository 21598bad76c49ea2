// gtest of the score average (score_average.h): the mean of the last frames' scores, the
// history's length, and a fresh start when the number of scenes changes or on clear().
#include <gtest/gtest.h>

#include <vector>

#include "bala/q_learner/score_average.h"

using namespace bala;

namespace {

TEST(ScoreAverage, TheFirstFrameIsItsOwnScores) {
  ScoreAverage average(3);
  const std::vector<float> raw = {0.3f, 0.7f};
  EXPECT_EQ(average.add(raw), raw);
  EXPECT_EQ(average.frames(), 1u);
}

TEST(ScoreAverage, MeansTheLastFramesOnly) {
  ScoreAverage average(2);
  average.add({1.0f, 0.0f});
  std::vector<float> mean = average.add({0.0f, 0.5f});
  EXPECT_FLOAT_EQ(mean[0], 0.5f);
  EXPECT_FLOAT_EQ(mean[1], 0.25f);
  mean = average.add({0.0f, 1.0f});  // the first frame has left the history
  EXPECT_FLOAT_EQ(mean[0], 0.0f);
  EXPECT_FLOAT_EQ(mean[1], 0.75f);
  EXPECT_EQ(average.frames(), 2u);
}

TEST(ScoreAverage, AtMostOneFrameIsKeptBelowOne) {
  for (int frames : {1, 0, -3}) {
    ScoreAverage average(frames);
    average.add({1.0f});
    EXPECT_EQ(average.add({0.2f}), std::vector<float>{0.2f}) << frames;
    EXPECT_EQ(average.frames(), 1u);
  }
}

TEST(ScoreAverage, StartsOverWhenTheScenesChangeOrOnClear) {
  ScoreAverage average(5);
  average.add({1.0f});
  average.add({1.0f});
  const std::vector<float> two = {0.2f, 0.4f};
  EXPECT_EQ(average.add(two), two) << "a new scene: the old scores no longer compare";
  EXPECT_EQ(average.frames(), 1u);
  average.clear();
  EXPECT_EQ(average.frames(), 0u);
  EXPECT_EQ(average.add({0.6f, 0.0f}), (std::vector<float>{0.6f, 0.0f}));
  EXPECT_EQ(average.add({}), std::vector<float>{}) << "no scenes";
}

TEST(ScoreAverage, SetFramesTakesEffectOnTheNextFrame) {
  ScoreAverage average(4);
  for (int i = 0; i < 4; ++i) average.add({static_cast<float>(i)});
  EXPECT_EQ(average.frames(), 4u);
  average.setFrames(2);
  EXPECT_EQ(average.frames(), 4u);
  EXPECT_FLOAT_EQ(average.add({4.0f})[0], 3.5f);  // frames 3 and 4
  EXPECT_EQ(average.frames(), 2u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
