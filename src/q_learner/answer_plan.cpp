#include "bala/q_learner/answer_plan.h"

namespace bala {

const std::string& AnswerPlan::positiveScene() const {
  static const std::string kNone;
  if (!name.empty()) return name;
  return proposed_step == ProposedStep::kYes ? proposed : kNone;
}

std::string AnswerPlan::describe(bool proposed_stable) const {
  std::string message;
  if (proposed_step == ProposedStep::kYes)
    message = "YES: reinforced '" + proposed + "'" + (proposed_stable ? " (stable)" : "");
  else if (proposed_step == ProposedStep::kNo)
    message = "NO: weakened '" + proposed + "'";
  if (!name.empty())
    message += (message.empty() ? "" : "; ") + std::string(name_known ? "reinforced '" : "learned new scene '") + name +
               "'";
  else if (proposed.empty() && yes)
    message = "YES: this window is none of the learned scenes";  // nothing to learn
  else if (proposed.empty())
    message = "NO without a scene name: nothing to learn";
  return message;
}

AnswerPlan planAnswer(const HumanAnswer& answer, const TransferPriors& priors, const std::string& proposed,
                      float proposed_score, const std::function<bool(const std::string&)>& known,
                      const AskingSettings& settings) {
  AnswerPlan plan;
  if (answer.answer != AnswerValue::kUnknown && answer.answer != AnswerValue::kYes &&
      answer.answer != AnswerValue::kNo) {
    plan.refusal =
        "answer value " + std::to_string(static_cast<unsigned>(answer.answer)) + " refused (0 unknown, 1 yes, 2 no)";
    return plan;
  }
  plan.yes = answer.answer == AnswerValue::kYes;
  plan.proposed = proposed;
  plan.name = (plan.yes && answer.scene_name == proposed) ? std::string() : answer.scene_name;
  std::string why;
  if ((!plan.name.empty() && !validateSceneName(plan.name, &why)) || !validatePriors(priors, &why)) {
    plan.refusal = "answer refused: " + why;
    return plan;
  }
  if (answer.answer == AnswerValue::kUnknown) return plan;
  if (!proposed.empty() && !plan.name.empty()) {
    if (plan.yes && plan.name != proposed) {
      plan.refusal = "answer refused: YES confirms '" + proposed + "' but names '" + plan.name +
                     "' (answer YES without a name, or NO with the right name)";
      return plan;
    }
    if (!plan.yes && plan.name == proposed) {
      plan.refusal = "answer refused: NO rejects '" + proposed + "' but names it as the right scene";
      return plan;
    }
  }
  plan.learns = true;
  if (!proposed.empty()) plan.proposed_step = plan.yes ? AnswerPlan::ProposedStep::kYes : AnswerPlan::ProposedStep::kNo;
  if (!plan.name.empty()) {
    plan.name_known = known(plan.name);
    // Named as the correction of a question that confidently proposed another scene: the named
    // scene was missed. An unsure proposal, or "what is it?", claimed nothing about it.
    plan.missed = plan.name_known && !proposed.empty() && proposed_score >= settings.stable_confidence;
    plan.counts_as_yes = plan.name_known && !plan.missed && settings.named_counts_as_yes;
  }
  return plan;
}

}  // namespace bala
