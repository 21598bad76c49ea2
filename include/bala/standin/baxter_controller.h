// What Baxter's controllers do with SDK commands, without ROS: joint commands in
// POSITION / RAW_POSITION / VELOCITY mode (limits enforced, velocity commands time out to
// a hold), the head pan with speed ratio and enable request, the nod, and the robot state
// (enable / stop / reset; commands are ignored while disabled). Malformed commands are
// rejected with a message and change nothing. Driven by update(dt).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bala/standin/robot_model.h"

namespace bala {
namespace standin {

// Modes of baxter_core_msgs/JointCommand.
constexpr int kPositionMode = 1;
constexpr int kVelocityMode = 2;
constexpr int kTorqueMode = 3;
constexpr int kRawPositionMode = 4;

// HeadPanCommand.enable_pan_request values.
constexpr int kPanDisable = 0;
constexpr int kPanEnable = 1;
constexpr int kPanVoid = 2;

enum class CommandStatus {
  kAccepted,  // applied (possibly clamped to the limits)
  kIgnored,   // well formed, but the robot is disabled
  kRejected,  // malformed; nothing changed
};

struct CommandResult {
  CommandStatus status = CommandStatus::kAccepted;
  std::string message;          // why it was rejected or ignored, or which values were clamped
  bool clamped = false;         // some value was beyond a limit and was clamped
  bool ok() const { return status == CommandStatus::kAccepted; }
};

struct ControllerSettings {
  double position_gain = 8.0;        // 1/s, how fast position errors close (before velocity limits)
  double default_speed_ratio = 0.3;  // of the velocity limits in POSITION mode (Baxter's default)
  double command_timeout = 0.2;      // s, a velocity command not refreshed by then holds the arm
  double nod_duration = 1.0;         // s
  double head_min_speed_ratio = 0.05;  // speed_ratio 0 still moves the head, slowly
};

class BaxterController {
 public:
  // Uses the joints {left,right}_{s0,s1,e0,e1,w0,w1,w2} and head_pan of the model;
  // throws std::runtime_error if one is missing.
  BaxterController(const RobotModel& model, const ControllerSettings& settings = ControllerSettings());

  // ---- robot state (AssemblyState)
  CommandResult setEnabled(bool enable);  // enabling fails while stopped (reset first)
  void stop();                            // disables and sets stopped
  void reset();                           // clears stopped and error; stays disabled
  bool enabled() const { return enabled_; }
  bool stopped() const { return stopped_; }
  bool error() const { return false; }

  // ---- arms. limb is "left" or "right"; now is the command's time in seconds.
  CommandResult jointCommand(const std::string& limb, int mode, const std::vector<std::string>& names,
                             const std::vector<double>& command, double now);
  CommandResult setSpeedRatio(const std::string& limb, double ratio);     // 0..1 (clamped)
  CommandResult setCommandTimeout(const std::string& limb, double seconds);  // > 0

  // ---- head
  CommandResult headPan(double target, double speed_ratio, int enable_request);
  CommandResult nod(double now);
  double headPanAngle() const { return positions_[head_]; }
  bool headTurning() const { return head_turning_; }
  bool nodding(double now) const { return now < nod_until_; }
  bool panEnabled() const { return pan_enabled_; }

  // ---- simulation
  void update(double dt, double now);
  // Joint positions and velocities in the model's variable order (all its movable joints).
  const std::vector<double>& positions() const { return positions_; }
  const std::vector<double>& velocities() const { return velocities_; }
  // Sets positions directly (initial pose); clamped to the limits; targets follow.
  void setPositions(const std::vector<double>& q);
  // Names of the joints this controller drives (15: 14 arm joints and head_pan).
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<int>& jointVariables() const { return joint_variables_; }

 private:
  struct Limb {
    std::string name;
    std::vector<int> variables;  // s0 s1 e0 e1 w0 w1 w2
    std::map<std::string, int> by_name;
    int mode = kPositionMode;    // current control mode
    double speed_ratio = 0.3;
    double timeout = 0.2;
    double last_velocity_command = -1e9;
    bool holding = true;         // position hold (after a timeout, enable, or start)
  };
  Limb* limb(const std::string& name);
  void holdAll();

  const RobotModel& model_;
  ControllerSettings settings_;
  std::vector<Limb> limbs_;
  int head_ = -1;
  std::vector<double> positions_, velocities_, targets_, commanded_velocity_;
  std::vector<double> lower_, upper_, velocity_limit_;
  std::vector<std::string> joint_names_;
  std::vector<int> joint_variables_;
  bool enabled_ = false;
  bool stopped_ = false;
  bool pan_enabled_ = true;
  bool head_turning_ = false;
  double head_target_ = 0.0, head_speed_ratio_ = 1.0;
  double nod_until_ = -1.0;
};

}  // namespace standin
}  // namespace bala
