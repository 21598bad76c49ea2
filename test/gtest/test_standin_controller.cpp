// Tests of the Baxter controller rules (joint commands, limits, timeouts, robot state,
// head), the camera service rules and the navigators, all without ROS.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bala/standin/baxter_controller.h"
#include "bala/standin/camera_manager.h"
#include "bala/standin/navigators.h"

using namespace bala::standin;

namespace {
std::shared_ptr<RobotModel> model() {
  static auto m = RobotModel::fromUrdfFile(std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf");
  return m;
}

struct Sim {
  BaxterController c{*model()};
  double now = 0.0;
  Sim(bool enable = true) {
    if (enable) {
      EXPECT_TRUE(c.setEnabled(true).ok());
    }
  }
  void run(double seconds, double dt = 0.01) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
      now += dt;
      c.update(dt, now);
    }
  }
  double q(const std::string& joint) const { return c.positions()[model()->variableIndex(joint)]; }
};
}  // namespace

TEST(Controller, PositionCommandReachesItsTargetWithinTheSpeedLimit) {
  Sim s;
  ASSERT_TRUE(s.c.jointCommand("left", kPositionMode, {"left_s0"}, {0.5}, s.now).ok());
  s.run(0.5);
  // Baxter's default speed ratio 0.3 of 1.5 rad/s: at most 0.45 rad/s.
  EXPECT_LE(s.q("left_s0"), 0.45 * 0.5 + 1e-9);
  EXPECT_GT(s.q("left_s0"), 0.2);
  s.run(2.0);
  EXPECT_NEAR(s.q("left_s0"), 0.5, 0.01);
  EXPECT_NEAR(s.q("right_s0"), 0.0, 1e-12);  // the other arm did not move
}

TEST(Controller, JointCommandBeyondALimitIsClamped) {
  Sim s;
  const CommandResult r = s.c.jointCommand("left", kRawPositionMode, {"left_s0", "left_e1"}, {2.5, -1.0}, s.now);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.clamped);
  EXPECT_NE(r.message.find("left_s0"), std::string::npos);
  s.run(4.0);
  EXPECT_NEAR(s.q("left_s0"), 1.7017, 1e-9);
  EXPECT_NEAR(s.q("left_e1"), -0.05, 1e-9);
  // Velocity commands beyond the velocity limit are clamped too, and stop at the position limit.
  const CommandResult v = s.c.jointCommand("left", kVelocityMode, {"left_w0"}, {9.0}, s.now);
  EXPECT_TRUE(v.clamped);
  for (int i = 0; i < 200; ++i) {
    s.c.jointCommand("left", kVelocityMode, {"left_w0"}, {9.0}, s.now);
    s.run(0.01);
    EXPECT_LE(s.c.velocities()[model()->variableIndex("left_w0")], 4.0 + 1e-9);
  }
  EXPECT_NEAR(s.q("left_w0"), 3.059, 1e-9);
}

TEST(Controller, VelocityCommandTimesOutToAHold) {
  Sim s;
  ASSERT_TRUE(s.c.jointCommand("right", kVelocityMode, {"right_e0"}, {0.5}, s.now).ok());
  s.run(0.1);
  const double moving = s.q("right_e0");
  EXPECT_NEAR(moving, 0.05, 1e-6);
  s.run(0.3);  // no refresh: past the 0.2 s timeout the arm holds
  const double held = s.q("right_e0");
  EXPECT_LT(held, 0.5 * 0.2 + 0.011);
  s.run(1.0);
  EXPECT_DOUBLE_EQ(s.q("right_e0"), held);
  // The timeout is configurable, like /robot/limb/<side>/joint_command_timeout.
  ASSERT_TRUE(s.c.setCommandTimeout("right", 1.0).ok());
  ASSERT_TRUE(s.c.jointCommand("right", kVelocityMode, {"right_e0"}, {0.5}, s.now).ok());
  s.run(0.8);
  EXPECT_NEAR(s.q("right_e0"), held + 0.4, 1e-6);
  EXPECT_FALSE(s.c.setCommandTimeout("right", 0.0).ok());
}

