// When q_learner asks the human, designed against two anchors:
//  * active learning (uncertainty sampling with a threshold, plus a stopping criterion):
//    ask when the best scene is not clearly ahead (its score below decision_threshold, or its
//    margin over the second below decision_margin); ask to confirm a confident decision only
//    until the scene is stable (stable_after_yes confident YES answers in a row), then stop;
//    a frame the episodic memory remembers as the best scene (within memory_near of one of its
//    vectors) is doubted only below remembered_decision_threshold (doc/learner.md, "Remembered looks");
//  * open-set recognition: ask "what is this?" when the novelty score passes its threshold,
//    instead of forcing the window onto a known scene, once the look holds still (the verb
//    vector's drift over look_drift_frames at most max_look_drift): a person on the move is not
//    yet showing a scene, and nobody can name a walk.
// Questions stay few: some trigger must hold for ask_after_frames frames in a row with the same
// best scene (a sliding window between two known scenes is briefly uncertain, and a stream whose
// best scene keeps changing is moving between scenes, not showing one: same_top_streak; this
// holds for a run of "this looks new" frames too, whose closest scene must stay the same; the
// question asked is the one of the last frame, since doubt often alternates between "uncertain"
// and "novel"), never while a question is outstanding, never within cooldown_s of the last one
// (unanswered_cooldown_s after one the human could not answer: live, those are asked while the
// person walks between scenes, and the next seconds are more of the walk), never while the window
// has no activation, and not "Is this X?" again within repeat_cooldown_s of a YES about X while X
// is still the best scene (the human just said so; without it, live on the stand-in, the learner
// asks "Is this wipe_table?" again and again within one performance). "This looks new to me
// (closest: X)" is not held back by that cool-down.
#pragma once

#include <cstdint>
#include <string>

#include "bala/q_learner/q_store.h"

namespace bala {

// What the learner is waiting for (values match bala/SceneBelief's WAITING_* constants).
enum class Waiting : std::uint8_t { kNothing = 0, kAnswer = 1, kCooldown = 2, kWindow = 3, kDemonstration = 4 };

enum class QuestionKind : std::uint8_t {
  kNone = 0,
  kNovel,      // "I do not know this scene: what is it?" (proposed scene "")
  kUncertain,  // "Is this X?" while X is not clearly ahead
  kConfirm,    // "Is this X?" while X is decided but not yet stable
};
const char* questionKindName(QuestionKind kind);

struct AskingSettings {
  float decision_threshold = 0.5f;  // the best scene must score at least this to be decided
  // ... or only this (when lower) when the frame's verb vector lies within memory_near of one of
  // that scene's remembered vectors: a scene of several looks (a person idling, then the empty
  // room) has one Q column that matches no single look fully, and the memory shows which it is
  float remembered_decision_threshold = 0.4f;
  float decision_margin = 0.15f;    // ... and lead the second by at least this
  float novelty_threshold = 0.4f;   // novelty at or above this: "none of the scenes I know"
  int ask_after_frames = 30;        // a trigger must hold this many frames in a row (3 s at 10 Hz)
  double cooldown_s = 3.0;          // seconds after a question is resolved before the next
  double unanswered_cooldown_s = 8.0;  // ... after one the human could not answer (UNKNOWN, or expired)
  int stable_after_yes = 1;         // confident YES answers in a row that make a scene stable
  float stable_confidence = 0.5f;   // a YES counts toward stability only at or above this score
  double repeat_cooldown_s = 10.0;  // no "Is this X?" within this of a YES about X while X is on top
  // The streak restarts when the best scene changes, also within a run of "this looks new"
  // frames (their closest scene)
  bool same_top_streak = true;
  // true: an answer naming a learned scene X that was not a miss counts as a YES for X's run when
  // X scored >= stable_confidence when asked (the human confirmed X; the learner had it high)
  bool named_counts_as_yes = true;
  // A novel look is asked about only while it holds still: the cosine distance between the
  // frame's LSTM verb vector and the one look_drift_frames frames earlier must be at most
  // max_look_drift. A look that keeps changing is a person on the move (in recorded live
  // streams a walk between scenes typically drifts more than 0.3 in 1 s, hand work mostly less):
  // "what is this?" waits for what they do when they stop (doc/learner.md, "Looks that hold still"). 2: off
  float max_look_drift = 0.3f;
  int look_drift_frames = 10;
};

// One frame as the policy sees it.
struct PolicyFrame {
  double now_s = 0.0;
  bool window_ready = false;  // the window has activation
  bool question_outstanding = false;
  bool demonstrating = false;
  float novelty = 0.0f;
  int top = -1;            // column of the best scene, -1 without scenes
  float top_score = 0.0f;
  float margin = 0.0f;     // top score - second score (the top score when there is one scene)
  bool top_stable = false;
  bool top_remembered = false;  // the frame's verb vector is within memory_near of one of the best scene's exemplars
  float look_drift = -1.0f;  // cosine distance of the verb vector to the one look_drift_frames frames earlier (-1: none)
};

struct PolicyDecision {
  Waiting waiting = Waiting::kNothing;
  QuestionKind trigger = QuestionKind::kNone;  // what would be asked now
  int streak = 0;                              // frames in a row with some trigger
  bool ask = false;                            // ask now
};

class AskingPolicy {
 public:
  explicit AskingPolicy(const AskingSettings& settings = AskingSettings()) : settings_(settings) {}
  void configure(const AskingSettings& settings) { settings_ = settings; }
  const AskingSettings& settings() const { return settings_; }

