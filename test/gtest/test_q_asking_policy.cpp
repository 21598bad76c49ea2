// gtest of the asking policy (asking_policy.h): the streak, cool-downs and the outstanding
// question, repeat cool-downs, the triggers and their thresholds, the stopping rule, and what the
// episodic memory and a changing look hold back.
#include <gtest/gtest.h>

#include <string>

#include "bala/q_learner/asking_policy.h"
#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

TEST(AskingPolicy, StreakCooldownAndOutstanding) {
  AskingSettings s;
  s.ask_after_frames = 3;
  s.cooldown_s = 2.0;
  AskingPolicy policy(s);
  PolicyFrame f;
  f.window_ready = true;
  f.novelty = 0.9f;  // novel every frame
  f.now_s = 0.0;
  EXPECT_FALSE(policy.step(f).ask);
  f.now_s = 0.1;
  EXPECT_FALSE(policy.step(f).ask);
  f.now_s = 0.2;
  EXPECT_TRUE(policy.step(f).ask) << "third frame in a row";
  f.question_outstanding = true;
  for (int i = 0; i < 5; ++i) {
    f.now_s += 0.1;
    const PolicyDecision d = policy.step(f);
    EXPECT_FALSE(d.ask);
    EXPECT_EQ(d.waiting, Waiting::kAnswer);
  }
  f.question_outstanding = false;
  policy.questionResolved(f.now_s);
  const double resolved = f.now_s;
  int asked_at = -1;
  for (int i = 1; i <= 40 && asked_at < 0; ++i) {
    f.now_s = resolved + 0.1 * i;
    const PolicyDecision d = policy.step(f);
    if (d.ask) {
      asked_at = i;
    } else if (f.now_s < resolved + s.cooldown_s) {
      EXPECT_EQ(d.waiting, Waiting::kCooldown);
    }
  }
  EXPECT_GE(asked_at * 0.1, s.cooldown_s - 1e-9) << "never within the cool-down";
  EXPECT_LE(asked_at * 0.1, s.cooldown_s + 0.1 + 1e-9) << "a lasting doubt is asked right after it";
  f.window_ready = false;
  EXPECT_EQ(policy.step(f).waiting, Waiting::kWindow);
}

TEST(AskingPolicy, NoRepeatedQuestionAboutAJustConfirmedScene) {
  AskingSettings s;
  s.ask_after_frames = 1;
  s.cooldown_s = 0.0;
  s.repeat_cooldown_s = 10.0;
  AskingPolicy policy(s);
  PolicyFrame f;
  f.window_ready = true;
  f.top = 0;
  f.top_score = 0.4f;  // uncertain: below the decision threshold
  f.now_s = 1.0;
  ASSERT_TRUE(policy.step(f).ask);
  policy.questionResolved(f.now_s);
  policy.noteConfirmed(0, f.now_s);
  f.now_s = 2.0;
  EXPECT_FALSE(policy.step(f).ask) << "the human just said it is scene 0";
  f.top = 1;
  EXPECT_TRUE(policy.step(f).ask) << "another scene on top is a new doubt";
  f.top = 0;
  f.novelty = 0.9f;
  EXPECT_TRUE(policy.step(f).ask) << "novelty still asks, also about a look closest to scene 0";
  f.novelty = 0.0f;
  f.now_s = 11.5;
  EXPECT_TRUE(policy.step(f).ask) << "after repeat_cooldown_s the doubt is asked again";
  policy.noteConfirmed(0, f.now_s);
  policy.scenesChanged();
  EXPECT_TRUE(policy.step(f).ask) << "columns changed: the confirmation is forgotten";
}

TEST(AskingPolicy, TheStreakNeedsOneBestScene) {
  AskingSettings s;
  s.ask_after_frames = 3;
  AskingPolicy policy(s);
  PolicyFrame f;
  f.window_ready = true;
  f.top_score = 0.3f;  // uncertain every frame
  for (int i = 0; i < 12; ++i) {  // the best scene alternates: the stream is between scenes
    f.now_s = 0.1 * i;
    f.top = i % 2;
    EXPECT_FALSE(policy.step(f).ask) << "frame " << i;
  }
  f.top = 1;
  f.now_s += 0.1;
  EXPECT_FALSE(policy.step(f).ask) << "second frame with scene 1 on top";
  f.now_s += 0.1;
  EXPECT_TRUE(policy.step(f).ask) << "third frame with scene 1 on top";

  s.same_top_streak = false;  // the earlier rule: any trigger counts, whichever scene is on top
  AskingPolicy any_top(s);
  int asked = -1;
  for (int i = 0; i < 12 && asked < 0; ++i) {
    f.now_s = 0.1 * i;
    f.top = i % 2;
    if (any_top.step(f).ask) asked = i;
  }
  EXPECT_EQ(asked, 2);
}