TEST(Controller, NothingMovesWhileDisabled) {
  Sim s(false);
  const CommandResult r = s.c.jointCommand("left", kPositionMode, {"left_s0"}, {0.5}, s.now);
  EXPECT_EQ(r.status, CommandStatus::kIgnored);
  EXPECT_NE(r.message.find("disabled"), std::string::npos);
  EXPECT_EQ(s.c.headPan(1.0, 1.0, kPanVoid).status, CommandStatus::kIgnored);
  s.run(1.0);
  EXPECT_EQ(s.q("left_s0"), 0.0);
  EXPECT_EQ(s.c.headPanAngle(), 0.0);
  // Disabling mid-motion freezes the arm; enabling again holds there (no jump).
  ASSERT_TRUE(s.c.setEnabled(true).ok());
  s.c.jointCommand("left", kPositionMode, {"left_s0"}, {1.0}, s.now);
  s.run(0.5);
  ASSERT_TRUE(s.c.setEnabled(false).ok());
  const double frozen = s.q("left_s0");
  s.run(1.0);
  EXPECT_EQ(s.q("left_s0"), frozen);
  ASSERT_TRUE(s.c.setEnabled(true).ok());
  s.run(1.0);
  EXPECT_EQ(s.q("left_s0"), frozen);
}

TEST(Controller, MalformedCommandsAreRejectedAndChangeNothing) {
  Sim s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::string limb;
    int mode;
    std::vector<std::string> names;
    std::vector<double> values;
    std::string expect;  // part of the message
  };
  const std::vector<Case> cases = {
      {"left", kPositionMode, {"left_s7"}, {0.3}, "unknown joint 'left_s7'"},
      {"left", kPositionMode, {"right_s0"}, {0.3}, "unknown joint 'right_s0' for the left limb"},
      {"left", kPositionMode, {"left_s0"}, {nan}, "not finite"},
      {"left", kVelocityMode, {"left_s0"}, {std::numeric_limits<double>::infinity()}, "not finite"},
      {"left", kPositionMode, {"left_s0", "left_s1"}, {0.3}, "2 joint names but 1 command values"},
      {"left", 7, {"left_s0"}, {0.3}, "unknown mode 7"},
      {"left", kTorqueMode, {"left_s0"}, {0.3}, "TORQUE_MODE"},
      {"left", kPositionMode, {"left_s0", "left_s0"}, {0.3, 0.4}, "named twice"},
      {"left", kPositionMode, {}, {}, "no joint names"},
      {"middle", kPositionMode, {"left_s0"}, {0.3}, "unknown limb"},
  };
  for (const Case& c : cases) {
    // Valid names alongside a bad one: the whole command is rejected.
    const CommandResult r = s.c.jointCommand(c.limb, c.mode, c.names, c.values, s.now);
    EXPECT_EQ(r.status, CommandStatus::kRejected) << c.expect;
    EXPECT_NE(r.message.find(c.expect), std::string::npos) << r.message;
  }
  s.run(1.0);
  for (double q : s.c.positions()) EXPECT_EQ(q, 0.0);
  EXPECT_EQ(s.c.headPan(nan, 1.0, kPanVoid).status, CommandStatus::kRejected);
  EXPECT_EQ(s.c.headPan(0.3, 1.0, 9).status, CommandStatus::kRejected);
  s.run(0.5);
  EXPECT_EQ(s.c.headPanAngle(), 0.0);
}

TEST(Controller, StopResetAndEnableFollowTheRobot) {
  Sim s;
  s.c.stop();
  EXPECT_TRUE(s.c.stopped());
  EXPECT_FALSE(s.c.enabled());
  EXPECT_EQ(s.c.setEnabled(true).status, CommandStatus::kRejected);  // stopped: reset first
  s.c.reset();
  EXPECT_FALSE(s.c.stopped());
  EXPECT_FALSE(s.c.enabled());
  EXPECT_TRUE(s.c.setEnabled(true).ok());
  EXPECT_TRUE(s.c.enabled());
}

