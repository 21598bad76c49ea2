// gtest of the novelty monitor (novelty.h): the unknown mass, the instability of the
// confidences, and known versus unlearned scenes in the core.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bala/q_learner/novelty.h"
#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

TEST(Novelty, UnknownMassCountsStatesNoSceneKnows) {
  QMatrix m;
  m.addColumn();
  m.set(1, 0, 1.0f);
  m.set(2, 0, 0.1f);  // below familiar_level 0.25: 60 % familiar
  NoveltyMonitor monitor;
  EXPECT_NEAR(monitor.unknownMass(m, {{1, 1.0f}}), 0.0f, 1e-6);
  EXPECT_NEAR(monitor.unknownMass(m, {{3, 1.0f}}), 1.0f, 1e-6);
  EXPECT_NEAR(monitor.unknownMass(m, {{1, 1.0f}, {3, 1.0f}}), 0.5f, 1e-6);
  EXPECT_NEAR(monitor.unknownMass(m, {{2, 1.0f}}), 1.0f - 0.1f / 0.25f, 1e-6);
  m.addColumn();
  m.set(4, 1, 1.0f);  // known to the second scene only
  EXPECT_NEAR(monitor.unknownMass(m, {{1, 1.0f}, {4, 3.0f}}), 0.0f, 1e-6) << "known to some scene is known";
}

TEST(Novelty, OscillatingConfidencesAreUnstableARampIsNot) {
  QMatrix m;
  m.addColumn();
  m.addColumn();
  NoveltyMonitor oscillating, ramp;
  for (int t = 0; t < 10; ++t) {
    const float up = (t % 2) ? 0.6f : 0.3f;
    oscillating.update(m, {}, {up, 0.9f - up});
    const float r = 0.08f * t;
    ramp.update(m, {}, {r, 0.8f - r});  // sliding from one known scene to another: one crossing
  }
  EXPECT_GT(oscillating.instability(), 0.99f);
  EXPECT_LT(ramp.instability(), 0.5f);
}

TEST(Novelty, KnownScenesScoreLowAnUnlearnedSceneHigh) {
  QLearnerCore core(testSettings());
  OpenReport report;
  std::string error;
  ASSERT_TRUE(core.open("", &report, &error));
  SyntheticStream stream(7);
  double now = 0.0;
  FrameDecision d;
  std::string reason;
  ASSERT_TRUE(core.observe(stream.next("wipe_table"), now, &d, &reason));
  EXPECT_GT(d.novelty.score, 0.5f) << "nothing learned: everything is new";
  for (const std::string scene : {"wipe_table", "do_nothing", "open_door"}) {
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(core.observe(stream.next(scene), now += 0.1, &d, &reason));
    ASSERT_TRUE(core.label(scene, {}, now).ok);
  }
  auto mean_novelty = [&](const std::string& scene) {
    double sum = 0.0;
    for (int i = 0; i < 15; ++i) core.observe(stream.next(scene), now += 0.1, &d, &reason);  // slide in
    for (int i = 0; i < 20; ++i) {
      core.observe(stream.next(scene), now += 0.1, &d, &reason);
      sum += d.novelty.score;
    }
    return sum / 20.0;
  };
  const double wipe = mean_novelty("wipe_table");
  const double nothing = mean_novelty("do_nothing");
  const double phone = mean_novelty("take_phone");  // shares person, table with the learned scenes
  std::printf("novelty: mean %.2f on wipe_table, %.2f on do_nothing (learned), %.2f on take_phone (not learned)\n",
              wipe, nothing, phone);
  EXPECT_LT(wipe, 0.4);
  EXPECT_LT(nothing, 0.4);
  EXPECT_GT(phone, QLearnerSettings().asking.novelty_threshold);
  EXPECT_GT(phone, wipe + 0.2);
  EXPECT_GT(phone, nothing + 0.2);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
