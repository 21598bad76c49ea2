// gtest of the ROS-free q_learner core: Q matrix growth, the update rule, novelty, the asking
// policy (cool-down, stopping rule), validation refusals, SQLite persistence (round trip,
// forget, reset, corrupt files moved aside, a SIGKILL between two updates), and a synthetic
// two-scene session with a simulated teacher.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"

using namespace bala;
namespace fs = std::filesystem;

namespace {

// A fresh folder per test under /tmp, removed afterwards.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/bala_q_test_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::string path_;
};

struct Word {
  std::uint32_t id;
  std::uint8_t kind;
  float weight;
};

WordsFrame frameOf(const std::vector<Word>& words, double span_s = 1.0) {
  WordsFrame frame;
  for (const Word& w : words) {
    frame.ids.push_back(w.id);
    frame.kinds.push_back(w.kind);
    frame.weights.push_back(w.weight);
  }
  frame.window_start_s = 0.0;
  frame.window_end_s = span_s;
  return frame;
}

// Synthetic scenes: nouns, verbs and associated ids; some words are shared between scenes.
const std::map<std::string, std::vector<Word>> kScenes = {
    {"wipe_table", {{1, kKindNoun, 1.0f}, {2, kKindNoun, 0.9f}, {3, kKindNoun, 0.8f}, {4, kKindNoun, 0.6f},
                    {10, kKindVerb, 1.0f}, {11, kKindVerb, 0.7f}, {20, kKindAssociated, 0.6f}, {21, kKindAssociated, 0.5f}}},
    {"do_nothing", {{1, kKindNoun, 1.0f}, {2, kKindNoun, 0.8f}, {5, kKindNoun, 0.7f}, {12, kKindVerb, 0.9f},
                    {13, kKindVerb, 0.6f}, {22, kKindAssociated, 0.5f}}},
    {"open_door", {{1, kKindNoun, 1.0f}, {6, kKindNoun, 0.9f}, {7, kKindNoun, 0.7f}, {14, kKindVerb, 1.0f},
                   {15, kKindVerb, 0.6f}, {23, kKindAssociated, 0.5f}}},
    {"take_phone", {{1, kKindNoun, 1.0f}, {2, kKindNoun, 0.8f}, {8, kKindNoun, 0.9f}, {16, kKindVerb, 1.0f},
                    {17, kKindVerb, 0.7f}, {24, kKindAssociated, 0.5f}}},
};

// A stream like the knowledge node's: the scene's words with noisy weights, a couple of random
// distractor words, and a one-second blend (the sliding window) when the scene changes.
class SyntheticStream {
 public:
  explicit SyntheticStream(unsigned seed) : rng_(seed) {}
  WordsFrame next(const std::string& scene) {
    if (scene != current_) {
      previous_ = current_;
      current_ = scene;
      blend_ = previous_.empty() ? 1.0f : 0.0f;
    }
    blend_ = std::min(1.0f, blend_ + 0.1f);  // 10 frames = 1 s to slide fully into the new scene
    std::map<std::uint32_t, Word> merged;
    auto add = [&](const std::string& name, float share) {
      if (name.empty() || share <= 0.0f) return;
      std::uniform_real_distribution<float> noise(-0.15f, 0.15f);
      for (const Word& w : kScenes.at(name)) {
        Word v = w;
        v.weight = std::clamp((w.weight + noise(rng_)) * share, 0.0f, 1.0f);
        auto it = merged.find(v.id);
        if (it == merged.end() || it->second.weight < v.weight) merged[v.id] = v;
      }
    };
    add(current_, blend_);
    add(previous_, 1.0f - blend_);
    std::uniform_int_distribution<std::uint32_t> distractor(100, 140);
    std::uniform_real_distribution<float> small(0.05f, 0.25f);
    for (int i = 0; i < 2; ++i) {
      const std::uint32_t id = distractor(rng_);
      merged[id] = Word{id, kKindNoun, small(rng_)};
    }
    std::vector<Word> words;
    for (const auto& e : merged) words.push_back(e.second);
    return frameOf(words);
  }

 private:
  std::mt19937 rng_;
  std::string current_, previous_;
  float blend_ = 1.0f;
};

// Answers from ground truth like the simulated cooperator: YES when the proposal is right,
// otherwise NO and the right name.
HumanAnswer teacherAnswer(const Question& q, const std::string& truth) {
  HumanAnswer a;
  a.question_id = q.id;
  if (!q.proposed_scene.empty() && q.proposed_scene == truth) {
    a.answer = AnswerValue::kYes;
  } else {
    a.answer = AnswerValue::kNo;
    a.scene_name = truth;
  }
  return a;
}

QLearnerSettings testSettings() {
  QLearnerSettings s;
  s.asking.ask_after_frames = 3;
  s.asking.cooldown_s = 1.0;
  s.score_frames = 1;  // the rules below are stated on one frame's scores (smoothing: its own test)
  s.follow_through_s = 0.0;  // an update is the answer's or the label's only (follow-through: its own test)
  s.asking.repeat_cooldown_novel = false;  // its own tests
  return s;
}

// The mean rule (cosine_scores false) with every kind and the competitor push-down on: the
// update rule's formulas as q_learner_core.h states them.
QLearnerSettings meanRuleSettings() {
  QLearnerSettings s = testSettings();
  s.cosine_scores = false;
  s.noun_factor = 1.0f;
  s.associated_factor = 0.5f;
  s.learning_rate = 0.5f;
  s.negative_learning_rate = 0.5f;
  s.competitor_floor = 0.2f;
  return s;
}

// Windows averaged into the evidence of an answer or a label (the default settings).
const int kEvidence = QLearnerSettings().evidence_frames;

// Feeds `frames` copies of a window, one per 100 ms from *now; returns the last decision.
FrameDecision feed(QLearnerCore* core, const WordsFrame& frame, int frames, double* now) {
  FrameDecision d;
  std::string reason;
  for (int i = 0; i < frames; ++i) {
    *now += 0.1;
    EXPECT_TRUE(core->observe(frame, *now, &d, &reason)) << reason;
    if (d.question) break;
  }
  return d;
}

