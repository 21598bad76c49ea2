// The ROS-free heart of q_learner: a dynamic Q matrix over word states, a decision and a
// novelty score every frame, the asking policy, reward updates from the human's answers,
// labels, forgetting, and SQLite persistence (one transaction per update).
//
// The rule it follows, frame by frame and answer by answer, is doc/decision_rule.md; the reasons
// and measurements behind each part are in doc/learner.md. observe() and answer() run the page's
// steps in its order; the pure ones are units of their own: ScoreAverage (score_average.h),
// rankScenes and decide (scene_decision.h), matchMemory (memory_match.h), NoveltyMonitor
// (novelty.h), lookDrift (look_drift.h), AskingPolicy (asking_policy.h), planAnswer
// (answer_plan.h). An update is collected first and applied only once the store has committed it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "bala/q_learner/answer_plan.h"
#include "bala/q_learner/asking_policy.h"
#include "bala/q_learner/episodic_memory.h"
#include "bala/q_learner/novelty.h"
#include "bala/q_learner/q_matrix.h"
#include "bala/q_learner/q_store.h"
#include "bala/q_learner/scene_decision.h"
#include "bala/q_learner/score_average.h"
#include "bala/q_learner/validation.h"

namespace bala {

struct QLearnerSettings {
  // Window: activation = weight x factor of the state's kind.
  float noun_factor = 0.0f;         // the stand-in's nouns barely differ between scenes (doc/learner.md)
  float verb_factor = 1.0f;
  float associated_factor = 0.0f;  // reached through the knowledge graph, not seen (doc/learner.md)
  int evidence_frames = 5;         // windows averaged into the evidence an answer or label rewards
  int score_frames = 20;           // frames whose scene scores are averaged (decision, questions, novelty)
  // Update rule.
  float learning_rate = 0.3f;             // share of the step toward the window's pattern a YES takes
  float negative_learning_rate = 0.2f;    // share of the prediction error a NO corrects
  float new_scene_learning_rate = 1.0f;   // share the first example of a new scene corrects
  float transfer_prior_scale = 0.5f;      // Q value of a transfer prior with weight 1
  // Questions.
  double question_timeout_s = 10.0;  // time the human has (sent with the question)
  double answer_grace_s = 2.0;       // extra wait for the transport before the question expires
  double demonstration_s = 5.0;      // frames gathered after "I will demonstrate"
  double follow_through_s = 5.0;     // after a confirmed scene: its next frames, while it stays best, at most this long (0: off)
  float follow_through_novelty = 0.7f;  // a frame whose novelty reaches this ends the follow-through (> 1: never)
  std::size_t max_states = 1000000;  // rows of the Q matrix at most (memory bound)
  std::size_t exemplars_per_scene = 100;  // verb vectors the episodic memory keeps per scene (0: none)
  int memory_frames = 5;  // frames before a question whose verb vectors its answer stores (at least evidence_frames' worth)
  NoveltySettings novelty;
  AskingSettings asking;
};

struct Question {
  std::uint32_t id = 0;
  QuestionKind kind = QuestionKind::kNone;
  std::string text;                     // the question as a sentence
  std::string proposed_scene;           // "" for a novelty question
  std::vector<std::string> candidates;  // other scenes considered, best first
  double timeout_s = 0.0;
  double stamp_s = 0.0;                 // stamp of the newest frame of the window asked about
};

struct FrameDecision {
  std::vector<std::string> scenes;  // column order
  std::vector<float> confidences;   // per scene, in [0, 1]
  std::vector<bool> stable;         // per scene: the stopping rule holds
  std::string decision;             // "" when none is confident
  float decision_confidence = 0.0f;
  NoveltyParts novelty;
  bool evidence = false;  // the window had activation; false: nothing seen to judge
  bool top_remembered = false;  // the verb vector is within memory_near of one of the best scene's exemplars
  float look_drift = -1.0f;  // cosine distance of the verb vector to the one look_drift_frames frames earlier (-1: none; max_look_drift)
  bool verb_vector_mismatch = false;  // the frame's verb vector is not the remembered vectors' length: not used
  Waiting waiting = Waiting::kNothing;
  QuestionKind trigger = QuestionKind::kNone;
  std::uint64_t interactions = 0;
  std::optional<Question> question;  // ask this now (the learner now waits for its answer)
};

struct Outcome {
  bool ok = false;
  std::string message;  // what changed, or why nothing did
};

// A change of the learned scenes, for the knowledge graph and the logs.
struct SceneChange {
  enum Kind : std::uint8_t { kLearned = 0, kReinforced = 1, kForgotten = 2, kReset = 3 };
  Kind kind = kLearned;
  std::string scene;
  std::vector<ActiveState> window;  // the rewarded window (empty for forgotten / reset)
};

struct SceneSummary {
  std::string name;
  std::uint32_t interactions = 0, positives = 0, negatives = 0;
  bool stable = false;
};

class QLearnerCore {
 public:
  explicit QLearnerCore(const QLearnerSettings& settings = QLearnerSettings());