  // The score the best scene needs to be decided on this frame (decision_threshold, or
  // remembered_decision_threshold when lower and the frame is remembered as that scene).
  float decisionThreshold(bool top_remembered) const;
  // The trigger this frame would raise, ignoring streaks and cool-down.
  QuestionKind trigger(const PolicyFrame& frame) const;
  // Advances the policy by one frame.
  PolicyDecision step(const PolicyFrame& frame);
  // A question was answered, refused or expired at now_s: the cool-down starts
  // (unanswered_cooldown_s when answered == false: the human could not tell, or was not there).
  void questionResolved(double now_s, bool answered = true);
  // Drops the run of triggering frames (a question was resolved, or the policy waited).
  void clearStreak() { streak_ = 0; }
  // Starts over after the scenes changed under the policy: no streak, no recent confirmation.
  void scenesChanged() {
    clearStreak();
    confirmed_column_ = -1;
  }
  // A YES confirmed column at now_s: no "Is this <column>?" for repeat_cooldown_s while it is on top.
  void noteConfirmed(int column, double now_s) {
    confirmed_column_ = column;
    confirmed_until_ = now_s + settings_.repeat_cooldown_s;
  }
  double cooldownUntil() const { return cooldown_until_; }

  // The stopping rule, applied to a scene's record after an answer about it:
  // a YES while the scene scored >= stable_confidence extends its run (stable at
  // stable_after_yes; a YES below it neither counts nor breaks the run). A NO to a confident
  // proposal (score >= stable_confidence) breaks the run and the stability: stability claims
  // that confident recognitions are right. A NO to an unsure proposal (a new scene that looks
  // a bit like X) only pushes X down. Being named as the correction of a confident proposal of
  // another scene means X was missed: that breaks its run too (recordMiss); being named after an
  // unsure proposal or "what is it?" does not.
  void recordYes(SceneRecord* scene, float score_when_asked) const;
  void recordNo(SceneRecord* scene, float score_when_asked) const;
  void recordMiss(SceneRecord* scene) const;

 private:
  AskingSettings settings_;
  int streak_ = 0;
  int streak_top_ = -1;
  double cooldown_until_ = -1e300;
  int confirmed_column_ = -1;
  double confirmed_until_ = -1e300;
};

}  // namespace bala