// Opens a core on path ("" = RAM only), failing the test when it cannot.
void openOrFail(QLearnerCore* core, const std::string& path, OpenReport* report_out = nullptr) {
  OpenReport report;
  std::string error;
  ASSERT_TRUE(core->open(path, &report, &error)) << error;
  if (report_out) *report_out = report;
}

// Shows a synthetic scene's window for the evidence length and labels it.
void labelScene(QLearnerCore* core, const std::string& scene, double* now) {
  feed(core, frameOf(kScenes.at(scene)), kEvidence, now);
  const Outcome outcome = core->label(scene, {}, *now);
  ASSERT_TRUE(outcome.ok) << outcome.message;
}

float q(const QLearnerCore& core, std::uint32_t id, const std::string& scene) {
  return core.matrix().value(id, core.column(scene));
}

// -------------------------------------------------------------- Q matrix

TEST(QMatrix, ColumnsGrowAndShrinkRowsAreSparse) {
  QMatrix m;
  EXPECT_EQ(m.columns(), 0u);
  EXPECT_EQ(m.addColumn(), 0u);
  EXPECT_EQ(m.addColumn(), 1u);
  EXPECT_EQ(m.rows(), 0u);
  EXPECT_FLOAT_EQ(m.value(42, 1), 0.0f);  // no row: reads as zero without allocating
  EXPECT_EQ(m.rows(), 0u);
  ASSERT_TRUE(m.set(42, 1, 0.5f));
  EXPECT_EQ(m.rows(), 1u);
  EXPECT_EQ(m.addColumn(), 2u);  // new column: old rows read 0 there
  EXPECT_FLOAT_EQ(m.value(42, 2), 0.0f);
  ASSERT_TRUE(m.set(42, 2, 0.25f));
  m.removeColumn(1);
  EXPECT_EQ(m.columns(), 2u);
  EXPECT_FLOAT_EQ(m.value(42, 1), 0.25f);  // column 2 shifted to 1
  EXPECT_FALSE(m.set(42, 5, 0.1f));         // no such column
}

TEST(QMatrix, ScoresAreActivationWeightedMeansWithUnknownStatesDiluting) {
  QMatrix m;
  m.addColumn();
  m.set(1, 0, 1.0f);
  m.set(2, 0, 0.5f);
  const std::vector<float> s = m.scores({{1, 1.0f}, {2, 0.5f}, {3, 0.5f}});  // 3 has no row
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0], (1.0 * 1.0 + 0.5 * 0.5 + 0.5 * 0.0) / 2.0, 1e-6);
}

TEST(QMatrix, CosineScoresCompareThePatternAndTrackTheColumnNorms) {
  QMatrix m;
  m.addColumn();
  m.addColumn();
  m.set(1, 0, 1.0f);
  m.set(2, 0, 1.0f);  // column 0: words 1 and 2
  m.set(1, 1, 1.0f);
  m.set(2, 1, 1.0f);
  m.set(3, 1, 1.0f);
  m.set(4, 1, 1.0f);  // column 1: words 1 to 4
  EXPECT_NEAR(m.columnNorm2(1), 4.0, 1e-9);
  const std::vector<ActiveState> window = {{1, 1.0f}, {2, 1.0f}};
  // The mean rule scores both columns 1 on window {1, 2}; the cosine prefers the matching one.
  const std::vector<float> mean = m.scores(window);
  EXPECT_FLOAT_EQ(mean[0], 1.0f);
  EXPECT_FLOAT_EQ(mean[1], 1.0f);
  const std::vector<float> cosine = m.scores(window, true);
  EXPECT_NEAR(cosine[0], 1.0, 1e-6);
  EXPECT_NEAR(cosine[1], 2.0 / std::sqrt(2.0 * 4.0), 1e-6);
  m.set(4, 1, 0.0f);
  EXPECT_NEAR(m.columnNorm2(1), 3.0, 1e-9);
  m.removeColumn(0);
  EXPECT_NEAR(m.columnNorm2(0), 3.0, 1e-9);  // the norms shift with the columns
  EXPECT_EQ(m.idsInColumn(0).size(), 3u);
  m.addColumn();
  EXPECT_FLOAT_EQ(m.scores(window, true)[1], 0.0f);  // an all-zero column scores 0
}

TEST(QMatrix, RowLimitBoundsMemory) {
  QMatrix m(2);
  m.addColumn();
  EXPECT_TRUE(m.ensureRow(1));
  EXPECT_TRUE(m.ensureRow(2));
  EXPECT_FALSE(m.ensureRow(3));
  EXPECT_EQ(m.rows(), 2u);
}

// -------------------------------------------------------------- validation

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

// -------------------------------------------------------------- update rule

class UpdateRule : public ::testing::Test {
 protected:
  void SetUp() override {
    settings = rule();
    core = QLearnerCore(settings);
    ASSERT_TRUE(core.open("", &report, &error));
  }
  // Shows a window for the evidence length; a question it raises is withdrawn (set-up only).
  void show(const WordsFrame& window) {
    for (int i = 0; i < kEvidence; ++i) {
      FrameDecision d = feed(&core, window, 1, &now);
      if (d.question) {
        ASSERT_TRUE(core.abandonQuestion(d.question->id, now, "test set-up").ok);
      }
    }
  }
  // A question about `window` (forced by a window the learner is unsure of).
  Question askAbout(const WordsFrame& window) {
    FrameDecision d = feed(&core, window, 40, &now);
    EXPECT_TRUE(d.question.has_value());
    return d.question ? *d.question : Question();
  }
  // Feeds `frames` copies of a window, one per 100 ms, whatever questions they raise.
  void stream(const WordsFrame& window, int frames) {
    for (int i = 0; i < frames; ++i) feed(&core, window, 1, &now);
  }
  virtual QLearnerSettings rule() const { return meanRuleSettings(); }
  QLearnerSettings settings;
  QLearnerCore core;
  OpenReport report;
  std::string error;
  double now = 0.0;
};

// The shipped rule: cosine scores, prototype steps on positive rewards.
class CosineRule : public UpdateRule {
 protected:
  QLearnerSettings rule() const override {
    QLearnerSettings s = testSettings();
    s.noun_factor = 1.0f;  // the synthetic windows below are nouns
    return s;
  }
};

