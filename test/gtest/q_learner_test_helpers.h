// Test data and helpers shared by the gtests of the ROS-free q_learner core (test_q_*.cpp):
// synthetic scenes and a stream of their words, a simulated teacher, test settings, feeding
// frames and labelling, the verb vectors of the episodic memory, the UpdateRule fixture, and
// temporary folders and SQL tamperings for the persistence tests.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "bala/q_learner/q_learner_core.h"

namespace bala {
namespace q_test {

struct Word {
  std::uint32_t id;
  std::uint8_t kind;
  float weight;
};

inline WordsFrame frameOf(const std::vector<Word>& words, double span_s = 1.0) {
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
inline const std::map<std::string, std::vector<Word>> kScenes = {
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
inline HumanAnswer teacherAnswer(const Question& q, const std::string& truth) {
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

inline QLearnerSettings testSettings() {
  QLearnerSettings s;
  s.asking.ask_after_frames = 3;
  s.asking.cooldown_s = 1.0;
  s.score_frames = 1;  // the rules below are stated on one frame's scores (smoothing: its own test)
  s.follow_through_s = 0.0;  // an update is the answer's or the label's only (follow-through: its own test)
  return s;
}

// The update rule with every kind counted and larger steps: the formulas of q_learner_core.h on
// synthetic windows of nouns, verbs and associated states.
inline QLearnerSettings updateRuleSettings() {
  QLearnerSettings s = testSettings();
  s.noun_factor = 1.0f;
  s.associated_factor = 0.5f;
  s.learning_rate = 0.5f;
  s.negative_learning_rate = 0.5f;
  return s;
}

// Windows averaged into the evidence of an answer or a label (the default settings).
inline const int kEvidence = QLearnerSettings().evidence_frames;

// Feeds `frames` copies of a window, one per 100 ms from *now; returns the last decision.
inline FrameDecision feed(QLearnerCore* core, const WordsFrame& frame, int frames, double* now) {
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
inline void openOrFail(QLearnerCore* core, const std::string& path, OpenReport* report_out = nullptr,
                       OnCorruptMemory on_corrupt = OnCorruptMemory::kRefuse) {
  OpenReport report;
  std::string error;
  ASSERT_TRUE(core->open(path, &report, &error, on_corrupt)) << error;
  if (report_out) *report_out = report;
}

// A fresh folder per test under /tmp, removed afterwards.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/bala_q_test_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::string path_;
};

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs sql on the database file at path (a tampering, or an old schema), outside any learner.
inline void execSql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(db);
}

// Shows a synthetic scene's window for the evidence length and labels it.
inline void labelScene(QLearnerCore* core, const std::string& scene, double* now) {
  feed(core, frameOf(kScenes.at(scene)), kEvidence, now);
  const Outcome outcome = core->label(scene, {}, *now);
  ASSERT_TRUE(outcome.ok) << outcome.message;
}

inline float q(const QLearnerCore& core, std::uint32_t id, const std::string& scene) {
  return core.matrix().value(id, core.column(scene));
}

// The fixture of the update rule's tests (the UpdateRule suite; CosineRule derives from it): a
// RAM-only core under rule()'s settings, a clock, and ways to show, ask about and stream windows.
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
  virtual QLearnerSettings rule() const { return updateRuleSettings(); }
  QLearnerSettings settings;
  QLearnerCore core;
  OpenReport report;
  std::string error;
  double now = 0.0;
};

// A frame of `scene`'s words carrying a verb vector.
inline WordsFrame frameWithVector(const std::string& scene, const std::vector<float>& vector) {
  WordsFrame frame = frameOf(kScenes.at(scene));
  frame.verb_vector = vector;
  return frame;
}

inline std::vector<float> axis(std::size_t dim, std::size_t i, float tilt = 0.0f) {
  std::vector<float> v(dim, 0.0f);
  v[i] = 1.0f;
  v[(i + 1) % dim] = tilt;
  return v;
}

// Shows a scene's words with this verb vector for an answer's evidence, then labels it (the
// memory remembers the vector as the scene).
inline void labelLook(QLearnerCore* core, const std::string& scene, const std::vector<float>& vector, double* now) {
  feed(core, frameWithVector(scene, vector), kEvidence, now);
  ASSERT_TRUE(core->label(scene, {}, *now).ok);
}

inline QLearnerSettings memorySettings() {
  QLearnerSettings s = testSettings();
  s.novelty.weight_memory = 1.0f;
  s.asking.ask_after_frames = 1000;  // labels only, unless a test asks
  return s;
}

}  // namespace q_test
}  // namespace bala
