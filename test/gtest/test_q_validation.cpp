// gtest of the validation refusals (validation.h, and the core that applies them): scene names,
// frames with NaN, Inf or bad shapes, bad labels, and bad verb vectors change nothing; settings
// out of their range or of the wrong kind (settings_table.h) and unknown parameters are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/settings_table.h"
#include "bala/q_learner/validation.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h

namespace {

TEST(Validation, SceneNames) {
  std::string why;
  EXPECT_TRUE(validateSceneName("wipe_table", &why));
  EXPECT_TRUE(validateSceneName("open door 2", &why));
  EXPECT_TRUE(validateSceneName(std::string(64, 'a'), &why));
  EXPECT_FALSE(validateSceneName("", &why));
  EXPECT_NE(why.find("empty"), std::string::npos);
  EXPECT_FALSE(validateSceneName(std::string(65, 'a'), &why));
  EXPECT_NE(why.find("65"), std::string::npos);
  EXPECT_FALSE(validateSceneName("Wipe_table", &why));
  EXPECT_NE(why.find("'W'"), std::string::npos);
  EXPECT_FALSE(validateSceneName("wipe-table", &why));
  EXPECT_FALSE(validateSceneName("wipe\ntable", &why));
  EXPECT_FALSE(validateSceneName(" wipe", &why));
  EXPECT_FALSE(validateSceneName("wipe ", &why));
  EXPECT_FALSE(validateSceneName("caf\xc3\xa9", &why));
}

TEST(Validation, FramesWithNanInfOrBadShapesAreRefusedAndChangeNothing) {
  QLearnerCore core;
  openOrFail(&core, "");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<WordsFrame> bad;
  bad.push_back(frameOf({{1, kKindNoun, nan}}));
  bad.push_back(frameOf({{1, kKindNoun, inf}}));
  bad.push_back(frameOf({{1, kKindNoun, 1.5f}}));
  bad.push_back(frameOf({{1, kKindNoun, -0.1f}}));
  bad.push_back(frameOf({{1, 7, 0.5f}}));
  WordsFrame short_weights = frameOf({{1, kKindNoun, 0.5f}, {2, kKindVerb, 0.5f}});
  short_weights.weights.pop_back();
  bad.push_back(short_weights);
  WordsFrame backwards = frameOf({{1, kKindNoun, 0.5f}});
  backwards.window_start_s = 5.0;
  bad.push_back(backwards);
  WordsFrame nan_stamp = frameOf({{1, kKindNoun, 0.5f}});
  nan_stamp.window_end_s = std::nan("");
  bad.push_back(nan_stamp);
  for (const WordsFrame& frame : bad) {
    FrameDecision d;
    std::string reason;
    EXPECT_FALSE(core.observe(frame, 1.0, &d, &reason));
    EXPECT_FALSE(reason.empty());
  }
  EXPECT_EQ(core.matrix().rows(), 0u);  // nothing was seen
  EXPECT_FALSE(core.label("wipe_table", {}, 1.0).ok) << "no valid window yet";
  FrameDecision d;
  std::string reason;
  ASSERT_TRUE(core.observe(frameOf({{1, kKindNoun, 0.5f}}), 1.0, &d, &reason));
  const Outcome bad_prior = core.label("wipe_table", {{9, nan}}, 1.0);
  EXPECT_FALSE(bad_prior.ok);
  EXPECT_NE(bad_prior.message.find("prior"), std::string::npos);
  EXPECT_TRUE(core.scenes().empty());
}

TEST(Validation, BadLabelNamesAreRefusedWithAReasonAndChangeNothing) {
  QLearnerCore core;
  openOrFail(&core, "");
  double now = 0.0;
  labelScene(&core, "wipe_table", &now);
  const float before = q(core, 10, "wipe_table");
  for (const std::string& name : {std::string(""), std::string(65, 'x'), std::string("Wipe!"), std::string("a/b")}) {
    const Outcome o = core.label(name, {}, now);
    EXPECT_FALSE(o.ok) << name;
    EXPECT_NE(o.message.find("refused"), std::string::npos) << o.message;
  }
  EXPECT_EQ(core.scenes().size(), 1u);
  EXPECT_FLOAT_EQ(q(core, 10, "wipe_table"), before);
  EXPECT_EQ(core.counters().labels, 1u);
  EXPECT_FALSE(core.forget("no_such_scene", now).ok);
  EXPECT_FALSE(core.reset("yes", now).ok);
  EXPECT_EQ(core.scenes().size(), 1u);
}

TEST(Validation, BadVerbVectorsAreRefusedAndChangeNothing) {
  QLearnerCore core(memorySettings());
  openOrFail(&core, "");
  FrameDecision d;
  std::string reason;
  WordsFrame frame = frameWithVector("wipe_table", {1.0f, std::nanf(""), 0.0f});
  EXPECT_FALSE(core.observe(frame, 1.0, &d, &reason));
  EXPECT_NE(reason.find("verb vector"), std::string::npos) << reason;
  frame.verb_vector = {0.0f, 0.0f, 0.0f};
  EXPECT_FALSE(core.observe(frame, 1.0, &d, &reason));
  EXPECT_NE(reason.find("all zeros"), std::string::npos) << reason;
  EXPECT_TRUE(core.lastWindow().empty()) << "a refused frame changes nothing";
}

TEST(Validation, VerbVectorAlone) {
  // What q_learner_node checks on each verb_vector message: a refused one is kept as none, so its
  // frame's words are still learned from.
  std::string why;
  EXPECT_TRUE(validateVerbVector({0.5f, -0.25f, 0.0f}, &why)) << why;
  EXPECT_FALSE(validateVerbVector({0.5f, std::numeric_limits<float>::infinity()}, &why));
  EXPECT_NE(why.find("value 1 is not finite"), std::string::npos) << why;
  EXPECT_FALSE(validateVerbVector({std::nanf(""), 0.5f}, &why));
  EXPECT_NE(why.find("value 0 is not finite"), std::string::npos) << why;
  EXPECT_FALSE(validateVerbVector({0.0f, 0.0f}, &why));
  EXPECT_NE(why.find("all zeros"), std::string::npos) << why;
  EXPECT_FALSE(validateVerbVector({}, &why));
  EXPECT_NE(why.find("empty"), std::string::npos) << why;
  EXPECT_FALSE(validateVerbVector(std::vector<float>(kMaxVerbVectorLength + 1, 1.0f), &why));
  // A frame without a verb vector is valid (the one the node pairs with a refused vector).
  WordsFrame frame;
  EXPECT_TRUE(validateWordsFrame(frame, &why)) << why;
}

}  // namespace

