// gtest of the update rule's cosine scores and prototype steps (q_learner_core.h): the stored
// pattern, score averaging over frames and empty windows, the follow-through after a label, and
// no repeat cool-down after a named answer.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

// Cosine scores, prototype steps on positive rewards, on windows of nouns.
class CosineRule : public UpdateRule {
 protected:
  QLearnerSettings rule() const override {
    QLearnerSettings s = testSettings();
    s.noun_factor = 1.0f;  // the synthetic windows below are nouns
    return s;
  }
};

TEST_F(CosineRule, LabelStoresTheWindowsPatternAndYesStepsTowardTheNewOne) {
  show(frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 0.5f}}));
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  EXPECT_NEAR(q(core, 1, "wipe_table"), 1.0f, 1e-6);  // new_scene_learning_rate 1: the pattern a_i / max a
  EXPECT_NEAR(q(core, 2, "wipe_table"), 0.5f, 1e-6);
  show(frameOf({{1, kKindNoun, 1.0f}, {3, kKindNoun, 1.0f}}));
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const float rate = settings.learning_rate;
  EXPECT_NEAR(q(core, 1, "wipe_table"), 1.0f, 1e-6);
  EXPECT_NEAR(q(core, 2, "wipe_table"), 0.5f * (1.0f - rate), 1e-6);  // not in the window: decays
  EXPECT_NEAR(q(core, 3, "wipe_table"), rate, 1e-6);
  const float cosine = core.matrix().scores({{1, 1.0f}, {3, 1.0f}})[0];
  EXPECT_NEAR(cosine, (1.0f + rate) / std::sqrt(2.0f * (1.0f + std::pow(0.5f * (1.0f - rate), 2.0f) + rate * rate)),
              1e-5);
}

TEST_F(CosineRule, AColumnHighOnSharedWordsDoesNotWinEveryWindow) {
  // scene_b's windows hold scene_a's words and more: an activation-weighted mean of scene_b's
  // column would score 1 on scene_a's window too; the cosine leaves it to scene_a.
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {3, kKindNoun, 1.0f}, {4, kKindNoun, 1.0f}});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  FrameDecision d = feed(&core, a, 1, &now);
  EXPECT_GT(d.confidences[core.column("scene_a")], d.confidences[core.column("scene_b")]);
  EXPECT_NEAR(q(core, 1, "scene_a"), 1.0f, 1e-6);  // scene_b's label changed scene_b's column only
  d = feed(&core, b, 1, &now);
  EXPECT_GT(d.confidences[core.column("scene_b")], d.confidences[core.column("scene_a")]);
}

TEST_F(CosineRule, NoLowersTheProposalsScoreOnTheWindow) {
  const WordsFrame shared = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  show(shared);
  settings.new_scene_learning_rate = 0.4f;
  core.configure(settings);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const WordsFrame other = frameOf({{1, kKindNoun, 1.0f}, {30, kKindNoun, 1.0f}});
  const Question question = askAbout(other);
  ASSERT_EQ(question.proposed_scene, "wipe_table");
  const float before = core.matrix().scores(core.evidence())[0];
  const float q2 = q(core, 2, "wipe_table");
  ASSERT_TRUE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "", false}, {}, now).ok);
  EXPECT_LT(core.matrix().scores(core.evidence())[0], before);
  EXPECT_FLOAT_EQ(q(core, 2, "wipe_table"), q2);  // a NO touches the window's states only
}

TEST_F(CosineRule, TransferPriorsSurviveTheFirstStep) {
  show(frameOf({{40, kKindNoun, 1.0f}, {41, kKindVerb, 1.0f}}));
  ASSERT_TRUE(core.label("clean_floor", {{10, 0.8f}, {41, 0.2f}}, now).ok);
  EXPECT_NEAR(q(core, 10, "clean_floor"), settings.transfer_prior_scale * 0.8f, 1e-6);
  EXPECT_NEAR(q(core, 41, "clean_floor"), 1.0f, 1e-6);  // a prior never lowers a seen state
  EXPECT_GT(core.matrix().scores({{10, 1.0f}})[core.column("clean_floor")], 0.0f);
}

