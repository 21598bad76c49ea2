#include "bala/q_learner/settings_table.h"

#include <cmath>
#include <functional>
#include <map>

namespace bala {

namespace {

struct Entry {
  std::function<double(const QLearnerSettings&)> get;
  std::function<void(QLearnerSettings*, double)> set;
  bool integer;
  double min;
};

template <typename T>
Entry field(T QLearnerSettings::*member, double min = -1e300) {
  return {[member](const QLearnerSettings& s) { return static_cast<double>(s.*member); },
          [member](QLearnerSettings* s, double v) { s->*member = static_cast<T>(v); },
          std::is_integral<T>::value, min};
}
template <typename Group, typename T>
Entry nested(Group QLearnerSettings::*group, T Group::*member, double min = -1e300) {
  return {[group, member](const QLearnerSettings& s) { return static_cast<double>(s.*group.*member); },
          [group, member](QLearnerSettings* s, double v) { (s->*group).*member = static_cast<T>(v); },
          std::is_integral<T>::value, min};
}

const std::map<std::string, Entry>& table() {
  static const std::map<std::string, Entry> entries = {
      {"noun_factor", field(&QLearnerSettings::noun_factor, 0.0)},
      {"verb_factor", field(&QLearnerSettings::verb_factor, 0.0)},
      {"associated_factor", field(&QLearnerSettings::associated_factor, 0.0)},
      {"evidence_frames", field(&QLearnerSettings::evidence_frames, 1.0)},
      {"score_frames", field(&QLearnerSettings::score_frames, 1.0)},
      {"learning_rate", field(&QLearnerSettings::learning_rate, 0.0)},
      {"negative_learning_rate", field(&QLearnerSettings::negative_learning_rate, 0.0)},
      {"new_scene_learning_rate", field(&QLearnerSettings::new_scene_learning_rate, 0.0)},
      {"transfer_prior_scale", field(&QLearnerSettings::transfer_prior_scale, 0.0)},
      {"question_timeout", field(&QLearnerSettings::question_timeout_s, 0.0)},
      {"answer_grace", field(&QLearnerSettings::answer_grace_s, 0.0)},
      {"demonstration_duration", field(&QLearnerSettings::demonstration_s, 0.0)},
      {"follow_through", field(&QLearnerSettings::follow_through_s, 0.0)},
      {"follow_through_novelty", field(&QLearnerSettings::follow_through_novelty, 0.0)},
      {"max_states", field(&QLearnerSettings::max_states, 1.0)},
      {"exemplars_per_scene", field(&QLearnerSettings::exemplars_per_scene, 0.0)},
      {"memory_frames", field(&QLearnerSettings::memory_frames, 1.0)},
      {"novelty_weight_memory", nested(&QLearnerSettings::novelty, &NoveltySettings::weight_memory, 0.0)},
      {"memory_near", nested(&QLearnerSettings::novelty, &NoveltySettings::memory_near, 0.0)},
      {"memory_far", nested(&QLearnerSettings::novelty, &NoveltySettings::memory_far, 0.0)},
      {"familiar_level", nested(&QLearnerSettings::novelty, &NoveltySettings::familiar_level, 0.0)},
      {"history_frames", nested(&QLearnerSettings::novelty, &NoveltySettings::history_frames, 1.0)},
      {"flip_rate_ref", nested(&QLearnerSettings::novelty, &NoveltySettings::flip_rate_ref, 0.0)},
      {"novelty_weight_unknown", nested(&QLearnerSettings::novelty, &NoveltySettings::weight_unknown, 0.0)},
      {"novelty_weight_low_score", nested(&QLearnerSettings::novelty, &NoveltySettings::weight_low_score, 0.0)},
      {"novelty_weight_unstable", nested(&QLearnerSettings::novelty, &NoveltySettings::weight_unstable, 0.0)},
      {"decision_threshold", nested(&QLearnerSettings::asking, &AskingSettings::decision_threshold, 0.0)},
      {"remembered_decision_threshold", nested(&QLearnerSettings::asking, &AskingSettings::remembered_decision_threshold, 0.0)},
      {"decision_margin", nested(&QLearnerSettings::asking, &AskingSettings::decision_margin, 0.0)},
      {"novelty_threshold", nested(&QLearnerSettings::asking, &AskingSettings::novelty_threshold, 0.0)},
      {"ask_after_frames", nested(&QLearnerSettings::asking, &AskingSettings::ask_after_frames, 1.0)},
      {"cooldown", nested(&QLearnerSettings::asking, &AskingSettings::cooldown_s, 0.0)},
      {"unanswered_cooldown", nested(&QLearnerSettings::asking, &AskingSettings::unanswered_cooldown_s, 0.0)},
      {"repeat_cooldown", nested(&QLearnerSettings::asking, &AskingSettings::repeat_cooldown_s, 0.0)},
      {"stable_after_yes", nested(&QLearnerSettings::asking, &AskingSettings::stable_after_yes, 1.0)},
      {"stable_confidence", nested(&QLearnerSettings::asking, &AskingSettings::stable_confidence, 0.0)},
      {"same_top_streak", nested(&QLearnerSettings::asking, &AskingSettings::same_top_streak, 0.0)},
      {"named_counts_as_yes", nested(&QLearnerSettings::asking, &AskingSettings::named_counts_as_yes, 0.0)},
      {"max_look_drift", nested(&QLearnerSettings::asking, &AskingSettings::max_look_drift, 0.0)},
      {"look_drift_frames", nested(&QLearnerSettings::asking, &AskingSettings::look_drift_frames, 1.0)},
  };
  return entries;
}

}  // namespace

const std::vector<std::string>& qLearnerSettingNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : table()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

bool setQLearnerSetting(QLearnerSettings* settings, const std::string& name, double value, std::string* error) {
  const auto it = table().find(name);
  if (it == table().end()) {
    if (error) *error = "unknown q_learner setting '" + name + "'";
    return false;
  }
  if (!std::isfinite(value) || value < it->second.min || (it->second.integer && value > 2e9)) {
    if (error) *error = "q_learner setting '" + name + "' = " + std::to_string(value) + " is out of range";
    return false;
  }
  it->second.set(settings, it->second.integer ? std::round(value) : value);
  return true;
}

bool getQLearnerSetting(const QLearnerSettings& settings, const std::string& name, double* value) {
  const auto it = table().find(name);
  if (it == table().end()) return false;
  *value = it->second.get(settings);
  return true;
}

}  // namespace bala