TEST_F(UpdateRule, LabelGrowsAColumnAtTheNewSceneRate) {
  const WordsFrame wipe = frameOf({{1, kKindNoun, 1.0f}, {10, kKindVerb, 0.5f}});
  show(wipe);
  const Outcome o = core.label("wipe_table", {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  ASSERT_EQ(core.scenes().size(), 1u);
  EXPECT_EQ(core.matrix().columns(), 1u);
  // new_scene_learning_rate 1, score 0: Q = rate * (a_i / max a) * (1 - 0).
  EXPECT_NEAR(q(core, 1, "wipe_table"), 1.0f, 1e-6);
  EXPECT_NEAR(q(core, 10, "wipe_table"), 0.5f, 1e-6);
  EXPECT_EQ(core.scenes()[0].positives, 1u);
  show(wipe);
  ASSERT_TRUE(core.label("do_nothing", {}, now).ok);
  EXPECT_EQ(core.matrix().columns(), 2u);
  // The label of do_nothing on the same window pushed wipe_table (a competitor) down.
  EXPECT_LT(q(core, 1, "wipe_table"), 1.0f);
}

TEST_F(UpdateRule, YesMovesTheScoreByTheLearningRateShareOfTheError) {
  const WordsFrame window = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  show(window);
  settings.new_scene_learning_rate = 0.4f;  // start low, so that the learner is unsure
  core.configure(settings);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  const float before = q(core, 1, "wipe_table");
  EXPECT_NEAR(before, 0.4f, 1e-6);
  const Question question = askAbout(window);
  ASSERT_EQ(question.proposed_scene, "wipe_table");
  EXPECT_EQ(question.kind, QuestionKind::kUncertain);
  HumanAnswer yes{question.id, AnswerValue::kYes, "", false};
  const Outcome o = core.answer(yes, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  // Uniform window: score' = score + learning_rate * (1 - score).
  EXPECT_NEAR(q(core, 1, "wipe_table"), before + settings.learning_rate * (1.0f - before), 1e-6);
  EXPECT_EQ(core.scenes()[0].positives, 2u);
  EXPECT_EQ(core.scenes()[0].interactions, 1u);
  EXPECT_EQ(core.counters().interactions, 1u);
}

TEST_F(UpdateRule, NoPushesTheProposalDownAndTheNamedSceneUp) {
  const WordsFrame shared = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  show(shared);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  // A window half made of unknown words: wipe_table scores 0.5, uncertain or novel.
  const WordsFrame other = frameOf({{1, kKindNoun, 1.0f}, {30, kKindVerb, 1.0f}});
  const Question question = askAbout(other);
  ASSERT_TRUE(question.id != 0);
  const float wipe_before = q(core, 1, "wipe_table");
  HumanAnswer no{question.id, AnswerValue::kNo, "do_nothing", false};
  if (question.proposed_scene.empty()) no.answer = AnswerValue::kYes;  // "yes, it is new: do_nothing"
  const Outcome o = core.answer(no, {}, now);
  ASSERT_TRUE(o.ok) << o.message;
  ASSERT_TRUE(core.hasScene("do_nothing"));
  EXPECT_LT(q(core, 1, "wipe_table"), wipe_before);  // pushed down (as proposal or as competitor)
  EXPECT_GT(q(core, 30, "do_nothing"), 0.9f);
  EXPECT_FLOAT_EQ(q(core, 2, "wipe_table"), 1.0f);  // not in the answered window: untouched
}

TEST_F(UpdateRule, YesPushesDownOnlyCompetitorsAboveTheFloor) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {3, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{4, kKindNoun, 1.0f}, {5, kKindNoun, 1.0f}, {6, kKindNoun, 1.0f}});
  const WordsFrame c = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {6, kKindNoun, 1.0f},
                                {7, kKindNoun, 1.0f}, {8, kKindNoun, 1.0f}, {9, kKindNoun, 1.0f}});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  show(c);
  // On scene_c's window scene_a scores 2/6 (>= floor 0.2), scene_b 1/6 (< floor).
  const std::vector<float> scores = core.matrix().scores(core.evidence());
  ASSERT_NEAR(scores[core.column("scene_a")], 2.0f / 6.0f, 1e-6);
  ASSERT_NEAR(scores[core.column("scene_b")], 1.0f / 6.0f, 1e-6);
  ASSERT_TRUE(core.label("scene_c", {}, now).ok);
  EXPECT_LT(q(core, 1, "scene_a"), 1.0f);
  EXPECT_LT(q(core, 2, "scene_a"), 1.0f);
  EXPECT_FLOAT_EQ(q(core, 3, "scene_a"), 1.0f);  // not in the window
  EXPECT_FLOAT_EQ(q(core, 6, "scene_b"), 1.0f);  // below the floor: left alone
}

TEST_F(UpdateRule, TransferPriorsInitialiseTheNewColumn) {
  // "clean_floor" learned with the knowledge graph's associations of its words: id 10 (wipe).
  const WordsFrame floor_window = frameOf({{40, kKindNoun, 1.0f}, {41, kKindVerb, 1.0f}});
  show(floor_window);
  ASSERT_TRUE(core.label("clean_floor", {{10, 0.8f}}, now).ok);
  EXPECT_NEAR(q(core, 10, "clean_floor"), settings.transfer_prior_scale * 0.8f, 1e-6);
  // A window with the associated word only already scores for clean_floor; without priors it would be 0.
  const std::vector<float> scores = core.matrix().scores({{10, 1.0f}});
  EXPECT_NEAR(scores[core.column("clean_floor")], 0.4f, 1e-6);
  const Outcome bad = core.label("x", {{1, 1.5f}}, now);
  EXPECT_FALSE(bad.ok);
}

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
  const float cosine = core.matrix().scores({{1, 1.0f}, {3, 1.0f}}, true)[0];
  EXPECT_NEAR(cosine, (1.0f + rate) / std::sqrt(2.0f * (1.0f + std::pow(0.5f * (1.0f - rate), 2.0f) + rate * rate)),
              1e-5);
}