TEST(AskingPolicy, AnUnansweredQuestionCoolsDownLonger) {
  AskingSettings s;
  s.ask_after_frames = 1;
  s.cooldown_s = 2.0;
  s.unanswered_cooldown_s = 6.0;
  AskingPolicy policy(s);
  PolicyFrame f;
  f.window_ready = true;
  f.novelty = 0.9f;
  auto first_ask_after = [&](double resolved) {
    for (int i = 1; i <= 100; ++i) {
      f.now_s = resolved + 0.1 * i;
      if (policy.step(f).ask) return 0.1 * i;
    }
    return -1.0;
  };
  policy.questionResolved(0.0, true);
  EXPECT_NEAR(first_ask_after(0.0), 2.0, 0.1 + 1e-9) << "answered: cooldown_s";
  policy.questionResolved(10.0, false);
  EXPECT_NEAR(first_ask_after(10.0), 6.0, 0.1 + 1e-9) << "not answered: unanswered_cooldown_s";
}

// A frame ready for a question whose best scene (column 0) scores top_score with this margin.
PolicyFrame readyFrame(float top_score, float margin, bool top_stable) {
  PolicyFrame f;
  f.window_ready = true;
  f.top = 0;
  f.top_score = top_score;
  f.margin = margin;
  f.top_stable = top_stable;
  return f;
}

TEST(AskingPolicy, TriggersFollowTheThresholds) {
  AskingPolicy policy;
  PolicyFrame f = readyFrame(0.8f, 0.5f, true);
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "confident and stable: stop asking";
  f.top_stable = false;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kConfirm);
  f.margin = 0.05f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain);
  f.margin = 0.5f;
  f.top_score = 0.4f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain);
  f.novelty = 0.6f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNovel);
  f.novelty = 0.1f;
  f.top = -1;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "no scenes and not novel";
}

// A "what is it?" whose answer names a stable scene X leaves X stable: the learner claimed nothing
// about X.
TEST(AskingPolicy, ANoveltyQuestionNamingAStableSceneKeepsItStable) {
  QLearnerCore core(testSettings());
  openOrFail(&core, "");
  double now = 0.0;
  labelScene(&core, "wipe_table", &now);
  labelScene(&core, "do_nothing", &now);
  now += 15.0;  // a question asked while do_nothing was new has expired ...
  core.tick(now);
  now += 10.0;  // ... and its unanswered cool-down has passed
  FrameDecision d = feed(&core, frameOf(kScenes.at("wipe_table")), 40, &now);
  ASSERT_TRUE(d.question.has_value()) << "decision '" << d.decision << "' trigger " << questionKindName(d.trigger)
                                      << " waiting " << static_cast<int>(d.waiting) << " novelty " << d.novelty.score
                                      << " conf " << (d.confidences.empty() ? -1.f : d.confidences[0]);
  ASSERT_EQ(d.question->proposed_scene, "wipe_table");
  ASSERT_TRUE(core.answer(teacherAnswer(*d.question, "wipe_table"), {}, now).ok);
  auto stable = [&](const std::string& name) {
    for (const SceneSummary& scene : core.scenes())
      if (scene.name == name) return scene.stable;
    return false;
  };
  ASSERT_TRUE(stable("wipe_table")) << "one confident YES (stable_after_yes 1)";
  now += 15.0;
  d = feed(&core, frameOf(kScenes.at("open_door")), 40, &now);  // words no scene knows
  ASSERT_TRUE(d.question.has_value());
  ASSERT_EQ(d.question->kind, QuestionKind::kNovel);
  ASSERT_TRUE(core.answer(teacherAnswer(*d.question, "wipe_table"), {}, now).ok);
  EXPECT_TRUE(stable("wipe_table"));
}

