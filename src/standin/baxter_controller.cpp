#include "bala/standin/baxter_controller.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bala {
namespace standin {

namespace {
const char* const kArmJoints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};

CommandResult rejected(const std::string& message) {
  CommandResult r;
  r.status = CommandStatus::kRejected;
  r.message = message;
  return r;
}

CommandResult ignored(const std::string& what) {
  CommandResult r;
  r.status = CommandStatus::kIgnored;
  r.message = what + " ignored: the robot is disabled (publish true on /robot/set_super_enable)";
  return r;
}

std::string modeList() { return "POSITION_MODE=1, VELOCITY_MODE=2, RAW_POSITION_MODE=4"; }
}  // namespace

BaxterController::BaxterController(const RobotModel& model, const ControllerSettings& settings)
    : model_(model), settings_(settings) {
  const int n = model.variableCount();
  positions_.assign(n, 0.0);
  velocities_.assign(n, 0.0);
  targets_.assign(n, 0.0);
  commanded_velocity_.assign(n, 0.0);
  lower_.resize(n);
  upper_.resize(n);
  velocity_limit_.resize(n);
  for (int v = 0; v < n; ++v) {
    const RobotJoint& j = model.variableJoint(v);
    lower_[v] = j.lower;
    upper_[v] = j.upper;
    velocity_limit_[v] = j.velocity > 0.0 ? j.velocity : 1.0;
  }
  for (const char* side : {"left", "right"}) {
    Limb limb;
    limb.name = side;
    limb.speed_ratio = settings_.default_speed_ratio;
    limb.timeout = settings_.command_timeout;
    for (const char* joint : kArmJoints) {
      const std::string name = std::string(side) + "_" + joint;
      const int v = model.variableIndex(name);
      if (v < 0) throw std::runtime_error("BaxterController: the robot model has no movable joint '" + name + "'");
      limb.variables.push_back(v);
      limb.by_name[name] = v;
      joint_names_.push_back(name);
      joint_variables_.push_back(v);
    }
    limbs_.push_back(limb);
  }
  head_ = model.variableIndex("head_pan");
  if (head_ < 0) throw std::runtime_error("BaxterController: the robot model has no movable joint 'head_pan'");
  joint_names_.push_back("head_pan");
  joint_variables_.push_back(head_);
}

BaxterController::Limb* BaxterController::limb(const std::string& name) {
  for (Limb& l : limbs_)
    if (l.name == name) return &l;
  return nullptr;
}

void BaxterController::holdAll() {
  targets_ = positions_;
  std::fill(commanded_velocity_.begin(), commanded_velocity_.end(), 0.0);
  std::fill(velocities_.begin(), velocities_.end(), 0.0);
  for (Limb& l : limbs_) {
    l.mode = kPositionMode;
    l.holding = true;
  }
  head_target_ = positions_[head_];
  head_turning_ = false;
}

void BaxterController::setPositions(const std::vector<double>& q) {
  if (q.size() != positions_.size()) throw std::invalid_argument("BaxterController::setPositions: wrong size");
  for (std::size_t v = 0; v < q.size(); ++v) positions_[v] = std::min(upper_[v], std::max(lower_[v], q[v]));
  holdAll();
}

CommandResult BaxterController::setEnabled(bool enable) {
  if (enable && stopped_) return rejected("enable refused: the robot is stopped (publish on /robot/set_super_reset first)");
  if (enable && !enabled_) holdAll();  // hold where the arms are; no jump to old targets
  enabled_ = enable;
  if (!enable) holdAll();
  return CommandResult();
}

void BaxterController::stop() {
  enabled_ = false;
  stopped_ = true;
  holdAll();
}

void BaxterController::reset() {
  stopped_ = false;
  enabled_ = false;
  holdAll();
}

CommandResult BaxterController::jointCommand(const std::string& limb_name, int mode, const std::vector<std::string>& names,
                                             const std::vector<double>& command, double now) {
  Limb* l = limb(limb_name);
  if (!l) return rejected("unknown limb '" + limb_name + "' (expected left or right)");
  if (mode == kTorqueMode) return rejected("TORQUE_MODE is not simulated by the stand-in (use " + modeList() + ")");
  if (mode != kPositionMode && mode != kVelocityMode && mode != kRawPositionMode)
    return rejected("unknown mode " + std::to_string(mode) + " (expected " + modeList() + ")");
  if (names.empty()) return rejected("no joint names");
  if (names.size() != command.size())
    return rejected(std::to_string(names.size()) + " joint names but " + std::to_string(command.size()) +
                    " command values");
  std::set<std::string> seen;
  std::vector<int> variables;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = l->by_name.find(names[i]);
    if (it == l->by_name.end()) {
      std::string expected;
      for (const char* joint : kArmJoints) expected += (expected.empty() ? "" : ", ") + limb_name + "_" + joint;
      return rejected("unknown joint '" + names[i] + "' for the " + limb_name + " limb (expected " + expected + ")");
    }
    if (!seen.insert(names[i]).second) return rejected("joint '" + names[i] + "' is named twice");
    if (!std::isfinite(command[i])) {
      std::ostringstream why;
      why << "command for " << names[i] << " is not finite (" << command[i] << ")";
      return rejected(why.str());
    }
    variables.push_back(it->second);
  }
  if (!enabled_) return ignored("joint command for the " + limb_name + " limb");

  CommandResult result;
  std::ostringstream clamped;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const int v = variables[i];
    if (mode == kVelocityMode) {
      const double vmax = velocity_limit_[v];
      const double value = std::min(vmax, std::max(-vmax, command[i]));
      if (value != command[i]) {
        result.clamped = true;
        clamped << (clamped.tellp() > 0 ? ", " : "") << names[i] << " velocity " << command[i] << " -> " << value;
      }
      commanded_velocity_[v] = value;
    } else {
      const double value = std::min(upper_[v], std::max(lower_[v], command[i]));
      if (value != command[i]) {
        result.clamped = true;
        clamped << (clamped.tellp() > 0 ? ", " : "") << names[i] << " " << command[i] << " -> " << value;
      }
      targets_[v] = value;
    }
  }
  if (mode == kVelocityMode) {
    if (l->mode != kVelocityMode || l->holding) {
      // Switching to velocity control: joints not named keep still.
      for (int v : l->variables)
        if (!seen.count(model_.variableJoint(v).name)) commanded_velocity_[v] = 0.0;
    }
    l->last_velocity_command = now;
  } else if (l->mode == kVelocityMode || l->holding) {
    // Switching to position control: joints not named hold where they are.
    for (int v : l->variables)
      if (!seen.count(model_.variableJoint(v).name)) targets_[v] = positions_[v];
  }
  l->mode = mode;
  l->holding = false;
  if (result.clamped) result.message = "clamped to the joint limits: " + clamped.str();
  return result;
}

