// gtest of the update rule (UpdateRule fixture, q_learner_core.h) with every kind counted: labels,
// YES and NO steps, transfer priors, kind factors, answers out of turn, time-outs and
// demonstrations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

TEST_F(UpdateRule, LabelGrowsAColumnAtTheNewSceneRate) {
  const WordsFrame wipe = frameOf({{1, kKindNoun, 1.0f}, {10, kKindVerb, 0.5f}});
  show(wipe);
  const Outcome o = core.label("wipe_table", {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  ASSERT_EQ(core.scenes().size(), 1u);
  EXPECT_EQ(core.matrix().columns(), 1u);
  // new_scene_learning_rate 1: the column is the window's pattern a_i / max a.
  EXPECT_NEAR(q(core, 1, "wipe_table"), 1.0f, 1e-6);
  EXPECT_NEAR(q(core, 10, "wipe_table"), 0.5f, 1e-6);
  EXPECT_EQ(core.scenes()[0].positives, 1u);
  show(wipe);
  ASSERT_TRUE(core.label("do_nothing", {}, now).ok);
  EXPECT_EQ(core.matrix().columns(), 2u);
  // A reward changes one column: the label of do_nothing on the same window leaves wipe_table as it is.
  EXPECT_FLOAT_EQ(q(core, 1, "wipe_table"), 1.0f);
  EXPECT_FLOAT_EQ(q(core, 10, "wipe_table"), 0.5f);
}

TEST_F(UpdateRule, YesStepsTheColumnTowardTheWindowsPattern) {
  const WordsFrame window = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  show(window);
  settings.new_scene_learning_rate = 0.4f;  // start low, so that the learner is unsure
  core.configure(settings);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const float before = q(core, 1, "wipe_table");
  EXPECT_NEAR(before, 0.4f, 1e-6);
  const Question question = askAbout(window);
  ASSERT_EQ(question.proposed_scene, "wipe_table");
  EXPECT_EQ(question.kind, QuestionKind::kConfirm) << "the cosine of a uniform column is 1: decided, not yet stable";
  HumanAnswer yes{question.id, AnswerValue::kYes, "", false};
  const Outcome o = core.answer(yes, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  // Uniform window, pattern 1: Q' = Q + learning_rate * (1 - Q).
  EXPECT_NEAR(q(core, 1, "wipe_table"), before + settings.learning_rate * (1.0f - before), 1e-6);
  EXPECT_EQ(core.scenes()[0].positives, 2u);
  EXPECT_EQ(core.scenes()[0].interactions, 1u);
  EXPECT_EQ(core.counters().interactions, 1u);
}

TEST_F(UpdateRule, NoStepsTheProposalDownAndTheNamedSceneUp) {
  const WordsFrame shared = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  show(shared);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  // A window half made of words wipe_table lacks: it scores the cosine 1 / (sqrt 2 sqrt 2) = 0.5.
  const WordsFrame other = frameOf({{1, kKindNoun, 1.0f}, {30, kKindVerb, 1.0f}});
  const Question question = askAbout(other);
  ASSERT_EQ(question.proposed_scene, "wipe_table");
  const float wipe_before = q(core, 1, "wipe_table");
  const Outcome o = core.answer(HumanAnswer{question.id, AnswerValue::kNo, "do_nothing", false}, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  ASSERT_TRUE(core.hasScene("do_nothing"));
  // The error step with the cosine score as the prediction: Q += rate * (a_i / max a) * (0 - 0.5).
  EXPECT_NEAR(q(core, 1, "wipe_table"), wipe_before - settings.negative_learning_rate * 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(q(core, 30, "wipe_table"), 0.0f);  // clamped at 0
  EXPECT_FLOAT_EQ(q(core, 2, "wipe_table"), 1.0f);  // not in the answered window: untouched
  EXPECT_NEAR(q(core, 30, "do_nothing"), 1.0f, 1e-6);  // the named new scene: the window's pattern
}

TEST_F(UpdateRule, AnAnswerNamingASceneLabelledSinceTheQuestionIsApplied) {
  // "What is it?" outstanding (no scenes: its scores are empty), then a label grows a column;
  // the answer naming that scene reads its score when asked as 0 (it did not exist then).
  const WordsFrame window = frameOf(kScenes.at("wipe_table"));
  const Question question = askAbout(window);
  ASSERT_EQ(question.kind, QuestionKind::kNovel);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const Outcome o = core.answer(HumanAnswer{question.id, AnswerValue::kYes, "wipe_table", false}, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_FALSE(core.scenes()[core.column("wipe_table")].stable);  // no confident YES: not stable
  EXPECT_EQ(core.scenes()[core.column("wipe_table")].positives, 2u);  // the label and the answer
  EXPECT_FALSE(core.outstandingQuestion().has_value());
}

TEST_F(UpdateRule, TransferPriorsInitialiseTheNewColumn) {
  // "clean_floor" learned with the knowledge graph's associations of its words: id 10 (wipe).
  const WordsFrame floor_window = frameOf({{40, kKindNoun, 1.0f}, {41, kKindVerb, 1.0f}});
  show(floor_window);
  ASSERT_TRUE(core.label("clean_floor", {{10, 0.8f}}, now).ok);
  EXPECT_NEAR(q(core, 10, "clean_floor"), settings.transfer_prior_scale * 0.8f, 1e-6);
  // A window with the associated word only already scores for clean_floor (the cosine with the
  // column 40: 1, 41: 1, 10: 0.4); without priors it would be 0.
  const std::vector<float> scores = core.matrix().scores({{10, 1.0f}});
  EXPECT_NEAR(scores[core.column("clean_floor")], 0.4f / std::sqrt(2.16f), 1e-6);
  const Outcome bad = core.label("x", {{1, 1.5f}}, now);
  EXPECT_FALSE(bad.ok);
}

TEST_F(UpdateRule, KindFactorsWeakenAssociatedStates) {
  feed(&core, frameOf({{1, kKindNoun, 1.0f}, {2, kKindAssociated, 1.0f}}), 1, &now);
  const std::vector<ActiveState>& w = core.lastWindow();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_FLOAT_EQ(w[1].activation, settings.associated_factor);
  // Duplicate ids merge, keeping the strongest activation.
  feed(&core, frameOf({{1, kKindNoun, 0.3f}, {1, kKindVerb, 0.9f}}), 1, &now);
  ASSERT_EQ(core.lastWindow().size(), 1u);
  EXPECT_FLOAT_EQ(core.lastWindow()[0].activation, 0.9f);
}

// -------------------------------------------------------------- answers out of turn

TEST_F(UpdateRule, AnswersThatDoNotMatchTheOutstandingQuestionAreRefused) {
  const WordsFrame window = frameOf(kScenes.at("wipe_table"));
  EXPECT_FALSE(core.answer(HumanAnswer{1, AnswerValue::kYes, "", false}, {}, now).ok) << "nothing outstanding";
  const Question question = askAbout(window);  // no scenes yet: a novelty question
  ASSERT_EQ(question.kind, QuestionKind::kNovel);
  EXPECT_EQ(question.proposed_scene, "");
  const Outcome wrong_id = core.answer(HumanAnswer{question.id + 1, AnswerValue::kNo, "wipe_table", false}, {}, now);
  EXPECT_FALSE(wrong_id.ok);
  EXPECT_NE(wrong_id.message.find("outstanding question is " + std::to_string(question.id)), std::string::npos);
  const Outcome bad_name = core.answer(HumanAnswer{question.id, AnswerValue::kNo, "Wipe Table", false}, {}, now);
  EXPECT_FALSE(bad_name.ok);
  const Outcome bad_value = core.answer(HumanAnswer{question.id, static_cast<AnswerValue>(7), "", false}, {}, now);
  EXPECT_FALSE(bad_value.ok);
  EXPECT_TRUE(core.scenes().empty());
  EXPECT_EQ(core.counters().interactions, 0u);
  ASSERT_TRUE(core.outstandingQuestion().has_value()) << "a refused answer does not resolve the question";
  ASSERT_TRUE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "wipe_table", false}, {}, now).ok);
  EXPECT_FALSE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "wipe_table", false}, {}, now).ok)
      << "answered twice";
  EXPECT_EQ(core.scenes().size(), 1u);
  EXPECT_EQ(core.counters().interactions, 1u);
}