// The settings table (settings_table.h, what the node and the Python binding set): every key has
// a kind and a range; a value outside it, or a boolean other than 0 and 1, is refused naming the
// key and its range, and the settings stay as they were.
TEST(Validation, SettingsOutOfRangeOrNotBooleanAreRefusedNamingTheKeyAndItsRange) {
  const QLearnerSettings defaults;
  for (const std::string& name : qLearnerSettingNames()) {
    SettingKind kind;
    ASSERT_TRUE(qLearnerSettingKind(name, &kind)) << name;
    EXPECT_FALSE(qLearnerSettingRange(name).empty()) << name;
    double value = 0.0;
    ASSERT_TRUE(getQLearnerSetting(defaults, name, &value)) << name;
    QLearnerSettings s;
    std::string error;
    EXPECT_TRUE(setQLearnerSetting(&s, name, value, &error)) << "the default is in its range: " << error;
  }
  auto refused = [](const std::string& name, double value, const std::string& range) {
    QLearnerSettings s;
    s.learning_rate = 0.25f;
    s.asking.same_top_streak = true;
    std::string error;
    EXPECT_FALSE(setQLearnerSetting(&s, name, value, &error)) << name << " = " << value;
    EXPECT_NE(error.find("'" + name + "'"), std::string::npos) << error;
    EXPECT_NE(error.find(range), std::string::npos) << error;
    EXPECT_FLOAT_EQ(s.learning_rate, 0.25f) << "unchanged";
    EXPECT_TRUE(s.asking.same_top_streak) << "unchanged";
  };
  // Maximum bounds.
  refused("learning_rate", 1.5, "a number in [0, 1]");
  refused("decision_threshold", 1.01, "[0, 1]");
  refused("memory_near", 2.5, "[0, 2]");
  refused("max_look_drift", 2.01, "[0, 2]");
  refused("ask_after_frames", 3e9, "an integer >= 1");
  // Minimum bounds, open ones too.
  refused("learning_rate", -0.1, "[0, 1]");
  refused("ask_after_frames", 0.0, "an integer >= 1");
  refused("cooldown", -1.0, "a number >= 0");
  refused("familiar_level", 0.0, "(0, 1]");
  refused("flip_rate_ref", 0.0, "a number > 0");
  refused("learning_rate", std::nan(""), "[0, 1]");
  // A boolean is 0 or 1.
  SettingKind kind;
  ASSERT_TRUE(qLearnerSettingKind("same_top_streak", &kind));
  EXPECT_EQ(kind, SettingKind::kBoolean);
  ASSERT_TRUE(qLearnerSettingKind("learning_rate", &kind));
  EXPECT_EQ(kind, SettingKind::kNumber);
  for (double value : {0.5, 2.0, -1.0}) {
    refused("same_top_streak", value, "a boolean: 0 (false) or 1 (true)");
    refused("named_counts_as_yes", value, "boolean");
  }
  QLearnerSettings s;
  std::string error;
  ASSERT_TRUE(setQLearnerSetting(&s, "same_top_streak", 0.0, &error)) << error;
  EXPECT_FALSE(s.asking.same_top_streak);
  ASSERT_TRUE(setQLearnerSetting(&s, "same_top_streak", 1.0, &error)) << error;
  EXPECT_TRUE(s.asking.same_top_streak);
  // In range: accepted, integers rounded.
  ASSERT_TRUE(setQLearnerSetting(&s, "learning_rate", 1.0, &error)) << error;
  EXPECT_FLOAT_EQ(s.learning_rate, 1.0f);
  ASSERT_TRUE(setQLearnerSetting(&s, "ask_after_frames", 2.6, &error)) << error;
  EXPECT_EQ(s.asking.ask_after_frames, 3);
  ASSERT_TRUE(setQLearnerSetting(&s, "follow_through_novelty", 1.01, &error)) << "above 1: off, " << error;
  EXPECT_FALSE(setQLearnerSetting(&s, "learnig_rate", 0.3, &error));
  EXPECT_NE(error.find("unknown q_learner setting 'learnig_rate'"), std::string::npos) << error;
}

TEST(Validation, UnknownParametersNameTheMisspeltKeysOnly) {
  const std::vector<std::string> names = {"/bala/q_learner/learning_rate", "/bala/q_learner/learnig_rate",
                                          "/bala/q_learner/database_path", "/bala/q_learner/extra/nested",
                                          "/bala/q_learner/extra/other", "/bala/knowledge_node/window",
                                          "/bala/q_learner_other/x", "/rosdistro"};
  const std::vector<std::string> known = {"learning_rate", "database_path"};
  EXPECT_EQ(unknownParameters(names, "/bala/q_learner", known), (std::vector<std::string>{"extra", "learnig_rate"}));
  EXPECT_EQ(unknownParameters(names, "/bala/q_learner/", known), (std::vector<std::string>{"extra", "learnig_rate"}));
  EXPECT_TRUE(unknownParameters({"/bala/q_learner/learning_rate"}, "/bala/q_learner", known).empty());
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
