// Tests of the stand-in's endpoint states (pose by forward kinematics, twist from the joint
// velocities) and digital I/O (Baxter's component names, output commands, the navigators'
// buttons and lights), all without ROS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "bala/standin/digital_io.h"
#include "bala/standin/endpoint.h"
#include "bala/standin/navigators.h"
#include "bala/standin/robot_model.h"

using namespace bala::standin;

namespace {
std::shared_ptr<RobotModel> model() {
  static auto m = RobotModel::fromUrdfFile(std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf");
  return m;
}
// Random joint positions within the limits (and velocities within theirs).
std::vector<double> randomWithin(std::mt19937* rng, bool velocities) {
  std::vector<double> q(model()->variableCount());
  for (int v = 0; v < model()->variableCount(); ++v) {
    const RobotJoint& j = model()->variableJoint(v);
    const double lo = velocities ? -j.velocity : j.lower, hi = velocities ? j.velocity : j.upper;
    q[v] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}
}  // namespace

TEST(Endpoint, ChainRunsFromTheBaseThroughTheSevenArmJoints) {
  EXPECT_EQ(model()->links()[0].name, "base");
  for (const char* side : {"left", "right"}) {
    const EndpointKinematics k(*model(), std::string(side) + "_gripper");
    ASSERT_EQ(k.chain().size(), 7u) << side;
    const char* joints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
    for (int i = 0; i < 7; ++i)
      EXPECT_EQ(model()->joints()[k.chain()[i]].name, std::string(side) + "_" + joints[i]);
  }
  EXPECT_THROW(EndpointKinematics(*model(), "left_flipper"), std::runtime_error);
  const EndpointKinematics k(*model(), "left_gripper");
  const std::vector<double> q(model()->variableCount(), 0.0);
  EXPECT_THROW(k.compute(q, std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(Endpoint, PoseIsTheForwardKinematicsOfTheGripperLink) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = randomWithin(&rng, false);
    std::vector<Eigen::Isometry3d> poses;
    model()->forwardKinematics(q, &poses);
    for (const char* side : {"left", "right"}) {
      const std::string link = std::string(side) + "_gripper";
      const EndpointState s = EndpointKinematics(*model(), link).compute(q, std::vector<double>(q.size(), 0.0));
      EXPECT_TRUE(s.pose.isApprox(poses[model()->linkIndex(link)], 1e-12)) << link;
      EXPECT_TRUE(s.force.isZero() && s.torque.isZero());
    }
  }
  // At zero angles the left gripper is out to the robot's left (+y) and in front of it (+x).
  const std::vector<double> zero(model()->variableCount(), 0.0);
  const EndpointState left = EndpointKinematics(*model(), "left_gripper").compute(zero, zero);
  const EndpointState right = EndpointKinematics(*model(), "right_gripper").compute(zero, zero);
  EXPECT_GT(left.pose.translation().y(), 0.3);
  EXPECT_LT(right.pose.translation().y(), -0.3);
  EXPECT_GT(left.pose.translation().x(), 0.5);
  EXPECT_NEAR(left.pose.translation().x(), right.pose.translation().x(), 1e-6);  // mirror images
}

TEST(Endpoint, TwistOfAStillArmIsZeroWhateverTheOtherJointsDo) {
  std::mt19937 rng(11);
  const std::vector<double> q = randomWithin(&rng, false);
  std::vector<double> qdot = randomWithin(&rng, true);
  for (int v = 0; v < model()->variableCount(); ++v)
    if (model()->variableNames()[v].rfind("left_", 0) == 0) qdot[v] = 0.0;  // the left arm still, the rest moving
  const EndpointState s = EndpointKinematics(*model(), "left_gripper").compute(q, qdot);
  EXPECT_EQ(s.linear, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.angular, Eigen::Vector3d::Zero());
  const EndpointState moving = EndpointKinematics(*model(), "right_gripper").compute(q, qdot);
  EXPECT_GT(moving.linear.norm() + moving.angular.norm(), 0.0);
}

TEST(Endpoint, TwistMatchesTheFiniteDifferenceOfThePose) {
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = randomWithin(&rng, false), qdot = randomWithin(&rng, true);
    std::vector<double> q_plus(q), q_minus(q);
    for (std::size_t v = 0; v < q.size(); ++v) {
      q_plus[v] += h * qdot[v];
      q_minus[v] -= h * qdot[v];
    }
    for (const char* side : {"left", "right"}) {
      const EndpointKinematics k(*model(), std::string(side) + "_gripper");
      const std::vector<double> zero(q.size(), 0.0);
      const EndpointState s = k.compute(q, qdot);
      const Eigen::Isometry3d plus = k.compute(q_plus, zero).pose, minus = k.compute(q_minus, zero).pose;
      const Eigen::Vector3d linear = (plus.translation() - minus.translation()) / (2.0 * h);
      const Eigen::AngleAxisd turn(plus.linear() * minus.linear().transpose());  // in the base frame
      const Eigen::Vector3d angular = turn.axis() * turn.angle() / (2.0 * h);
      EXPECT_LT((s.linear - linear).norm(), 1e-5 * (1.0 + linear.norm())) << side << " trial " << trial;
      EXPECT_LT((s.angular - angular).norm(), 1e-5 * (1.0 + angular.norm())) << side << " trial " << trial;
    }
  }
}

TEST(DigitalIO, BaxterComponentNamesAndDirections) {
  const DigitalIO io;
  for (const char* name : {"left_inner_light", "left_outer_light", "right_inner_light", "right_outer_light",
                           "torso_left_inner_light", "torso_left_outer_light", "torso_right_inner_light",
                           "torso_right_outer_light", "head_red_light", "head_yellow_light", "head_green_light"}) {
    ASSERT_NE(io.find(name), nullptr) << name;
    EXPECT_TRUE(io.find(name)->output) << name;
    EXPECT_FALSE(io.find(name)->state) << name;
  }
  for (const char* name : {"left_lower_cuff", "left_lower_button", "left_upper_button", "left_shoulder_button",
                           "right_lower_cuff", "right_upper_button", "left_button_ok", "left_button_back",
                           "left_button_show", "right_button_ok", "torso_left_button_back",
                           "torso_right_button_show"}) {
    ASSERT_NE(io.find(name), nullptr) << name;
    EXPECT_FALSE(io.find(name)->output) << name;
  }
  EXPECT_EQ(io.find("left_itb_light_outer"), nullptr);  // the pre-1.0 name is not Baxter 1.2.0's
  EXPECT_EQ(io.index("nose_light"), -1);
  std::vector<std::string> names;
  for (const auto& c : io.components()) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate component name";
}

TEST(DigitalIO, CommandsSetOutputsAndRefuseEverythingElse) {
  DigitalIO io;
  std::string message;
  EXPECT_TRUE(io.command("left_outer_light", true, &message)) << message;
  EXPECT_TRUE(io.find("left_outer_light")->state);
  EXPECT_TRUE(io.command("left_outer_light", true, &message));  // again: still fine
  EXPECT_TRUE(io.command("left_outer_light", false, &message));
  EXPECT_FALSE(io.find("left_outer_light")->state);

  EXPECT_TRUE(io.command("head_green_light", true, &message));
  std::vector<bool> before;
  for (const auto& c : io.components()) before.push_back(c.state);
  EXPECT_FALSE(io.command("nose_light", true, &message));
  EXPECT_NE(message.find("unknown digital component 'nose_light'"), std::string::npos) << message;
  EXPECT_FALSE(io.command("left_lower_cuff", true, &message));
  EXPECT_NE(message.find("is an input"), std::string::npos) << message;
  EXPECT_FALSE(io.command("", true, &message));
  EXPECT_FALSE(io.setInput("left_inner_light", true, &message));
  EXPECT_NE(message.find("is an output"), std::string::npos) << message;
  std::vector<bool> after;
  for (const auto& c : io.components()) after.push_back(c.state);
  EXPECT_EQ(before, after);

  EXPECT_TRUE(io.setInput("right_lower_cuff", true, &message)) << message;
  EXPECT_TRUE(io.find("right_lower_cuff")->state);
}

TEST(DigitalIO, NavigatorButtonsAreInputsAndItsLightsOutputs) {
  DigitalIO io;
  Navigators navigators;
  std::string message;
  EXPECT_TRUE(io.syncNavigators(&navigators).empty());
  ASSERT_TRUE(navigators.press("torso_right", 2, 0.5, 10.0, &message)) << message;
  ASSERT_TRUE(navigators.press("left", 0, 0.5, 10.0, &message)) << message;
  const std::vector<int> changed = io.syncNavigators(&navigators);
  ASSERT_EQ(changed.size(), 2u);
  std::vector<std::string> changed_names;
  for (int i : changed) changed_names.push_back(io.components()[i].name);
  std::sort(changed_names.begin(), changed_names.end());
  EXPECT_EQ(changed_names, (std::vector<std::string>{"left_button_ok", "torso_right_button_show"}));
  EXPECT_TRUE(io.find("left_button_ok")->state);
  EXPECT_FALSE(io.find("left_button_back")->state);
  EXPECT_TRUE(io.syncNavigators(&navigators).empty());  // nothing new
  navigators.update(10.6);                               // released
  EXPECT_EQ(io.syncNavigators(&navigators).size(), 2u);
  EXPECT_FALSE(io.find("left_button_ok")->state);

  EXPECT_TRUE(io.command("torso_left_inner_light", true, &message));
  EXPECT_TRUE(io.command("right_outer_light", true, &message));
  io.syncNavigators(&navigators);
  EXPECT_TRUE(navigators.state("torso_left").lights[0]);
  EXPECT_FALSE(navigators.state("torso_left").lights[1]);
  EXPECT_TRUE(navigators.state("right").lights[1]);
  EXPECT_FALSE(navigators.state("left").lights[0] || navigators.state("left").lights[1]);
  EXPECT_TRUE(io.command("torso_left_inner_light", false, &message));
  io.syncNavigators(&navigators);
  EXPECT_FALSE(navigators.state("torso_left").lights[0]);
  EXPECT_FALSE(navigators.setLight("elbow", 0, true));
  EXPECT_FALSE(navigators.setLight("left", 2, true));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