  // Opens (or creates) the memory at path and loads it; "" keeps the memory in RAM only.
  // A file that fails its checks is refused, repaired or moved aside as on_corrupt says (report
  // says which). False when no memory can be used, a refused one included.
  bool open(const std::string& path, OpenReport* report, std::string* error,
            OnCorruptMemory on_corrupt = OnCorruptMemory::kRefuse);
  void configure(const QLearnerSettings& settings);
  const QLearnerSettings& settings() const { return settings_; }

  // One SceneWords message at time now_s: validates, scores, decides, maybe asks.
  // A refused frame returns false with a reason and changes nothing.
  bool observe(const WordsFrame& frame, double now_s, FrameDecision* out, std::string* reason);
  // Expires an outstanding question whose deadline passed (no frames needed). True if one expired.
  bool tick(double now_s);

  // The human's answer to the outstanding question (refused unless its id matches).
  // priors: transfer priors for a new scene the answer names (see label()).
  Outcome answer(const HumanAnswer& answer, const TransferPriors& priors, double now_s);
  // The question could not be delivered (no teacher, call failed): resolved, nothing learned.
  Outcome abandonQuestion(std::uint32_t question_id, double now_s, const std::string& why);
  // "This is scene `name`, now": a positive reward on the latest window; a new name grows a column.
  Outcome label(const std::string& name, const TransferPriors& priors, double now_s);
  Outcome forget(const std::string& name, double now_s);
  static constexpr const char* kResetConfirmation = "erase all scenes";
  Outcome reset(const std::string& confirm, double now_s);
  Outcome save();

  std::vector<SceneSummary> scenes() const;
  bool hasScene(const std::string& name) const { return column_of_.count(name) != 0; }
  std::optional<Question> outstandingQuestion() const;
  const MemoryCounters& counters() const { return counters_; }
  const QMatrix& matrix() const { return q_; }
  const EpisodicMemory& episodes() const { return episodes_; }
  std::size_t column(const std::string& name) const { return column_of_.at(name); }
  const std::string& path() const { return path_; }
  std::vector<SceneChange> takeEvents();
  // The latest valid window (after kind factors and merging duplicate ids).
  const std::vector<ActiveState>& lastWindow() const;
  // The mean of the last evidence_frames windows: what an answer or a label rewards.
  std::vector<ActiveState> evidence() const;

 private:
  using Vectors = std::vector<EpisodicMemory::Vector>;
  struct Pending {  // an outstanding question
    Question question;
    std::vector<ActiveState> window;
    Vectors vectors;  // the verb vectors of the window's frames (the evidence)
    std::vector<float> scores;  // per column when asked (a scene labelled since then has none)
    double deadline_s = 0.0;
    // The column's score when the question was asked; 0 for a scene learned after it.
    float scoreOf(std::size_t column) const { return column < scores.size() ? scores[column] : 0.0f; }
  };
  struct GatheredFrames {  // windows gathered as one scene (a demonstration, a follow-through)
    std::string scene;
    double until_s = 0.0;
    std::unordered_map<std::uint32_t, double> activation_sum;
    int frames = 0;
    Vectors vectors;  // the frames' unit verb vectors (those that had one)
    void add(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& vector);
    std::vector<ActiveState> mean() const;  // the mean window, by state id
  };
  class ChangeBuilder;

