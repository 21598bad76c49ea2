// gtest of a synthetic session with the core (q_learner_core.h): two scenes learned from a simulated
// teacher in few interactions, then recognised without asking, a third one added, and an unlearned
// fourth one flagged as new.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

// The scenario at core level: learn wipe_table vs do_nothing from a simulated teacher,
// then recognise both without asking; a third scene is learned without losing the first two,
// and an unlearned fourth one is flagged as new and asked about (the paper's Fig. 8 and 9). Scenes
// last 10 s, as the stand-in's do (with the shipped 2.5 s streak and 3 s cool-down, a 6 s visit
// holds one question at most, and the scenes were not yet stable after six visits).
TEST(Session, LearnsTwoScenesInFewInteractionsThenStopsAskingAndFlagsANewOne) {
  QLearnerSettings settings;  // the shipped defaults
  QLearnerCore core(settings);
  openOrFail(&core, "");
  SyntheticStream stream(42);
  double now = 0.0;
  int questions = 0;
  std::vector<std::string> proposals;
  auto run = [&](const std::vector<std::string>& scenes, double seconds_each, int* correct, int* counted) {
    for (const std::string& scene : scenes) {
      for (int i = 0; i < static_cast<int>(seconds_each * 10); ++i) {
        now += 0.1;
        FrameDecision d;
        std::string reason;
        ASSERT_TRUE(core.observe(stream.next(scene), now, &d, &reason)) << reason;
        if (d.question) {
          ++questions;
          proposals.push_back(d.question->proposed_scene);
          ASSERT_TRUE(core.answer(teacherAnswer(*d.question, scene), {}, now).ok);
        }
        if (correct && i >= 15) {  // after the window has slid into the scene
          ++*counted;
          if (d.decision == scene) ++*correct;
        }
      }
    }
  };
  run({"do_nothing", "wipe_table", "do_nothing", "wipe_table", "do_nothing", "wipe_table"}, 10.0, nullptr, nullptr);
  const int learning_questions = questions;
  std::printf("session: wipe_table vs do_nothing learned with %d interactions\n", learning_questions);
  RecordProperty("learning_interactions", learning_questions);
  EXPECT_LE(learning_questions, 10) << "the issue's target: <= 10 interactions (the paper's Fig. 8 took 7)";
  ASSERT_TRUE(core.hasScene("wipe_table"));
  ASSERT_TRUE(core.hasScene("do_nothing"));
  for (const SceneSummary& s : core.scenes()) EXPECT_TRUE(s.stable) << s.name;
  int correct = 0, counted = 0;
  run({"wipe_table", "do_nothing", "wipe_table", "do_nothing", "wipe_table", "do_nothing"}, 10.0, &correct, &counted);
  EXPECT_EQ(questions, learning_questions) << "asked again after both scenes were stable";
  EXPECT_GE(correct, counted * 95 / 100) << correct << " of " << counted;

  const int before_door = questions;
  run({"open_door", "wipe_table", "open_door", "do_nothing", "open_door"}, 10.0, nullptr, nullptr);
  EXPECT_TRUE(core.hasScene("open_door"));
  EXPECT_LE(questions - before_door, 6);
  correct = counted = 0;
  const int before_check = questions;
  run({"wipe_table", "do_nothing", "open_door", "wipe_table"}, 10.0, &correct, &counted);
  EXPECT_GE(correct, counted * 95 / 100) << "learning open_door lost the first two: " << correct << "/" << counted;
  EXPECT_EQ(questions, before_check);

  // take_phone has not been learned: it is flagged as new and asked about.
  const int before_phone = questions;
  proposals.clear();
  FrameDecision d;
  std::string reason;
  float max_novelty = 0.0f;
  for (int i = 0; i < 60; ++i) {  // 6 s: the 2-s score average moves over, then the 2.5-s streak
    ASSERT_TRUE(core.observe(stream.next("take_phone"), now += 0.1, &d, &reason));
    if (i >= 10) max_novelty = std::max(max_novelty, d.novelty.score);
    if (d.question) {
      ++questions;
      proposals.push_back(d.question->proposed_scene);
      break;
    }
  }
  EXPECT_GT(max_novelty, settings.asking.novelty_threshold);
  ASSERT_EQ(questions, before_phone + 1) << "the unlearned scene was not asked about";
  EXPECT_EQ(proposals.front(), "") << "asked as a new scene";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
