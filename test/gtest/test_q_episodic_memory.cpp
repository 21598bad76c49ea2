// gtest of the episodic memory of verb vectors (episodic_memory.h, and the core that uses it): the
// exemplars per scene, what a label, an answer and the follow-through remember, the far-from-memory
// signal, and decisions and questions on remembered looks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bala/q_learner/episodic_memory.h"
#include "bala/q_learner/q_learner_core.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

TEST(EpisodicMemory, AFullSceneReplacesTheExemplarNearestTheNewVector) {
  std::vector<EpisodicMemory::Vector> list;
  EpisodicMemory::Vector a = axis(4, 0), b = axis(4, 1), c = axis(4, 0, 0.2f);
  ASSERT_TRUE(EpisodicMemory::normalise(&c));
  EXPECT_EQ(EpisodicMemory::add(&list, a, 2), 0u);
  EXPECT_EQ(EpisodicMemory::add(&list, b, 2), 1u);
  EXPECT_EQ(EpisodicMemory::add(&list, c, 2), 0u);  // c is nearest a: a goes, b stays
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0], c);
  EXPECT_EQ(list[1], b);
  EXPECT_EQ(EpisodicMemory::add(&list, a, 0), EpisodicMemory::kNotStored);
  EpisodicMemory::Vector zero(4, 0.0f), nan = {1.0f, std::nanf(""), 0.0f, 0.0f};
  EXPECT_FALSE(EpisodicMemory::normalise(&zero));
  EXPECT_FALSE(EpisodicMemory::normalise(&nan));
}

TEST(EpisodicMemory, ALabelRemembersItsFramesVectorsAndOnlyUnfamiliarVectorsLookFarFromThem) {
  QLearnerCore core(memorySettings());
  openOrFail(&core, "");
  double now = 0.0;
  FrameDecision d = feed(&core, frameWithVector("wipe_table", axis(8, 0)), kEvidence, &now);
  EXPECT_LT(d.novelty.far_from_memory, 0.0f) << "nothing remembered yet";
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  ASSERT_EQ(core.episodes().columns(), 1u);
  EXPECT_EQ(core.episodes().exemplars(0).size(), static_cast<std::size_t>(kEvidence));

  const FrameDecision same = feed(&core, frameWithVector("wipe_table", axis(8, 0, 0.1f)), 1, &now);
  const FrameDecision other = feed(&core, frameWithVector("wipe_table", axis(8, 3)), 1, &now);
  const FrameDecision none = feed(&core, frameOf(kScenes.at("wipe_table")), 1, &now);
  EXPECT_FLOAT_EQ(same.novelty.far_from_memory, 0.0f);   // cosine distance 0.005 < memory_near
  EXPECT_FLOAT_EQ(other.novelty.far_from_memory, 1.0f);  // orthogonal: distance 1 > memory_far
  EXPECT_LT(none.novelty.far_from_memory, 0.0f) << "no vector: the signal is left out";
  EXPECT_NEAR(same.novelty.memory_distance, 0.005f, 0.002f) << "the raw distance is reported too";
  EXPECT_NEAR(other.novelty.memory_distance, 1.0f, 1e-5f);
  EXPECT_LT(none.novelty.memory_distance, 0.0f);
  // The same words: the other three signals agree, so the memory alone moves the score.
  EXPECT_GT(other.novelty.score, same.novelty.score + 0.2f);
  const NoveltySettings& n = core.settings().novelty;
  const float three = (n.weight_unknown * none.novelty.unknown_mass + n.weight_low_score * none.novelty.low_score +
                       n.weight_unstable * none.novelty.instability) /
                      (n.weight_unknown + n.weight_low_score + n.weight_unstable);
  EXPECT_NEAR(none.novelty.score, three, 1e-6f) << "without a vector the weight of the memory is left out too";

  // A vector of another length (another LSTM) is not compared and is reported.
  const FrameDecision longer = feed(&core, frameWithVector("wipe_table", axis(16, 0)), 1, &now);
  EXPECT_TRUE(longer.verb_vector_mismatch);
  EXPECT_LT(longer.novelty.far_from_memory, 0.0f);
}