TEST_F(UpdateRule, ContradictoryAnswersAreRefused) {
  show(frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}}));
  settings.new_scene_learning_rate = 0.4f;
  core.configure(settings);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const Question question = askAbout(frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}}));
  ASSERT_EQ(question.proposed_scene, "wipe_table");
  EXPECT_FALSE(core.answer(HumanAnswer{question.id, AnswerValue::kYes, "open_door", false}, {}, now).ok);
  EXPECT_FALSE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "wipe_table", false}, {}, now).ok);
  EXPECT_EQ(core.scenes().size(), 1u);
  EXPECT_TRUE(core.answer(HumanAnswer{question.id, AnswerValue::kYes, "wipe_table", false}, {}, now).ok)
      << "YES naming the proposal is a plain YES";
}

TEST_F(UpdateRule, ATimedOutOrUnknownAnswerChangesNothing) {
  const WordsFrame window = frameOf(kScenes.at("wipe_table"));
  Question question = askAbout(window);
  ASSERT_NE(question.id, 0u);
  EXPECT_TRUE(core.outstandingQuestion().has_value());
  const double deadline = now + settings.question_timeout_s + settings.answer_grace_s;
  EXPECT_FALSE(core.tick(deadline - 0.01));
  EXPECT_TRUE(core.tick(deadline));
  EXPECT_FALSE(core.outstandingQuestion().has_value());
  EXPECT_FALSE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "wipe_table", false}, {}, deadline).ok)
      << "a late answer is refused";
  EXPECT_TRUE(core.scenes().empty());
  EXPECT_EQ(core.counters().interactions, 0u);
  now = deadline + settings.asking.unanswered_cooldown_s;  // an expired question cools down as unanswered
  question = askAbout(window);
  const Outcome unknown = core.answer(HumanAnswer{question.id, AnswerValue::kUnknown, "", false}, {}, now);
  EXPECT_TRUE(unknown.ok);
  EXPECT_TRUE(core.scenes().empty());
  EXPECT_EQ(core.counters().interactions, 0u);
  FrameDecision out;
  std::string reason;
  ASSERT_TRUE(core.observe(window, now + settings.asking.unanswered_cooldown_s - 0.05, &out, &reason)) << reason;
  EXPECT_EQ(out.waiting, Waiting::kCooldown) << "the human could not tell: the longer cool-down runs";
}

TEST_F(UpdateRule, DemonstrationIsLearnedAsOneUpdateAfterItsFrames) {
  const WordsFrame window = frameOf(kScenes.at("wipe_table"));
  const Question question = askAbout(window);
  ASSERT_TRUE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "wipe_table", true}, {}, now).ok);
  const std::uint32_t positives = core.scenes()[0].positives;
  FrameDecision d = feed(&core, frameOf(kScenes.at("open_door")), 1, &now);
  EXPECT_EQ(d.waiting, Waiting::kDemonstration);
  feed(&core, frameOf(kScenes.at("open_door")), static_cast<int>(settings.demonstration_s * 10) + 1, &now);
  EXPECT_EQ(core.scenes()[0].positives, positives + 1);
  EXPECT_GT(q(core, 14, "wipe_table"), 0.0f);  // the demonstration's words (open) were rewarded
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
