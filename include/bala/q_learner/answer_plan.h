// What an answer of the human changes (doc/decision_rule.md, "Every answer"), decided before
// anything changes: refused, nothing learned, or a step on the proposed scene (a prototype step
// for YES, an error step for NO) and/or a named scene (a new column or a prototype step), with
// what the named scene's stability takes from it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "bala/q_learner/asking_policy.h"
#include "bala/q_learner/validation.h"

namespace bala {

enum class AnswerValue : std::uint8_t { kUnknown = 0, kYes = 1, kNo = 2 };

struct HumanAnswer {
  std::uint32_t question_id = 0;
  AnswerValue answer = AnswerValue::kUnknown;
  std::string scene_name;  // the right scene, if the human names it
  bool will_demonstrate = false;
};

struct AnswerPlan {
  enum class ProposedStep : std::uint8_t { kNone, kYes, kNo };  // YES / NO to "Is this X?"

  std::string refusal;  // non-empty: the answer is refused for this reason and changes nothing
  bool learns = false;  // false: nothing is learned (UNKNOWN: the human could not tell)
  bool yes = false;
  std::string proposed;  // the scene the question proposed ("" for "This looks new")
  ProposedStep proposed_step = ProposedStep::kNone;
  std::string name;  // the scene the human named ("" none; a YES naming the proposed scene is a plain YES)
  bool name_known = false;
  // The named scene is known and the question confidently proposed another (score >=
  // stable_confidence when asked): it was missed, which ends its run of YES answers.
  bool missed = false;
  bool counts_as_yes = false;  // the named scene is known, not missed, and named_counts_as_yes

  // The scene the evidence is now known to be ("" none): what is remembered and followed through.
  const std::string& positiveScene() const;
  // What changed, in words; proposed_stable: the proposed scene is stable after the answer.
  std::string describe(bool proposed_stable) const;
};

// proposed_score: the proposed scene's score when the question was asked; known: whether a
// scene of that name is learned.
AnswerPlan planAnswer(const HumanAnswer& answer, const TransferPriors& priors, const std::string& proposed,
                      float proposed_score, const std::function<bool(const std::string&)>& known,
                      const AskingSettings& settings);

}  // namespace bala