TEST(AskingPolicy, StoppingRuleNeedsConsecutiveConfidentYes) {
  AskingSettings s;
  s.stable_after_yes = 2;
  s.stable_confidence = 0.6f;
  AskingPolicy policy(s);
  SceneRecord scene;
  policy.recordYes(&scene, 0.9f);
  EXPECT_FALSE(scene.stable);
  policy.recordYes(&scene, 0.5f);  // a YES at low confidence neither counts nor breaks the run
  EXPECT_EQ(scene.consecutive_yes, 1u);
  EXPECT_FALSE(scene.stable);
  policy.recordMiss(&scene);  // a NO breaks it
  EXPECT_EQ(scene.consecutive_yes, 0u);
  policy.recordYes(&scene, 0.9f);
  policy.recordYes(&scene, 0.7f);
  EXPECT_TRUE(scene.stable);
  policy.recordNo(&scene, 0.4f);  // NO to an unsure proposal: still stable
  EXPECT_TRUE(scene.stable);
  policy.recordNo(&scene, 0.8f);  // NO to a confident proposal: not any more
  EXPECT_FALSE(scene.stable);
  EXPECT_EQ(scene.consecutive_yes, 0u);
}

TEST(AskingPolicy, ARememberedBestSceneIsDoubtedOnlyBelowTheRememberedThreshold) {
  AskingSettings settings;
  settings.remembered_decision_threshold = 0.4f;
  AskingPolicy policy(settings);
  PolicyFrame f = readyFrame(0.45f, 0.3f, true);
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain) << "not remembered: decision_threshold 0.5 holds";
  f.top_remembered = true;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "remembered as the best scene: 0.4 is enough";
  f.top_score = 0.35f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain);
  f.top_score = 0.45f;
  f.margin = 0.1f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain) << "the margin still holds";
  settings.remembered_decision_threshold = 0.7f;
  policy.configure(settings);
  f.margin = 0.3f;
  f.top_score = 0.6f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "a higher remembered threshold never raises the bar";
  EXPECT_FLOAT_EQ(policy.decisionThreshold(true), 0.5f);
}

// "This looks new" waits while the look keeps changing (max_look_drift): a new scene is asked
// about once its verb vector holds still; proposals and the rule off are as before.
TEST(AskingPolicy, ANovelLookIsAskedAboutOnceItHoldsStill) {
  AskingSettings settings;
  settings.max_look_drift = 0.3f;
  AskingPolicy policy(settings);
  PolicyFrame f = readyFrame(0.2f, 0.1f, false);
  f.novelty = 0.9f;
  f.look_drift = 0.5f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "new but changing: a person moving between scenes";
  f.look_drift = 0.3f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNovel) << "at the limit: holds still";
  f.look_drift = -1.0f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNovel) << "no drift measured (no verb vectors): asked as before";
  f.novelty = 0.0f;
  f.look_drift = 0.9f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kUncertain) << "only \"this looks new\" waits";
  f.novelty = 0.9f;
  settings.max_look_drift = 2.0f;
  policy.configure(settings);
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNovel) << "off: the rule before";
}

// A run of "this looks new" frames restarts when the closest known scene changes, as a run of
// doubts about a best scene that keeps changing does (same_top_streak).
TEST(AskingPolicy, ARunOfNovelFramesNeedsOneClosestScene) {
  AskingSettings settings;
  settings.ask_after_frames = 4;
  AskingPolicy novel(settings);
  PolicyFrame f = readyFrame(0.2f, 0.1f, false);
  f.novelty = 0.9f;
  for (int i = 0; i < 12; ++i) {
    f.now_s = 0.1 * i;
    f.top = i % 2;  // the closest scene alternates
    EXPECT_FALSE(novel.step(f).ask) << i;
  }
  f.top = 0;  // the last frame's was 1
  for (int i = 1; i <= settings.ask_after_frames; ++i) {
    f.now_s += 0.1;
    EXPECT_EQ(novel.step(f).ask, i == settings.ask_after_frames) << "frame " << i << " with one closest scene";
  }
  AskingPolicy policy;  // uncertain frames whose best scene alternates never ask
  f = readyFrame(0.45f, 0.05f, false);
  for (int i = 0; i < 100; ++i) {
    f.now_s = 0.1 * i;
    f.top = i % 2;
    EXPECT_FALSE(policy.step(f).ask) << i;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