  // The frame's steps (doc/decision_rule.md, "Every frame").
  std::vector<ActiveState> buildWindow(const WordsFrame& frame) const;
  // The window's scores, averaged over the last score_frames frames.
  std::vector<float> averagedScores(const std::vector<ActiveState>& window);
  // The frame's verb vector at unit length, or empty (none, or not the remembered vectors' length).
  EpisodicMemory::Vector unitVerbVector(const WordsFrame& frame) const;
  // What a frame reports before its decision: the scenes, their scores and stability, the novelty.
  FrameDecision reportFrame(const WordsFrame& frame, const std::vector<ActiveState>& window,
                            const std::vector<float>& scores, const NoveltyParts& novelty) const;
  // Keeps the frame's window and verb vector among the recent ones (evidence, memory, look drift).
  void keepRecent(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& unit);
  // Adds the frame to a running demonstration or follow-through, or ends it.
  void gatherFrame(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& unit, int top, float novelty,
                   double now_s);
  int lookDriftFrames() const { return std::max(1, settings_.asking.look_drift_frames); }
  // The trigger, the streak and, when due, the question (steps 6 and 7), from the frame's report.
  void triggerAndAsk(const SceneRanking& ranking, double stamp_s, double now_s, FrameDecision* out);
  Question makeQuestion(QuestionKind kind, const SceneRanking& ranking);

  // The answer's steps (doc/decision_rule.md, "Every answer").
  // The scene's score when the question was asked (0 for "" or a scene learned since).
  float scoreWhenAsked(const Pending& pending, const std::string& scene) const;
  // The Q update: a prototype (YES) or error (NO) step on the proposed scene, then the named scene.
  void updateQ(ChangeBuilder* change, const AnswerPlan& plan, const Pending& pending, const TransferPriors& priors);
  // The stopping rule's run of YES answers, and the repeat cool-down of a YES.
  void updateStability(ChangeBuilder* change, const AnswerPlan& plan, const Pending& pending, double now_s);
  // Gathers the next frames as `scene`: a demonstration when offered, else a follow-through.
  // Returns what the answer's message adds ("" for a follow-through).
  std::string startFollowThrough(const std::string& scene, bool demonstration, double now_s);

  // The unit verb vectors of the last `frames` frames (those that had one).
  Vectors recentVectors(int frames) const;
  bool commit(const MemoryChange& change, std::string* error);
  // A prototype step for `name` on window (a new column with its transfer priors if it is new);
  // returns its column.
  std::size_t learnNamed(ChangeBuilder* change, const std::string& name, const std::vector<ActiveState>& window,
                         const TransferPriors& priors);
  void resolveQuestion(double now_s, bool answered = true);
  // After the Q matrix changed (old scores no longer compare).
  void clearScoreHistory();
  void finishDemonstration(double now_s);
  // Learns the frames gathered since the answer as the confirmed scene (prototype step at learning_rate).
  void finishFollowThrough();
  std::string sceneList() const;

  QLearnerSettings settings_;
  QMatrix q_;
  std::vector<SceneRecord> scenes_;                      // column order
  std::unordered_map<std::string, std::size_t> column_of_;
  MemoryCounters counters_;
  std::unique_ptr<QStore> store_;  // null: RAM only
  std::string path_;
  NoveltyMonitor novelty_;
  AskingPolicy policy_;
  std::optional<Pending> pending_;
  std::optional<GatheredFrames> demonstration_;
  std::optional<GatheredFrames> follow_;  // frames after a YES or a named answer, gathered while the scene stays best
  std::deque<std::vector<ActiveState>> recent_;  // the last evidence_frames windows
  // unit verb vectors of the last max(evidence_frames, memory_frames, look_drift_frames + 1) frames (empty: none)
  std::deque<EpisodicMemory::Vector> recent_vectors_;
  EpisodicMemory episodes_;
  ScoreAverage score_average_;  // the last score_frames frames' raw scores
  std::string last_decision_;
  std::vector<SceneChange> events_;
};

}  // namespace bala