TEST(EpisodicMemory, AnswersAndTheFollowThroughRememberOnlyForTheConfirmedScene) {
  QLearnerSettings s = memorySettings();
  s.follow_through_s = 2.0;
  s.asking.ask_after_frames = 3;
  QLearnerCore core(s);
  openOrFail(&core, "");
  double now = 0.0;
  FrameDecision d = feed(&core, frameWithVector("wipe_table", axis(8, 0)), 20, &now);
  ASSERT_TRUE(d.question.has_value());
  ASSERT_EQ(d.question->kind, QuestionKind::kNovel);
  ASSERT_TRUE(core.answer(teacherAnswer(*d.question, "wipe_table"), {}, now).ok);
  const std::size_t after_answer = core.episodes().exemplars(0).size();
  EXPECT_EQ(after_answer, 3u) << "the question came after 3 frames: its evidence";
  feed(&core, frameWithVector("wipe_table", axis(8, 0)), 10, &now);  // follow-through frames
  feed(&core, frameOf({}), 1, &now);                                 // a gap ends it
  EXPECT_GT(core.episodes().exemplars(0).size(), after_answer);

  // An unknown answer remembers nothing.
  QLearnerCore other(s);
  openOrFail(&other, "");
  now = 0.0;
  d = feed(&other, frameWithVector("wipe_table", axis(8, 0)), 20, &now);
  ASSERT_TRUE(d.question.has_value());
  HumanAnswer unknown;
  unknown.question_id = d.question->id;
  ASSERT_TRUE(other.answer(unknown, {}, now).ok);
  EXPECT_EQ(other.episodes().size(), 0u);
}

TEST(EpisodicMemory, TheCapacityBoundsEachScene) {
  QLearnerSettings s = memorySettings();
  s.exemplars_per_scene = 3;
  QLearnerCore core(s);
  openOrFail(&core, "");
  double now = 0.0;
  for (int i = 0; i < 4; ++i) {
    feed(&core, frameWithVector("wipe_table", axis(8, static_cast<std::size_t>(i))), kEvidence, &now);
    ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  }
  EXPECT_EQ(core.episodes().exemplars(0).size(), 3u);
  s.exemplars_per_scene = 0;  // off: nothing more is stored and nothing is compared
  core.configure(s);
  const FrameDecision d = feed(&core, frameWithVector("wipe_table", axis(8, 5)), 1, &now);
  EXPECT_LT(d.novelty.far_from_memory, 0.0f);
}

TEST(EpisodicMemory, NamingTheClosestSceneOfANoveltyQuestionCountsAsAYesWhenItScoredHigh) {
  for (const bool counts : {true, false}) {
    QLearnerSettings s = memorySettings();
    s.asking.ask_after_frames = 3;
    s.asking.named_counts_as_yes = counts;
    QLearnerCore core(s);
    openOrFail(&core, "");
    double now = 0.0;
    labelLook(&core, "wipe_table", axis(8, 0), &now);
    now += 15.0;
    core.tick(now);
    now += 10.0;
    // The learned words with a vector unlike the remembered ones: it looks new, wipe_table scores high.
    const FrameDecision d = feed(&core, frameWithVector("wipe_table", axis(8, 3)), 20, &now);
    ASSERT_TRUE(d.question.has_value());
    ASSERT_EQ(d.question->kind, QuestionKind::kNovel);
    ASSERT_GE(d.confidences.at(0), s.asking.stable_confidence);
    ASSERT_TRUE(core.answer(teacherAnswer(*d.question, "wipe_table"), {}, now).ok);
    EXPECT_EQ(core.scenes().at(0).stable, counts);
  }
}

// A frame whose verb vector lies within memory_near of one of the best scene's remembered vectors
// needs only remembered_decision_threshold to be decided; near another scene's vectors, or far from
// all of them, the decision_threshold holds.
TEST(EpisodicMemory, AFrameRememberedAsTheBestSceneIsDecidedAtTheLowerThreshold) {
  QLearnerSettings s = memorySettings();
  s.asking.decision_threshold = 1.01f;  // no decision from the score alone
  s.asking.remembered_decision_threshold = 0.5f;
  QLearnerCore core(s);
  openOrFail(&core, "");
  double now = 0.0;
  labelLook(&core, "wipe_table", axis(8, 0), &now);
  labelLook(&core, "do_nothing", axis(8, 1), &now);

  const FrameDecision remembered = feed(&core, frameWithVector("wipe_table", axis(8, 0, 0.1f)), 20, &now);
  ASSERT_GE(remembered.confidences.at(0), 0.5f);
  EXPECT_TRUE(remembered.top_remembered);
  EXPECT_EQ(remembered.decision, "wipe_table");
  // The same words, the vector near do_nothing's: the memory does not vouch for wipe_table.
  const FrameDecision other = feed(&core, frameWithVector("wipe_table", axis(8, 1, 0.1f)), 20, &now);
  ASSERT_GE(other.confidences.at(0), 0.5f);
  EXPECT_FALSE(other.top_remembered);
  EXPECT_EQ(other.decision, "");
  EXPECT_EQ(other.trigger, QuestionKind::kUncertain);
  // Far from every remembered vector.
  const FrameDecision far = feed(&core, frameWithVector("wipe_table", axis(8, 5)), 20, &now);
  EXPECT_FALSE(far.top_remembered);
  EXPECT_EQ(far.decision, "");
  // Without a vector.
  const FrameDecision none = feed(&core, frameOf(kScenes.at("wipe_table")), 20, &now);
  EXPECT_FALSE(none.top_remembered);
  EXPECT_EQ(none.decision, "");
}