TEST_F(CosineRule, AColumnHighOnSharedWordsDoesNotWinEveryWindow) {
  // scene_b's windows hold scene_a's words and more: under the mean rule scene_b would score 1 on
  // scene_a's window too; with cosines scene_a keeps it.
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}, {3, kKindNoun, 1.0f}, {4, kKindNoun, 1.0f}});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  FrameDecision d = feed(&core, a, 1, &now);
  EXPECT_GT(d.confidences[core.column("scene_a")], d.confidences[core.column("scene_b")]);
  EXPECT_NEAR(q(core, 1, "scene_a"), 1.0f, 1e-6);  // no competitor push-down (competitor_floor > 1)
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
  const float before = core.matrix().scores(core.evidence(), true)[0];
  const float q2 = q(core, 2, "wipe_table");
  ASSERT_TRUE(core.answer(HumanAnswer{question.id, AnswerValue::kNo, "", false}, {}, now).ok);
  EXPECT_LT(core.matrix().scores(core.evidence(), true)[0], before);
  EXPECT_FLOAT_EQ(q(core, 2, "wipe_table"), q2);  // a NO touches the window's states only
}

TEST_F(CosineRule, TransferPriorsSurviveTheFirstStep) {
  show(frameOf({{40, kKindNoun, 1.0f}, {41, kKindVerb, 1.0f}}));
  ASSERT_TRUE(core.label("clean_floor", {{10, 0.8f}, {41, 0.2f}}, now).ok);
  EXPECT_NEAR(q(core, 10, "clean_floor"), settings.transfer_prior_scale * 0.8f, 1e-6);
  EXPECT_NEAR(q(core, 41, "clean_floor"), 1.0f, 1e-6);  // a prior never lowers a seen state
  EXPECT_GT(core.matrix().scores({{10, 1.0f}}, true)[core.column("clean_floor")], 0.0f);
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
  const std::vector<float> raw_a = core.matrix().scores({{1, 1.0f}, {2, 1.0f}}, true);
  const std::vector<float> raw_b = core.matrix().scores({{3, 1.0f}, {2, 0.5f}}, true);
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
  const std::vector<float> after = core.matrix().scores({{3, 1.0f}, {2, 0.5f}}, true);
  d = feed(&core, b, 1, &now);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(d.confidences[c], after[c], 1e-6);
}

TEST_F(CosineRule, WindowsWithoutActivationAreNotAveragedInAndAGapStartsTheAverageAfresh) {
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame b = frameOf({{3, kKindNoun, 1.0f}, {2, kKindNoun, 0.5f}});
  const WordsFrame empty = frameOf({});
  show(a);
  ASSERT_TRUE(core.label("scene_a", {}, now).ok);
  show(b);
  ASSERT_TRUE(core.label("scene_b", {}, now).ok);
  settings.score_frames = 5;
  settings.gap_frames = 3;
  settings.asking.ask_after_frames = 1000;  // no questions: this is about the scores
  core.configure(settings);
  const std::vector<float> raw_a = core.matrix().scores({{1, 1.0f}, {2, 1.0f}}, true);
  const std::vector<float> raw_b = core.matrix().scores({{3, 1.0f}, {2, 0.5f}}, true);
  auto expectScores = [&](const FrameDecision& d, float share_a, const char* what) {
    for (std::size_t c = 0; c < 2; ++c)
      EXPECT_NEAR(d.confidences[c], share_a * raw_a[c] + (1.0f - share_a) * raw_b[c], 1e-6) << what << ", column " << c;
  };
  feed(&core, a, 5, &now);
  FrameDecision d = feed(&core, empty, 2, &now);  // shorter than a gap: the average so far stands
  EXPECT_FALSE(d.evidence) << "nothing seen: no evidence";
  expectScores(d, 1.0f, "held through two empty windows");
  d = feed(&core, b, 1, &now);
  EXPECT_TRUE(d.evidence);
  expectScores(d, 0.8f, "b's frame with four of a's, no zeros");
  feed(&core, a, 5, &now);
  d = feed(&core, empty, 3, &now);  // a gap
  d = feed(&core, b, 1, &now);
  expectScores(d, 0.0f, "after a gap, b's frame is judged on its own");
  EXPECT_EQ(d.decision, "scene_b");

  settings.gap_frames = 0;  // the rule until 2026-12-23: empty windows are averaged in as zeros
  core.configure(settings);
  feed(&core, a, 5, &now);
  feed(&core, empty, 3, &now);
  d = feed(&core, b, 1, &now);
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

// -------------------------------------------------------------- novelty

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
}

TEST(Novelty, UnknownMassRelativeToTheBestSceneCountsOtherScenesWords) {
  QMatrix m;
  m.addColumn();
  m.addColumn();
  m.set(1, 0, 1.0f);  // state 1 belongs to scene 0 ...
  m.set(2, 1, 1.0f);  // ... state 2 to scene 1
  const std::vector<ActiveState> window = {{1, 1.0f}, {2, 3.0f}};
  NoveltySettings settings;
  NoveltyMonitor any(settings);
  EXPECT_NEAR(any.unknownMass(m, window), 0.0f, 1e-6) << "every state is known to some scene";
  EXPECT_NEAR(any.unknownMass(m, window, 0), 0.75f, 1e-6) << "scene 0 knows a quarter of the mass";
  EXPECT_NEAR(any.unknownMass(m, window, 1), 0.25f, 1e-6);
  EXPECT_NEAR(any.update(m, window, {0.9f, 0.1f}).unknown_mass, 0.0f, 1e-6) << "weight 0: the old signal";
  settings.unknown_top_weight = 0.5f;
  NoveltyMonitor blended(settings);
  EXPECT_NEAR(blended.update(m, window, {0.9f, 0.1f}).unknown_mass, 0.375f, 1e-6) << "half of 0.75 (best: 0)";
  EXPECT_NEAR(blended.update(m, window, {0.1f, 0.9f}).unknown_mass, 0.125f, 1e-6) << "half of 0.25 (best: 1)";
  EXPECT_NEAR(blended.update(m, {{3, 1.0f}}, {0.0f, 0.0f}).unknown_mass, 1.0f, 1e-6) << "no best: the old signal";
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

// -------------------------------------------------------------- asking policy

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
  s.repeat_cooldown_novel = false;  // on: the next test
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
  EXPECT_TRUE(policy.step(f).ask) << "novelty still asks";
  f.novelty = 0.0f;
  f.now_s = 11.5;
  EXPECT_TRUE(policy.step(f).ask) << "after repeat_cooldown_s the doubt is asked again";
  policy.noteConfirmed(0, f.now_s);
  policy.scenesChanged();
  EXPECT_TRUE(policy.step(f).ask) << "columns changed: the confirmation is forgotten";
}