TEST_F(CosineRule, ScoresAreAveragedOverScoreFramesAndStartAfreshAfterAnUpdate) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{3, kKindNoun, 1.0f}, {2, kKindNoun, 0.5f}});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  settings.score_frames = 3;
  core.configure(settings);
  const std::vector<float> raw_a = core.matrix().scores({{1, 1.0f}, {2, 1.0f}});
  const std::vector<float> raw_b = core.matrix().scores({{3, 1.0f}, {2, 0.5f}});
  ASSERT_GT(raw_a[core.column("scene_a")], raw_b[core.column("scene_a")]);
  FrameDecision d = feed(&core, a, 1, &now);  // the label cleared the history: this frame only
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], raw_a[c], 1e-6);
  d = feed(&core, b, 1, &now);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], (raw_a[c] + raw_b[c]) / 2.0f, 1e-6);
  d = feed(&core, b, 1, &now);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], (raw_a[c] + 2.0f * raw_b[c]) / 3.0f, 1e-6);
  d = feed(&core, b, 1, &now);  // a's frame left the three-frame history
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], raw_b[c], 1e-6);
  EXPECT_EQ(d.decision, "scene_b");
  feed(&core, a, 1, &now);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);  // an update: old scores no longer compare
  const std::vector<float> after = core.matrix().scores({{3, 1.0f}, {2, 0.5f}});
  d = feed(&core, b, 1, &now);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], after[c], 1e-6);
}

TEST_F(CosineRule, WindowsWithoutActivationAreAveragedInAsZeros) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{3, kKindNoun, 1.0f}, {2, kKindNoun, 0.5f}});
  const WordsFrame empty = frameOf({});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  settings.score_frames = 5;
  settings.asking.ask_after_frames = 1000;  // no questions: this is about the scores
  core.configure(settings);
  const std::vector<float> raw_a = core.matrix().scores({{1, 1.0f}, {2, 1.0f}});
  const std::vector<float> raw_b = core.matrix().scores({{3, 1.0f}, {2, 0.5f}});
  feed(&core, a, 5, &now);
  FrameDecision d = feed(&core, empty, 2, &now);
  EXPECT_FALSE(d.evidence) << "nothing seen: no evidence";
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], 3.0f * raw_a[c] / 5.0f, 1e-6);
  feed(&core, empty, 1, &now);
  d = feed(&core, b, 1, &now);
  EXPECT_TRUE(d.evidence);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], (raw_a[c] + raw_b[c]) / 5.0f, 1e-6);
}

TEST_F(CosineRule, FollowThroughLearnsTheFramesAfterALabelWhileTheSceneStaysBest) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{3, kKindNoun, 1.0f}, {4, kKindNoun, 1.0f}});
  const WordsFrame a_later = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {5, kKindNoun, 0.5f}});
  settings.follow_through_s = 5.0;
  core.configure(settings);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  EXPECT_FLOAT_EQ(q(core, 5, "scene_a"), 0.0f);
  stream(a_later, 5);  // scene_a goes on, with a word its column lacks
  EXPECT_FLOAT_EQ(q(core, 5, "scene_a"), 0.0f) << "learned when the follow-through ends, not frame by frame";
  stream(b, 1);  // another best scene ends it
  const float rate = settings.learning_rate;
  EXPECT_NEAR(q(core, 5, "scene_a"), rate * (0.5f / 1.0f), 1e-6) << "one prototype step toward the frames' mean";
  EXPECT_NEAR(q(core, 1, "scene_a"), 1.0f, 1e-6);
  EXPECT_FLOAT_EQ(q(core, 3, "scene_a"), 0.0f) << "the frame that ended it is not learned";
  EXPECT_EQ(core.scenes()[core.column("scene_a")].positives, 1u) << "not a human's answer";
  stream(a_later, 5);
  EXPECT_NEAR(q(core, 5, "scene_a"), rate * 0.5f, 1e-6) << "only the frames right after a label are followed";
}