// A frame remembered as a stable scene other than the best one vetoes nothing: the decision is
// the scores', and the best scene, not yet stable, is confirmed.
TEST(EpisodicMemory, AFrameRememberedAsAnotherStableSceneIsStillConfirmed) {
  QLearnerSettings s = memorySettings();
  s.asking.ask_after_frames = kEvidence + 3;  // the frames before a label ask nothing
  s.asking.cooldown_s = 0.0;
  QLearnerCore core(s);
  openOrFail(&core, "");
  double now = 0.0;
  labelLook(&core, "do_nothing", axis(8, 1), &now);
  now += 20.0;  // past the repeat cool-down the label starts
  const FrameDecision confirm = feed(&core, frameWithVector("do_nothing", axis(8, 1)), 20, &now);
  ASSERT_TRUE(confirm.question.has_value());
  ASSERT_EQ(confirm.question->kind, QuestionKind::kConfirm);
  ASSERT_TRUE(core.answer(teacherAnswer(*confirm.question, "do_nothing"), {}, now).ok);
  ASSERT_TRUE(core.scenes().at(0).stable);
  labelLook(&core, "wipe_table", axis(8, 0), &now);
  ASSERT_FALSE(core.scenes().at(1).stable);
  now += 20.0;  // past every cool-down
  // wipe_table's words, decided wipe_table, but the vector is do_nothing's remembered one.
  const FrameDecision d = feed(&core, frameWithVector("wipe_table", axis(8, 1, 0.1f)), 20, &now);
  EXPECT_EQ(d.decision, "wipe_table") << "the decision is the scores'";
  EXPECT_FALSE(d.top_remembered);
  ASSERT_TRUE(d.question.has_value());
  EXPECT_EQ(d.question->kind, QuestionKind::kConfirm);
}

// In the core: a new scene whose verb vector turns every frame is not asked about; once the
// vector holds still for look_drift_frames, it is, after ask_after_frames.
TEST(EpisodicMemory, ANewSceneIsAskedAboutOnceItsVerbVectorHoldsStill) {
  QLearnerSettings s = memorySettings();
  s.asking.ask_after_frames = kEvidence + 3;  // the frames before the label ask nothing
  s.asking.max_look_drift = 0.3f;
  s.asking.look_drift_frames = 3;
  s.asking.cooldown_s = 0.0;
  QLearnerCore core(s);
  openOrFail(&core, "");
  double now = 0.0;
  labelLook(&core, "wipe_table", axis(8, 0), &now);
  now += 20.0;
  FrameDecision d;
  std::string reason;
  for (int i = 0; i < 56; ++i) {  // take_phone's words, the vector on another axis each frame (the last: axis 7)
    now += 0.1;
    ASSERT_TRUE(core.observe(frameWithVector("take_phone", axis(8, 1 + i % 7)), now, &d, &reason)) << reason;
    ASSERT_GE(d.novelty.score, s.asking.novelty_threshold);
    EXPECT_NEAR(d.look_drift, 1.0f, 1e-5f) << "frame " << i << ": orthogonal to the vector 3 frames ago";
    EXPECT_FALSE(d.question.has_value()) << "frame " << i << ": the look keeps changing";
  }
  int frames = 0;
  for (; frames < 20 && !d.question; ++frames) {
    now += 0.1;
    ASSERT_TRUE(core.observe(frameWithVector("take_phone", axis(8, 4)), now, &d, &reason)) << reason;
  }
  ASSERT_TRUE(d.question.has_value()) << "a still look is asked about";
  EXPECT_EQ(d.question->kind, QuestionKind::kNovel);
  EXPECT_EQ(frames, s.asking.look_drift_frames + s.asking.ask_after_frames)
      << "once the vector of look_drift_frames ago is the same look, the streak starts";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