TEST(Controller, HeadPansWithinItsRangeAndNods) {
  Sim s;
  const CommandResult r = s.c.headPan(2.5, 1.0, kPanVoid);
  EXPECT_TRUE(r.clamped);
  s.run(0.1);
  EXPECT_TRUE(s.c.headTurning());
  s.run(3.0);
  EXPECT_NEAR(s.c.headPanAngle(), 1.5708, 1e-5);
  EXPECT_FALSE(s.c.headTurning());
  // Disabling the pan servo stops it; speed_ratio slows it.
  ASSERT_TRUE(s.c.headPan(0.0, 0.1, kPanDisable).ok());
  s.run(1.0);
  EXPECT_NEAR(s.c.headPanAngle(), 1.5708, 1e-5);
  ASSERT_TRUE(s.c.headPan(0.0, 0.1, kPanEnable).ok());
  s.run(1.0);
  EXPECT_NEAR(s.c.headPanAngle(), 1.5708 - 0.15, 1e-5);
  EXPECT_TRUE(s.c.nod(s.now).ok());
  EXPECT_TRUE(s.c.nodding(s.now + 0.5));
  EXPECT_FALSE(s.c.nodding(s.now + 1.1));
}

TEST(CameraManager, SixResolutionsAndAtMostTwoOpen) {
  CameraManager m({"head_camera", "left_hand_camera", "right_hand_camera"});
  EXPECT_EQ(CameraManager::resolutions().size(), 6u);
  std::string message;
  EXPECT_EQ(m.open("head_camera", 640, 400, 30, &message), CameraManager::kOk);
  EXPECT_EQ(m.open("left_hand_camera", 1280, 800, 0, &message), CameraManager::kOk);
  EXPECT_EQ(m.mode("left_hand_camera").fps, 30.0);
  EXPECT_EQ(m.open("right_hand_camera", 320, 200, 30, &message), CameraManager::kBusy);
  EXPECT_NE(message.find("close one first"), std::string::npos);
  EXPECT_FALSE(m.isOpen("right_hand_camera"));
  EXPECT_EQ(m.open("head_camera", 320, 200, 15, &message), CameraManager::kOk);  // reconfigure an open one
  EXPECT_EQ(m.mode("head_camera").width, 320);
  EXPECT_EQ(m.open("head_camera", 800, 600, 30, &message), CameraManager::kInvalid);
  EXPECT_EQ(m.mode("head_camera").width, 320);  // unchanged
  EXPECT_EQ(m.open("head_camera", 640, 400, 500, &message), CameraManager::kInvalid);
  EXPECT_EQ(m.open("tail_camera", 640, 400, 30, &message), CameraManager::kNoSuchCamera);
  EXPECT_EQ(m.close("left_hand_camera", &message), CameraManager::kOk);
  EXPECT_EQ(m.open("right_hand_camera", 320, 200, 30, &message), CameraManager::kOk);
  EXPECT_EQ(m.openCameras(), (std::vector<std::string>{"head_camera", "right_hand_camera"}));
}

TEST(Navigators, PressesLastTheirDurationAndWheelsWrap) {
  Navigators n;
  std::string message;
  EXPECT_EQ(Navigators::names().size(), 4u);
  ASSERT_TRUE(n.press("torso_left", 0, 0.2, 10.0, &message));
  EXPECT_TRUE(n.state("torso_left").buttons[0]);
  EXPECT_FALSE(n.state("left").buttons[0]);
  n.update(10.1);
  EXPECT_TRUE(n.state("torso_left").buttons[0]);
  n.update(10.25);
  EXPECT_FALSE(n.state("torso_left").buttons[0]);
  EXPECT_FALSE(n.press("left", 3, 0.2, 0.0, &message));
  EXPECT_FALSE(n.press("knee", 0, 0.2, 0.0, &message));
  ASSERT_TRUE(n.turn("right", -3, &message));
  EXPECT_EQ(n.state("right").wheel, 253);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
