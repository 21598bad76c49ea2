#include "bala/q_learner/asking_policy.h"

#include <algorithm>

namespace bala {

const char* questionKindName(QuestionKind kind) {
  switch (kind) {
    case QuestionKind::kNovel: return "novel";
    case QuestionKind::kUncertain: return "uncertain";
    case QuestionKind::kConfirm: return "confirm";
    case QuestionKind::kNone: break;
  }
  return "none";
}

float AskingPolicy::decisionThreshold(bool top_remembered) const {
  return top_remembered ? std::min(settings_.decision_threshold, settings_.remembered_decision_threshold)
                        : settings_.decision_threshold;
}

QuestionKind AskingPolicy::trigger(const PolicyFrame& frame) const {
  if (frame.novelty >= settings_.novelty_threshold)  // new, and asked about once it holds still
    return frame.look_drift > settings_.max_look_drift ? QuestionKind::kNone : QuestionKind::kNovel;
  if (frame.top < 0) return QuestionKind::kNone;  // no scenes and not novel: nothing to ask
  if (frame.top_score < decisionThreshold(frame.top_remembered) || frame.margin < settings_.decision_margin)
    return QuestionKind::kUncertain;
  if (!frame.top_stable) return QuestionKind::kConfirm;
  return QuestionKind::kNone;
}

PolicyDecision AskingPolicy::step(const PolicyFrame& frame) {
  PolicyDecision out;
  if (frame.question_outstanding || frame.demonstrating || !frame.window_ready) {
    clearStreak();
    out.waiting = frame.question_outstanding ? Waiting::kAnswer
                  : frame.demonstrating      ? Waiting::kDemonstration
                                             : Waiting::kWindow;
    return out;
  }
  out.trigger = trigger(frame);
  if ((out.trigger == QuestionKind::kUncertain || out.trigger == QuestionKind::kConfirm) &&
      frame.top == confirmed_column_ && frame.now_s < confirmed_until_)
    out.trigger = QuestionKind::kNone;  // just confirmed by the human: not a doubt
  if (settings_.same_top_streak && frame.top != streak_top_) streak_ = 0;
  streak_top_ = frame.top;
  streak_ = out.trigger == QuestionKind::kNone ? 0 : streak_ + 1;
  out.streak = streak_;
  if (frame.now_s < cooldown_until_) {
    out.waiting = Waiting::kCooldown;  // the streak keeps growing: a lasting doubt is asked right after
    return out;
  }
  out.waiting = Waiting::kNothing;
  out.ask = out.trigger != QuestionKind::kNone && streak_ >= settings_.ask_after_frames;
  return out;
}

void AskingPolicy::questionResolved(double now_s, bool answered) {
  cooldown_until_ = now_s + (answered ? settings_.cooldown_s : settings_.unanswered_cooldown_s);
  clearStreak();
}

void AskingPolicy::recordYes(SceneRecord* scene, float score_when_asked) const {
  if (score_when_asked >= settings_.stable_confidence) {
    ++scene->consecutive_yes;
    if (static_cast<int>(scene->consecutive_yes) >= settings_.stable_after_yes) scene->stable = true;
  }  // a YES at low confidence is right but not yet reliable: it neither counts nor breaks the run
}

void AskingPolicy::recordNo(SceneRecord* scene, float score_when_asked) const {
  if (score_when_asked >= settings_.stable_confidence) recordMiss(scene);
}

void AskingPolicy::recordMiss(SceneRecord* scene) const {
  scene->consecutive_yes = 0;
  scene->stable = false;
}

}  // namespace bala
