// gtest of the answer plan (answer_plan.h): refused answers and their reasons, UNKNOWN, the
// step on the proposed scene, a named scene new or known, a miss, a name counted as a YES, the
// scene followed through, and the message.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "bala/q_learner/answer_plan.h"

using namespace bala;

namespace {

using Step = AnswerPlan::ProposedStep;

HumanAnswer answerOf(AnswerValue value, const std::string& name = "") {
  HumanAnswer answer;
  answer.question_id = 7;
  answer.answer = value;
  answer.scene_name = name;
  return answer;
}

AnswerPlan plan(const HumanAnswer& answer, const std::string& proposed, float proposed_score = 0.9f,
                const AskingSettings& settings = AskingSettings(), const TransferPriors& priors = {}) {
  const std::set<std::string> known = {"wipe_table", "open_door"};
  return planAnswer(answer, priors, proposed, proposed_score,
                    [&](const std::string& name) { return known.count(name) != 0; }, settings);
}

TEST(AnswerPlan, RefusesAnUnknownValueABadNameBadPriorsAndContradictions) {
  EXPECT_EQ(plan(answerOf(static_cast<AnswerValue>(3)), "wipe_table").refusal,
            "answer value 3 refused (0 unknown, 1 yes, 2 no)");
  EXPECT_EQ(plan(answerOf(AnswerValue::kNo, "Bad-Name"), "wipe_table").refusal.rfind("answer refused: ", 0), 0u);
  EXPECT_NE(plan(answerOf(AnswerValue::kNo), "wipe_table", 0.9f, AskingSettings(), {{3, 1.5f}}).refusal.find("prior"),
            std::string::npos);
  EXPECT_NE(plan(answerOf(AnswerValue::kYes, "open_door"), "wipe_table").refusal.find("YES confirms 'wipe_table'"),
            std::string::npos);
  EXPECT_NE(plan(answerOf(AnswerValue::kNo, "wipe_table"), "wipe_table").refusal.find("NO rejects 'wipe_table'"),
            std::string::npos);
  EXPECT_FALSE(plan(answerOf(AnswerValue::kNo, "Bad-Name"), "wipe_table").learns);
}

TEST(AnswerPlan, UnknownLearnsNothingEvenWithAContradictingName) {
  const AnswerPlan p = plan(answerOf(AnswerValue::kUnknown, "wipe_table"), "wipe_table");
  EXPECT_TRUE(p.refusal.empty());
  EXPECT_FALSE(p.learns);
  EXPECT_EQ(p.proposed_step, Step::kNone);
}

TEST(AnswerPlan, YesIsAPrototypeStepOnTheProposedSceneAndItsOwnNameIsAPlainYes) {
  for (const std::string& name : {std::string(), std::string("wipe_table")}) {
    const AnswerPlan p = plan(answerOf(AnswerValue::kYes, name), "wipe_table");
    EXPECT_TRUE(p.learns);
    EXPECT_EQ(p.proposed_step, Step::kYes);
    EXPECT_EQ(p.name, "");
    EXPECT_EQ(p.positiveScene(), "wipe_table");
    EXPECT_EQ(p.describe(false), "YES: reinforced 'wipe_table'");
    EXPECT_EQ(p.describe(true), "YES: reinforced 'wipe_table' (stable)");
  }
}

TEST(AnswerPlan, NoIsAnErrorStepAndANameAfterItIsLearned) {
  const AnswerPlan bare = plan(answerOf(AnswerValue::kNo), "wipe_table");
  EXPECT_EQ(bare.proposed_step, Step::kNo);
  EXPECT_EQ(bare.positiveScene(), "");
  EXPECT_EQ(bare.describe(true), "NO: weakened 'wipe_table'");
  const AnswerPlan named = plan(answerOf(AnswerValue::kNo, "sweep_floor"), "wipe_table");
  EXPECT_EQ(named.proposed_step, Step::kNo);
  EXPECT_EQ(named.name, "sweep_floor");
  EXPECT_FALSE(named.name_known);
  EXPECT_FALSE(named.missed) << "a new scene cannot have been missed";
  EXPECT_EQ(named.positiveScene(), "sweep_floor");
  EXPECT_EQ(named.describe(false), "NO: weakened 'wipe_table'; learned new scene 'sweep_floor'");
}

TEST(AnswerPlan, AKnownSceneNamedAfterAConfidentProposalOfAnotherWasMissed) {
  AskingSettings s;
  s.stable_confidence = 0.5f;
  const AnswerPlan missed = plan(answerOf(AnswerValue::kNo, "open_door"), "wipe_table", 0.5f, s);
  EXPECT_TRUE(missed.name_known);
  EXPECT_TRUE(missed.missed);
  EXPECT_FALSE(missed.counts_as_yes);
  EXPECT_EQ(missed.describe(false), "NO: weakened 'wipe_table'; reinforced 'open_door'");
  const AnswerPlan unsure = plan(answerOf(AnswerValue::kNo, "open_door"), "wipe_table", 0.49f, s);
  EXPECT_FALSE(unsure.missed) << "an unsure proposal claimed nothing about open_door";
  EXPECT_TRUE(unsure.counts_as_yes);
  s.named_counts_as_yes = false;
  EXPECT_FALSE(plan(answerOf(AnswerValue::kNo, "open_door"), "wipe_table", 0.49f, s).counts_as_yes);
}

TEST(AnswerPlan, ANameForAQuestionWithoutAProposal) {
  for (AnswerValue value : {AnswerValue::kYes, AnswerValue::kNo}) {
    const AnswerPlan known = plan(answerOf(value, "open_door"), "", 0.0f);
    EXPECT_EQ(known.proposed_step, Step::kNone);
    EXPECT_FALSE(known.missed) << "\"what is it?\" claimed nothing";
    EXPECT_TRUE(known.counts_as_yes);
    EXPECT_EQ(known.describe(false), "reinforced 'open_door'");
    EXPECT_EQ(plan(answerOf(value, "sweep_floor"), "").describe(false), "learned new scene 'sweep_floor'");
  }
  EXPECT_EQ(plan(answerOf(AnswerValue::kYes), "").describe(false), "YES: this window is none of the learned scenes");
  EXPECT_EQ(plan(answerOf(AnswerValue::kNo), "").describe(false), "NO without a scene name: nothing to learn");
  EXPECT_EQ(plan(answerOf(AnswerValue::kYes), "").positiveScene(), "");
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
