// The q_learner's tunable settings by their parameter names (config/q_learner.yaml), so the
// ROS node, the Python binding and the offline evaluation read one table, never three copies.
#pragma once

#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"

namespace bala {

// Parameter names in config/q_learner.yaml that map onto QLearnerSettings.
const std::vector<std::string>& qLearnerSettingNames();

// Sets one setting from a number (integers are rounded). False, with a reason, for an
// unknown name or a value out of its type's range; the settings are then unchanged.
bool setQLearnerSetting(QLearnerSettings* settings, const std::string& name, double value, std::string* error);

// Reads one setting as a number; false for an unknown name.
bool getQLearnerSetting(const QLearnerSettings& settings, const std::string& name, double* value);

}  // namespace bala