TEST(AskingPolicy, RepeatCooldownNovelAlsoHoldsBackTheNoveltyQuestionAboutTheNamedScene) {
  AskingSettings s;
  s.ask_after_frames = 1;
  s.cooldown_s = 0.0;
  s.repeat_cooldown_s = 10.0;
  s.repeat_cooldown_novel = true;
  AskingPolicy policy(s);
  PolicyFrame f;
  f.window_ready = true;
  f.top = 0;
  f.top_score = 0.3f;
  f.novelty = 0.9f;  // "this looks new to me (closest: scene 0)"
  f.now_s = 1.0;
  ASSERT_TRUE(policy.step(f).ask);
  policy.questionResolved(f.now_s);
  policy.noteConfirmed(0, f.now_s);  // the human named scene 0
  f.now_s = 2.0;
  EXPECT_FALSE(policy.step(f).ask) << "the human just said it is scene 0";
  EXPECT_EQ(policy.step(f).trigger, QuestionKind::kNone);
  f.top = 1;
  EXPECT_TRUE(policy.step(f).ask) << "new with another scene closest is another doubt";
  f.top = 0;
  f.now_s = 11.5;
  EXPECT_TRUE(policy.step(f).ask) << "after repeat_cooldown_s it is asked again";
  s.repeat_cooldown_novel = false;
  policy.configure(s);
  policy.noteConfirmed(0, f.now_s);
  EXPECT_TRUE(policy.step(f).ask) << "off: novelty asks during the repeat cool-down";
}

TEST_F(CosineRule, WithRepeatCooldownNovelANamedAnswerStartsTheRepeatCooldown) {
  // One scene learned; an unknown window is asked about as new and named as that scene. The
  // window stays novel (the answer's step is switched off), but the human just named it: with
  // the option it is not asked about again within repeat_cooldown_s; without it, it is.
  const WordsFrame a = frameOf({{1, kKindNoun, 1.0f}, {2, kKindNoun, 1.0f}});
  const WordsFrame odd = frameOf({{1, kKindNoun, 0.2f}, {30, kKindNoun, 1.0f}, {31, kKindNoun, 1.0f}});
  for (bool hold : {false, true}) {
    SCOPED_TRACE(hold ? "repeat_cooldown_novel" : "without it");
    QLearnerSettings with = settings;
    with.asking.repeat_cooldown_s = 10.0;
    with.asking.repeat_cooldown_novel = hold;
    core = QLearnerCore(with);
    ASSERT_TRUE(core.open("", &report, &error));
    show(a);
    ASSERT_TRUE(core.label("scene_a", {}, now).ok);
    with.learning_rate = 0.0f;  // the named answer below changes no column
    core.configure(with);
    const Question q = askAbout(odd);
    ASSERT_EQ(q.proposed_scene, "") << q.text;
    HumanAnswer named;
    named.question_id = q.id;
    named.answer = AnswerValue::kNo;
    named.scene_name = "scene_a";
    const Outcome o = core.answer(named, {}, now);
    ASSERT_TRUE(o.ok) << o.message;
    const double answered = now;
    FrameDecision d = feed(&core, odd, 50, &now);  // 5 s, past the 1-s cool-down
    EXPECT_EQ(d.question.has_value(), !hold);
    if (hold) {
      EXPECT_GT(d.novelty.score, with.asking.novelty_threshold) << "still novel, held back";
      d = feed(&core, odd, 70, &now);
      ASSERT_TRUE(d.question.has_value()) << "after repeat_cooldown_s it is asked again";
      EXPECT_GE(now - answered, with.asking.repeat_cooldown_s);
    }
  }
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

// A "what is it?" whose answer names a stable scene X leaves X stable (the learner claimed nothing
// about X); with miss_needs_confident_proposal false (the rule until 2026-12-22) it breaks X's run.
TEST(AskingPolicy, ANoveltyQuestionNamingAStableSceneKeepsItStableUnlessEveryMissCounts) {
  for (const bool confident_only : {true, false}) {
    QLearnerSettings s = testSettings();
    s.asking.miss_needs_confident_proposal = confident_only;
    QLearnerCore core(s);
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
    EXPECT_EQ(stable("wipe_table"), confident_only);
  }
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

// -------------------------------------------------------------- persistence

TEST(Persistence, RoundTripKeepsValuesNamesCountersAndStability) {
  TempDir dir;
  const std::string path = dir.file("sub/q.sqlite");  // the folder is created
  QLearnerSettings settings = testSettings();
  std::vector<std::tuple<std::uint32_t, std::size_t, float>> values;
  std::vector<SceneSummary> scenes;
  MemoryCounters counters;
  {
    QLearnerCore core(settings);
    OpenReport report;
    openOrFail(&core, path, &report);
    EXPECT_TRUE(report.created);
    EXPECT_FALSE(report.moved_aside);
    double now = 0.0;
    SyntheticStream stream(3);
    for (const std::string scene : {"wipe_table", "do_nothing", "wipe_table", "do_nothing"}) {
      for (int i = 0; i < 40; ++i) {
        FrameDecision d;
        std::string reason;
        ASSERT_TRUE(core.observe(stream.next(scene), now += 0.1, &d, &reason));
        if (d.question) {
          ASSERT_TRUE(core.answer(teacherAnswer(*d.question, scene), {}, now).ok);
        }
      }
    }
    ASSERT_TRUE(core.label("open door", {{77, 0.5f}}, now).ok);
    core.matrix().forEachValue([&](std::uint32_t id, std::size_t c, float v) { values.emplace_back(id, c, v); });
    scenes = core.scenes();
    counters = core.counters();
    ASSERT_TRUE(core.save().ok);
  }
  ASSERT_GE(scenes.size(), 3u);
  QLearnerCore reloaded(settings);
  OpenReport report;
  openOrFail(&reloaded, path, &report);
  EXPECT_FALSE(report.created);
  const std::vector<SceneSummary> loaded = reloaded.scenes();
  ASSERT_EQ(loaded.size(), scenes.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    EXPECT_EQ(loaded[i].name, scenes[i].name);
    EXPECT_EQ(loaded[i].interactions, scenes[i].interactions);
    EXPECT_EQ(loaded[i].positives, scenes[i].positives);
    EXPECT_EQ(loaded[i].negatives, scenes[i].negatives);
    EXPECT_EQ(loaded[i].stable, scenes[i].stable);
  }
  EXPECT_EQ(reloaded.counters().interactions, counters.interactions);
  EXPECT_EQ(reloaded.counters().labels, counters.labels);
  EXPECT_EQ(reloaded.counters().next_scene_id, counters.next_scene_id);
  std::size_t n = 0;
  reloaded.matrix().forEachValue([&](std::uint32_t, std::size_t, float) { ++n; });
  EXPECT_EQ(n, values.size());
  for (const auto& [id, c, v] : values) EXPECT_FLOAT_EQ(reloaded.matrix().value(id, c), v) << id << "," << c;
}

TEST(Persistence, ForgetRemovesTheColumnDurably) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core;
    openOrFail(&core, path);
    double now = 0.0;
    for (const std::string scene : {"wipe_table", "do_nothing", "open_door"}) {
      labelScene(&core, scene, &now);
    }
    const float door_open = q(core, 14, "open_door");
    const Outcome o = core.forget("do_nothing", now);
    ASSERT_TRUE(o.ok) << o.message;
    EXPECT_EQ(core.matrix().columns(), 2u);
    EXPECT_EQ(core.column("open_door"), 1u);
    EXPECT_FLOAT_EQ(q(core, 14, "open_door"), door_open);
    EXPECT_FALSE(core.forget("do_nothing", now).ok);
    const std::vector<SceneChange> events = core.takeEvents();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, SceneChange::kForgotten);
  }
  QLearnerCore core;
  openOrFail(&core, path);
  ASSERT_EQ(core.scenes().size(), 2u);
  EXPECT_EQ(core.scenes()[0].name, "wipe_table");
  EXPECT_EQ(core.scenes()[1].name, "open_door");
  EXPECT_GT(q(core, 14, "open_door"), 0.0f);
  // A new scene after a forget gets a fresh column and id.
  double now = 0.0;
  labelScene(&core, "take_phone", &now);
  EXPECT_EQ(core.column("take_phone"), 2u);
}

