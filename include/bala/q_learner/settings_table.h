// The q_learner's tunable settings by their parameter names (config/q_learner.yaml), so the
// ROS node, the Python binding and the offline evaluation read one table, never three copies.
// Each setting has a kind (a number, an integer or a boolean) and a range, those that
// config/q_learner.yaml documents.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"

namespace bala {

enum class SettingKind : std::uint8_t {
  kNumber,   // any finite value in the range
  kInteger,  // a value in the range, rounded to the nearest integer
  kBoolean,  // 0 (false) or 1 (true); the node reads it as a YAML / XmlRpc boolean
};

// Parameter names in config/q_learner.yaml that map onto QLearnerSettings.
const std::vector<std::string>& qLearnerSettingNames();

// The kind of a setting; false for an unknown name.
bool qLearnerSettingKind(const std::string& name, SettingKind* kind);

// A setting's kind and range as text ("a number in [0, 1]", "an integer >= 1", "a boolean:
// 0 (false) or 1 (true)"); "" for an unknown name.
std::string qLearnerSettingRange(const std::string& name);

// Sets one setting from a number (integers are rounded). False, with a reason naming the setting
// and its range, for an unknown name, a value out of its range, or a boolean other than 0 or 1;
// the settings are then unchanged.
bool setQLearnerSetting(QLearnerSettings* settings, const std::string& name, double value, std::string* error);

// Reads one setting as a number (a boolean as 0 or 1); false for an unknown name.
bool getQLearnerSetting(const QLearnerSettings& settings, const std::string& name, double* value);

}  // namespace bala