CommandResult BaxterController::setSpeedRatio(const std::string& limb_name, double ratio) {
  Limb* l = limb(limb_name);
  if (!l) return rejected("unknown limb '" + limb_name + "'");
  if (!std::isfinite(ratio)) return rejected("speed ratio is not finite");
  l->speed_ratio = std::min(1.0, std::max(0.0, ratio));
  return CommandResult();
}

CommandResult BaxterController::setCommandTimeout(const std::string& limb_name, double seconds) {
  Limb* l = limb(limb_name);
  if (!l) return rejected("unknown limb '" + limb_name + "'");
  if (!std::isfinite(seconds) || !(seconds > 0.0)) return rejected("command timeout must be a positive number of seconds");
  l->timeout = seconds;
  return CommandResult();
}

CommandResult BaxterController::headPan(double target, double speed_ratio, int enable_request) {
  if (!std::isfinite(target) || !std::isfinite(speed_ratio)) return rejected("head pan target or speed_ratio is not finite");
  if (enable_request != kPanDisable && enable_request != kPanEnable && enable_request != kPanVoid)
    return rejected("unknown enable_pan_request " + std::to_string(enable_request) +
                    " (expected REQUEST_PAN_DISABLE=0, REQUEST_PAN_ENABLE=1, REQUEST_PAN_VOID=2)");
  if (!enabled_) return ignored("head pan command");
  if (enable_request == kPanDisable) pan_enabled_ = false;
  if (enable_request == kPanEnable) pan_enabled_ = true;
  CommandResult result;
  const double value = std::min(upper_[head_], std::max(lower_[head_], target));
  if (value != target) {
    result.clamped = true;
    std::ostringstream why;
    why << "clamped to the joint limits: head_pan " << target << " -> " << value;
    result.message = why.str();
  }
  head_target_ = value;
  head_speed_ratio_ = std::min(1.0, std::max(settings_.head_min_speed_ratio, speed_ratio));
  return result;
}

CommandResult BaxterController::nod(double now) {
  if (!enabled_) return ignored("head nod");
  nod_until_ = now + settings_.nod_duration;
  return CommandResult();
}

void BaxterController::update(double dt, double now) {
  if (!(dt > 0.0)) return;
  std::fill(velocities_.begin(), velocities_.end(), 0.0);
  if (!enabled_) {
    head_turning_ = false;
    return;
  }
  for (Limb& l : limbs_) {
    if (l.mode == kVelocityMode && !l.holding && now - l.last_velocity_command > l.timeout) {
      // Like the real robot: a velocity command that is not refreshed times out to a hold.
      for (int v : l.variables) {
        targets_[v] = positions_[v];
        commanded_velocity_[v] = 0.0;
      }
      l.mode = kPositionMode;
      l.holding = true;
    }
    for (int v : l.variables) {
      double velocity;
      if (l.mode == kVelocityMode && !l.holding) {
        velocity = commanded_velocity_[v];
      } else {
        const double ratio = l.mode == kRawPositionMode ? 1.0 : l.speed_ratio;
        const double vmax = velocity_limit_[v] * ratio;
        velocity = std::min(vmax, std::max(-vmax, settings_.position_gain * (targets_[v] - positions_[v])));
        // Do not overshoot the target within one step.
        if (std::fabs(velocity * dt) > std::fabs(targets_[v] - positions_[v])) velocity = (targets_[v] - positions_[v]) / dt;
      }
      const double next = std::min(upper_[v], std::max(lower_[v], positions_[v] + velocity * dt));
      velocities_[v] = (next - positions_[v]) / dt;
      positions_[v] = next;
    }
  }
  // Head pan.
  const double error = head_target_ - positions_[head_];
  head_turning_ = false;
  if (pan_enabled_ && std::fabs(error) > 1e-6) {
    const double vmax = velocity_limit_[head_] * head_speed_ratio_;
    double velocity = std::min(vmax, std::max(-vmax, settings_.position_gain * error));
    if (std::fabs(velocity * dt) > std::fabs(error)) velocity = error / dt;
    positions_[head_] += velocity * dt;
    velocities_[head_] = velocity;
    head_turning_ = std::fabs(head_target_ - positions_[head_]) > 0.01;
  }
}

}  // namespace standin
}  // namespace bala