TEST(Persistence, ResetNeedsTheConfirmationAndKeepsABackup) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  QLearnerCore core;
  openOrFail(&core, path);
  double now = 0.0;
  labelScene(&core, "wipe_table", &now);
  EXPECT_FALSE(core.reset("erase all", now).ok);
  EXPECT_FALSE(core.reset("", now).ok);
  EXPECT_EQ(core.scenes().size(), 1u);
  const Outcome o = core.reset("erase all scenes", now);
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_TRUE(core.scenes().empty());
  EXPECT_EQ(core.matrix().rows(), 0u);
  std::string backup;
  for (const std::string& e : dir.entries())
    if (e.find("q.sqlite.reset-") == 0) backup = dir.file(e);
  ASSERT_FALSE(backup.empty()) << "no backup file";
  QLearnerCore from_backup;
  openOrFail(&from_backup, backup);
  EXPECT_TRUE(from_backup.hasScene("wipe_table"));
  QLearnerCore reopened;
  openOrFail(&reopened, path);
  EXPECT_TRUE(reopened.scenes().empty());
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string movedAsideFile(const TempDir& dir) {
  for (const std::string& e : dir.entries())
    if (e.find(".corrupt-") != std::string::npos && e.find("-wal") == std::string::npos &&
        e.find("-shm") == std::string::npos)
      return dir.file(e);
  return "";
}

TEST(Persistence, AGarbageFileIsMovedAsideNeverOverwritten) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  const std::string garbage = "this is not an SQLite database, but somebody's precious file\n";
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 100; ++i) out << garbage;
  }
  const std::string original = readAll(path);
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_TRUE(report.moved_aside);
  EXPECT_TRUE(report.created);
  EXPECT_FALSE(report.problem.empty());
  ASSERT_EQ(movedAsideFile(dir), report.moved_to);
  EXPECT_EQ(readAll(report.moved_to), original) << "the bad file's bytes are kept";
  double now = 0.0;
  feed(&core, frameOf(kScenes.at("wipe_table")), 1, &now);
  EXPECT_TRUE(core.label("wipe_table", {}, now).ok) << "the fresh database works";
}

// Runs sql on the database file at path (a tampering, or an old schema), outside any learner.
void execSql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(db);
}

TEST(Persistence, InconsistentDatabasesAreMovedAside) {
  const std::vector<std::string> tamperings = {
      "UPDATE q_values SET value = 2.0",                    // Q value outside [0, 1]
      "UPDATE scenes SET name = 'Bad Name!'",               // invalid stored name
      "UPDATE meta SET value = '99' WHERE key = 'schema_version'",
      "UPDATE scenes SET column_index = 5",                  // columns not 0..n-1
      "DROP TABLE meta",
  };
  for (const std::string& sql : tamperings) {
    TempDir dir;
    const std::string path = dir.file("q.sqlite");
    {
      QLearnerCore core;
      openOrFail(&core, path);
      double now = 0.0;
      labelScene(&core, "wipe_table", &now);
    }
    execSql(path, sql);
    QLearnerCore core;
    OpenReport report;
    openOrFail(&core, path, &report);
    EXPECT_TRUE(report.moved_aside) << sql;
    EXPECT_TRUE(core.scenes().empty()) << sql;
    EXPECT_TRUE(fs::exists(report.moved_to)) << sql;
  }
}

TEST(Persistence, AnEmptyFileIsANewDatabase) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::ofstream(path).close();
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_TRUE(report.created);
  EXPECT_FALSE(report.moved_aside);
}

TEST(Persistence, AnUnusableFolderIsAnError) {
  QLearnerCore core;
  OpenReport report;
  std::string error;
  EXPECT_FALSE(core.open("/proc/bala_no_such_folder/q.sqlite", &report, &error));
  EXPECT_FALSE(error.empty());
}