TEST_F(CosineRule, FollowThroughEndsAtAGapANovelFrameOrItsDuration) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame a_later = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {5, kKindNoun, 0.5f}});
  const WordsFrame unknown = frameOf({{1, kKindNoun, 0.1f}, {30, kKindNoun, 1.0f}, {31, kKindNoun, 1.0f}});
  const WordsFrame empty = frameOf({});
  settings.follow_through_s = 1.0;
  core.configure(settings);
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);  // one scene: it is the best on every frame
  stream(unknown, 1);
  stream(a_later, 3);
  stream(empty, 1);  // would end a follow-through still going
  EXPECT_FLOAT_EQ(q(core, 30, "scene_a"), 0.0f) << "a frame that looks new is not the scene going on";
  EXPECT_FLOAT_EQ(q(core, 5, "scene_a"), 0.0f) << "the novel frame ended the follow-through";

  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  stream(a_later, 3);
  const float before = q(core, 5, "scene_a");
  stream(empty, 1);  // a gap in the words
  const float after_gap = q(core, 5, "scene_a");
  EXPECT_GT(after_gap, before);
  stream(a_later, 3);
  EXPECT_FLOAT_EQ(q(core, 5, "scene_a"), after_gap) << "the gap ended it";

  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  const float start = q(core, 5, "scene_a");
  stream(a_later, 30);  // 3 s of the scene, follow_through 1 s
  const float followed = q(core, 5, "scene_a");
  EXPECT_GT(followed, start);
  stream(a_later, 10);
  EXPECT_FLOAT_EQ(q(core, 5, "scene_a"), followed) << "one step per follow-through, at most follow_through_s long";
}

TEST_F(CosineRule, FollowThroughNoveltyCeilingSetsWhichNovelFrameEndsIt) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame unknown = frameOf({{1, kKindNoun, 0.1f}, {30, kKindNoun, 1.0f}, {31, kKindNoun, 1.0f}});
  const WordsFrame empty = frameOf({});
  settings.follow_through_s = 1.0;
  settings.follow_through_novelty = 0.4f;
  core.configure(settings);
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);  // one scene: it is the best on every frame
  const FrameDecision d = feed(&core, unknown, 1, &now);
  ASSERT_GE(d.novelty.score, settings.follow_through_novelty) << "the frame looks new";
  stream(empty, 1);
  EXPECT_FLOAT_EQ(q(core, 30, "scene_a"), 0.0f) << "a frame whose novelty reaches the ceiling is not followed";

  settings.follow_through_novelty = 1.01f;  // above 1: novelty never ends it
  core.configure(settings);
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  stream(unknown, 1);
  stream(empty, 1);  // the gap ends it
  EXPECT_GT(q(core, 30, "scene_a"), 0.0f) << "above 1 the novel frame is followed as the labelled scene";
}

TEST_F(CosineRule, ANamedAnswerHoldsBackNoNoveltyQuestion) {
  // One scene learned; an unknown window is asked about as new and named as that scene. The
  // window stays novel (the answer's step is switched off); the repeat cool-down follows a YES to
  // "Is this X?" only, so the window is asked about again once the cool-down has passed.
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame odd = frameOf({{1, kKindNoun, 0.2f}, {30, kKindNoun, 1.0f}, {31, kKindNoun, 1.0f}});
  settings.asking.repeat_cooldown_s = 10.0;
  core.configure(settings);
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  settings.learning_rate = 0.0f;  // the named answer below changes no column
  core.configure(settings);
  const Question q = askAbout(odd);
  ASSERT_EQ(q.proposed_scene, "") << q.text;
  HumanAnswer named;
  named.question_id = q.id;
  named.answer = AnswerValue::kNo;
  named.scene_name = "scene_a";
  const Outcome o = core.answer(named, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  const FrameDecision d = feed(&core, odd, 50, &now);  // 5 s, past the 1-s cool-down
  ASSERT_TRUE(d.question.has_value());
  EXPECT_EQ(d.question->kind, QuestionKind::kNovel);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
