#include "bala/q_learner/settings_table.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

namespace bala {

namespace {

constexpr double kNoMax = std::numeric_limits<double>::infinity();
constexpr double kIntegerMax = 2e9;  // every integer setting fits an int

// A setting's range as config/q_learner.yaml documents it: [min, max], or (min, max] when min_open.
struct Range {
  double min;
  double max;
  bool min_open;
};
Range atLeast(double min) { return {min, kNoMax, false}; }
Range above(double min) { return {min, kNoMax, true}; }
Range within(double min, double max) { return {min, max, false}; }
Range aboveUpTo(double min, double max) { return {min, max, true}; }
Range flag() { return {0.0, 1.0, false}; }

struct Entry {
  std::function<double(const QLearnerSettings&)> get;
  std::function<void(QLearnerSettings*, double)> set;
  SettingKind kind;
  Range range;
};

template <typename T>
SettingKind kindOf() {
  if (std::is_same<T, bool>::value) return SettingKind::kBoolean;
  return std::is_integral<T>::value ? SettingKind::kInteger : SettingKind::kNumber;
}

template <typename T>
Range checked(Range range) {
  if (std::is_integral<T>::value && !std::is_same<T, bool>::value) range.max = std::min(range.max, kIntegerMax);
  return range;
}

template <typename T>
Entry field(T QLearnerSettings::*member, Range range) {
  return {[member](const QLearnerSettings& s) { return static_cast<double>(s.*member); },
          [member](QLearnerSettings* s, double v) { s->*member = static_cast<T>(v); }, kindOf<T>(),
          checked<T>(range)};
}
template <typename Group, typename T>
Entry nested(Group QLearnerSettings::*group, T Group::*member, Range range) {
  return {[group, member](const QLearnerSettings& s) { return static_cast<double>(s.*group.*member); },
          [group, member](QLearnerSettings* s, double v) { (s->*group).*member = static_cast<T>(v); }, kindOf<T>(),
          checked<T>(range)};
}

const std::map<std::string, Entry>& table() {
  using S = QLearnerSettings;
  using N = NoveltySettings;
  using A = AskingSettings;
  static const std::map<std::string, Entry> entries = {
      {"noun_factor", field(&S::noun_factor, atLeast(0.0))},
      {"verb_factor", field(&S::verb_factor, atLeast(0.0))},
      {"associated_factor", field(&S::associated_factor, atLeast(0.0))},
      {"evidence_frames", field(&S::evidence_frames, atLeast(1.0))},
      {"score_frames", field(&S::score_frames, atLeast(1.0))},
      {"learning_rate", field(&S::learning_rate, within(0.0, 1.0))},
      {"negative_learning_rate", field(&S::negative_learning_rate, within(0.0, 1.0))},
      {"new_scene_learning_rate", field(&S::new_scene_learning_rate, within(0.0, 1.0))},
      {"transfer_prior_scale", field(&S::transfer_prior_scale, within(0.0, 1.0))},
      {"question_timeout", field(&S::question_timeout_s, atLeast(0.0))},
      {"answer_grace", field(&S::answer_grace_s, atLeast(0.0))},
      {"demonstration_duration", field(&S::demonstration_s, atLeast(0.0))},
      {"follow_through", field(&S::follow_through_s, atLeast(0.0))},
      {"follow_through_novelty", field(&S::follow_through_novelty, atLeast(0.0))},  // above 1: off
      {"max_states", field(&S::max_states, atLeast(1.0))},
      {"exemplars_per_scene", field(&S::exemplars_per_scene, atLeast(0.0))},
      {"memory_frames", field(&S::memory_frames, atLeast(1.0))},
      {"novelty_weight_memory", nested(&S::novelty, &N::weight_memory, atLeast(0.0))},
      {"memory_near", nested(&S::novelty, &N::memory_near, within(0.0, 2.0))},
      {"memory_far", nested(&S::novelty, &N::memory_far, within(0.0, 2.0))},
      {"familiar_level", nested(&S::novelty, &N::familiar_level, aboveUpTo(0.0, 1.0))},
      {"history_frames", nested(&S::novelty, &N::history_frames, atLeast(1.0))},
      {"flip_rate_ref", nested(&S::novelty, &N::flip_rate_ref, above(0.0))},
      {"novelty_weight_unknown", nested(&S::novelty, &N::weight_unknown, atLeast(0.0))},
      {"novelty_weight_low_score", nested(&S::novelty, &N::weight_low_score, atLeast(0.0))},
      {"novelty_weight_unstable", nested(&S::novelty, &N::weight_unstable, atLeast(0.0))},
      {"decision_threshold", nested(&S::asking, &A::decision_threshold, within(0.0, 1.0))},
      {"remembered_decision_threshold", nested(&S::asking, &A::remembered_decision_threshold, within(0.0, 1.0))},
      {"decision_margin", nested(&S::asking, &A::decision_margin, within(0.0, 1.0))},
      {"novelty_threshold", nested(&S::asking, &A::novelty_threshold, within(0.0, 1.0))},
      {"ask_after_frames", nested(&S::asking, &A::ask_after_frames, atLeast(1.0))},
      {"cooldown", nested(&S::asking, &A::cooldown_s, atLeast(0.0))},
      {"unanswered_cooldown", nested(&S::asking, &A::unanswered_cooldown_s, atLeast(0.0))},
      {"repeat_cooldown", nested(&S::asking, &A::repeat_cooldown_s, atLeast(0.0))},
      {"stable_after_yes", nested(&S::asking, &A::stable_after_yes, atLeast(1.0))},
      {"stable_confidence", nested(&S::asking, &A::stable_confidence, within(0.0, 1.0))},
      {"same_top_streak", nested(&S::asking, &A::same_top_streak, flag())},
      {"named_counts_as_yes", nested(&S::asking, &A::named_counts_as_yes, flag())},
      {"max_look_drift", nested(&S::asking, &A::max_look_drift, within(0.0, 2.0))},  // 2: off
      {"look_drift_frames", nested(&S::asking, &A::look_drift_frames, atLeast(1.0))},
  };
  return entries;
}

std::string number(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

std::string rangeText(const Entry& entry) {
  const Range& r = entry.range;
  if (entry.kind == SettingKind::kBoolean) return "a boolean: 0 (false) or 1 (true)";
  const std::string what = entry.kind == SettingKind::kInteger ? "an integer" : "a number";
  if (entry.kind == SettingKind::kInteger && r.max >= kIntegerMax) return what + " >= " + number(r.min);
  if (r.max == kNoMax) return what + (r.min_open ? " > " : " >= ") + number(r.min);
  return what + " in " + (r.min_open ? "(" : "[") + number(r.min) + ", " + number(r.max) + "]";
}

bool inRange(const Entry& entry, double value) {
  if (!std::isfinite(value)) return false;
  if (entry.kind == SettingKind::kBoolean) return value == 0.0 || value == 1.0;
  const Range& r = entry.range;
  return (r.min_open ? value > r.min : value >= r.min) && value <= r.max;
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

bool qLearnerSettingKind(const std::string& name, SettingKind* kind) {
  const auto it = table().find(name);
  if (it == table().end()) return false;
  *kind = it->second.kind;
  return true;
}

std::string qLearnerSettingRange(const std::string& name) {
  const auto it = table().find(name);
  return it == table().end() ? std::string() : rangeText(it->second);
}

bool setQLearnerSetting(QLearnerSettings* settings, const std::string& name, double value, std::string* error) {
  const auto it = table().find(name);
  if (it == table().end()) {
    if (error) *error = "unknown q_learner setting '" + name + "'";
    return false;
  }
  const Entry& entry = it->second;
  if (!inRange(entry, value)) {
    if (error)
      *error = "q_learner setting '" + name + "' = " + number(value) + " is out of range (" + rangeText(entry) + ")";
    return false;
  }
  entry.set(settings, entry.kind == SettingKind::kInteger ? std::round(value) : value);
  return true;
}

bool getQLearnerSetting(const QLearnerSettings& settings, const std::string& name, double* value) {
  const auto it = table().find(name);
  if (it == table().end()) return false;
  *value = it->second.get(settings);
  return true;
}

}  // namespace bala