// The deterministic update sequence of the kill test: label i of a varying window.
void killTestStep(QLearnerCore* core, int i, double* now) {
  static const char* names[] = {"wipe_table", "do_nothing", "open_door"};
  std::vector<Word> words = kScenes.at(names[i % 3]);
  words.push_back(Word{static_cast<std::uint32_t>(1000 + i), kKindNoun, 0.5f});  // every update touches a new row
  feed(core, frameOf(words), kEvidence, now);
  const Outcome o = core->label(names[i % 3], {}, *now);
  if (!o.ok) std::abort();
}

TEST(Persistence, AKillBetweenTwoUpdatesLosesAtMostTheUnacknowledgedOne) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fd[0]);
    QLearnerCore core;
    OpenReport report;
    std::string error;
    if (!core.open(path, &report, &error)) _exit(2);
    double now = 0.0;
    for (int i = 0;; ++i) {
      killTestStep(&core, i, &now);
      const std::int32_t acknowledged = i + 1;  // committed: acknowledge it
      if (write(pipe_fd[1], &acknowledged, sizeof(acknowledged)) != sizeof(acknowledged)) _exit(3);
    }
  }
  close(pipe_fd[1]);
  std::int32_t acknowledged = 0, value = 0;
  while (acknowledged < 25 && read(pipe_fd[0], &value, sizeof(value)) == sizeof(value)) acknowledged = value;
  kill(child, SIGKILL);  // somewhere in the middle of the next update
  int status = 0;
  waitpid(child, &status, 0);
  while (read(pipe_fd[0], &value, sizeof(value)) == sizeof(value)) acknowledged = value;  // acks before the kill
  close(pipe_fd[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended on its own";
  ASSERT_GE(acknowledged, 25);

  QLearnerCore reloaded;
  OpenReport report;
  openOrFail(&reloaded, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  const std::uint64_t kept = reloaded.counters().labels;
  EXPECT_GE(kept, static_cast<std::uint64_t>(acknowledged)) << "an acknowledged update was lost";
  EXPECT_LE(kept, static_cast<std::uint64_t>(acknowledged) + 1);
  // The reloaded memory equals exactly `kept` updates replayed in RAM.
  QLearnerCore replay;
  openOrFail(&replay, "");
  double now = 0.0;
  for (int i = 0; i < static_cast<int>(kept); ++i) killTestStep(&replay, i, &now);
  std::size_t n = 0, m = 0;
  replay.matrix().forEachValue([&](std::uint32_t id, std::size_t c, float v) {
    ++n;
    EXPECT_FLOAT_EQ(reloaded.matrix().value(id, c), v) << id << "," << c;
  });
  reloaded.matrix().forEachValue([&](std::uint32_t, std::size_t, float) { ++m; });
  EXPECT_EQ(n, m);
  ASSERT_EQ(reloaded.scenes().size(), replay.scenes().size());
  for (std::size_t i = 0; i < replay.scenes().size(); ++i)
    EXPECT_EQ(reloaded.scenes()[i].positives, replay.scenes()[i].positives);
}


// -------------------------------------------------------------- episodic memory (verb vectors)

// A frame of `scene`'s words carrying a verb vector.
WordsFrame frameWithVector(const std::string& scene, const std::vector<float>& vector) {
  WordsFrame frame = frameOf(kScenes.at(scene));
  frame.verb_vector = vector;
  return frame;
}

std::vector<float> axis(std::size_t dim, std::size_t i, float tilt = 0.0f) {
  std::vector<float> v(dim, 0.0f);
  v[i] = 1.0f;
  v[(i + 1) % dim] = tilt;
  return v;
}

// Shows a scene's words with this verb vector for an answer's evidence, then labels it (the
// memory remembers the vector as the scene).
void labelLook(QLearnerCore* core, const std::string& scene, const std::vector<float>& vector, double* now) {
  feed(core, frameWithVector(scene, vector), kEvidence, now);
  ASSERT_TRUE(core->label(scene, {}, *now).ok);
}

QLearnerSettings memorySettings() {
  QLearnerSettings s = testSettings();
  s.novelty.weight_memory = 1.0f;
  s.asking.ask_after_frames = 1000;  // labels only, unless a test asks
  return s;
}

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
  EXPECT_FALSE(other.other_remembered) << "do_nothing is not stable: its memory vetoes nothing yet";
  EXPECT_EQ(other.decision, "");
  EXPECT_EQ(other.trigger, QuestionKind::kUncertain);
  // Far from every remembered vector.
  const FrameDecision far = feed(&core, frameWithVector("wipe_table", axis(8, 5)), 20, &now);
  EXPECT_FALSE(far.top_remembered);
  EXPECT_FALSE(far.other_remembered);
  EXPECT_EQ(far.decision, "");
  // Without a vector.
  const FrameDecision none = feed(&core, frameOf(kScenes.at("wipe_table")), 20, &now);
  EXPECT_FALSE(none.top_remembered);
  EXPECT_EQ(none.decision, "");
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

// A frame remembered as a stable scene other than the best one raises no "Is this <best>?"
// (memory_vetoes_proposal); off, the confirmation is asked.
TEST(EpisodicMemory, AFrameRememberedAsAnotherStableSceneIsNotAskedAbout) {
  for (bool veto : {true, false}) {
    SCOPED_TRACE(veto ? "veto on" : "veto off");
    QLearnerSettings s = memorySettings();
    s.asking.ask_after_frames = kEvidence + 3;  // the frames before a label ask nothing
    s.asking.cooldown_s = 0.0;
    s.asking.memory_vetoes_proposal = veto;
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
    EXPECT_EQ(d.decision, "wipe_table") << "the decision is still the scores'";
    if (veto) {
      EXPECT_TRUE(d.other_remembered);
      EXPECT_FALSE(d.question.has_value()) << "remembered as the stable do_nothing: no \"Is this wipe_table?\"";
      // Its own look: wipe_table is confirmed as before.
      const FrameDecision own = feed(&core, frameWithVector("wipe_table", axis(8, 0, 0.1f)), 20, &now);
      EXPECT_FALSE(own.other_remembered);
      ASSERT_TRUE(own.question.has_value());
      EXPECT_EQ(own.question->kind, QuestionKind::kConfirm);
    } else {
      ASSERT_TRUE(d.question.has_value());
      EXPECT_EQ(d.question->kind, QuestionKind::kConfirm);
    }
  }
}

// A frame the episodic memory remembers as another scene than the best one proposes nothing:
// no "Is this X?", uncertain or confirm; "this looks new" is still asked, and the rule can be off.
TEST(AskingPolicy, AFrameRememberedAsAnotherSceneProposesNothing) {
  AskingSettings settings;
  settings.memory_vetoes_proposal = true;
  AskingPolicy policy(settings);
  PolicyFrame f = readyFrame(0.45f, 0.3f, true);
  ASSERT_EQ(policy.trigger(f), QuestionKind::kUncertain);
  f.other_remembered = true;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "the memory contradicts the proposal";
  f.top_score = 0.8f;
  f.top_stable = false;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNone) << "no confirmation either";
  f.novelty = 0.9f;
  EXPECT_EQ(policy.trigger(f), QuestionKind::kNovel) << "a novel frame is still asked about";
  f.novelty = 0.0f;
  settings.memory_vetoes_proposal = false;
  policy.configure(settings);
  EXPECT_EQ(policy.trigger(f), QuestionKind::kConfirm) << "off: the rule before";
  // A streak of such frames never asks.
  settings.memory_vetoes_proposal = true;
  settings.ask_after_frames = 3;
  policy.configure(settings);
  for (int i = 0; i < 10; ++i) {
    f.now_s = 0.1 * i;
    EXPECT_FALSE(policy.step(f).ask);
  }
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

// A run of "this looks new" frames is not restarted when the closest known scene changes
// (same_top_streak_novel false): the question proposes no scene. A run of doubts about a best
// scene that keeps changing still is, and so is the novel run with same_top_streak_novel.
TEST(AskingPolicy, ARunOfNovelFramesSurvivesAChangeOfTheClosestScene) {
  for (const bool novel_too : {false, true}) {
    SCOPED_TRACE(novel_too ? "same_top_streak_novel" : "default");
    AskingSettings settings;
    settings.ask_after_frames = 4;
    settings.same_top_streak_novel = novel_too;
    AskingPolicy policy(settings);
    PolicyFrame f = readyFrame(0.2f, 0.1f, false);
    f.novelty = 0.9f;
    bool asked = false;
    int frames = 0;
    for (; frames < 12 && !asked; ++frames) {
      f.now_s = 0.1 * frames;
      f.top = frames % 2;  // the closest scene alternates
      asked = policy.step(f).ask;
    }
    if (novel_too) {
      EXPECT_FALSE(asked);
    } else {
      EXPECT_TRUE(asked);
      EXPECT_EQ(frames, settings.ask_after_frames);
    }
  }
  AskingPolicy policy;  // uncertain frames whose best scene alternates never ask
  PolicyFrame f = readyFrame(0.45f, 0.05f, false);
  for (int i = 0; i < 100; ++i) {
    f.now_s = 0.1 * i;
    f.top = i % 2;
    EXPECT_FALSE(policy.step(f).ask) << i;
  }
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

TEST(Persistence, RememberedVectorsSurviveARestartAndGoWithAForgottenScene) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  float far_before = 0.0f;
  {
    QLearnerCore core(memorySettings());
    openOrFail(&core, path);
    double now = 0.0;
    labelLook(&core, "wipe_table", axis(8, 0), &now);
    labelLook(&core, "do_nothing", axis(8, 4), &now);
    far_before = feed(&core, frameWithVector("wipe_table", axis(8, 2, 1.0f)), 1, &now).novelty.far_from_memory;
  }
  QLearnerCore core(memorySettings());
  openOrFail(&core, path);
  ASSERT_EQ(core.episodes().columns(), 2u);
  EXPECT_EQ(core.episodes().exemplars(core.column("wipe_table")).size(), static_cast<std::size_t>(kEvidence));
  EXPECT_EQ(core.episodes().exemplars(core.column("do_nothing")).size(), static_cast<std::size_t>(kEvidence));
  double now = 10.0;
  EXPECT_FLOAT_EQ(feed(&core, frameWithVector("wipe_table", axis(8, 2, 1.0f)), 1, &now).novelty.far_from_memory,
                  far_before);
  ASSERT_TRUE(core.forget("wipe_table", now).ok);
  QLearnerCore reopened(memorySettings());
  openOrFail(&reopened, path);
  ASSERT_EQ(reopened.episodes().columns(), 1u);
  EXPECT_EQ(reopened.episodes().size(), static_cast<std::size_t>(kEvidence));
}

TEST(Persistence, ASchemaVersion1MemoryIsUpgradedInPlaceAndKeepsItsScenes) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core;
    openOrFail(&core, path);
    double now = 0.0;
    labelScene(&core, "wipe_table", &now);
  }
  execSql(path, "DROP TABLE exemplars; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  QLearnerCore core(memorySettings());
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  ASSERT_EQ(core.scenes().size(), 1u);
  double now = 1.0;
  feed(&core, frameWithVector("wipe_table", axis(8, 0)), kEvidence, &now);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);  // the upgraded file stores vectors
  QLearnerCore reopened;
  openOrFail(&reopened, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  EXPECT_EQ(reopened.episodes().size(), static_cast<std::size_t>(kEvidence));
}

TEST(Persistence, AMalformedRememberedVectorMovesTheMemoryAside) {
  for (const char* sql : {"UPDATE exemplars SET vector = x'0000'", "UPDATE exemplars SET scene_id = 99",
                          "UPDATE exemplars SET vector = x'0000c07f0000803f'"}) {  // too short; no scene; a NaN
    TempDir dir;
    const std::string path = dir.file("q.sqlite");
    {
      QLearnerCore core(memorySettings());
      openOrFail(&core, path);
      double now = 0.0;
      labelLook(&core, "wipe_table", axis(8, 0), &now);
    }
    execSql(path, sql);
    QLearnerCore core;
    OpenReport report;
    openOrFail(&core, path, &report);
    EXPECT_TRUE(report.moved_aside) << sql;
    EXPECT_NE(report.problem.find("exemplar"), std::string::npos) << report.problem;
    EXPECT_TRUE(fs::exists(report.moved_to)) << sql;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
