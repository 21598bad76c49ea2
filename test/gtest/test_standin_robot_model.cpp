// Tests of the stand-in's URDF and its parsing: Baxter's joint names and limits (from
// ARCHITECTURE.md), the camera and screen links, REP 103 optical frames, kinematics.
#include <gtest/gtest.h>

#include <cmath>

#include "bala/standin/robot_model.h"

using namespace bala::standin;

namespace {
std::shared_ptr<RobotModel> model() {
  static auto m = RobotModel::fromUrdfFile(std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf");
  return m;
}
std::vector<double> neutral() {
  std::vector<double> q(model()->variableCount(), 0.0);
  const double pose[7] = {0, -0.55, 0, 0.75, 0, 1.26, 0};
  const char* joints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  for (const char* side : {"left", "right"})
    for (int k = 0; k < 7; ++k) q[model()->variableIndex(std::string(side) + "_" + joints[k])] = pose[k];
  return q;
}
Eigen::Isometry3d link(const std::vector<Eigen::Isometry3d>& poses, const std::string& name) {
  return poses[model()->linkIndex(name)];
}
}  // namespace

TEST(RobotModel, BaxterJointNamesAndLimits) {
  // ARCHITECTURE.md, "Baxter SDK interface": limits (rad) and velocity limits (rad/s).
  struct Limit {
    const char* joint;
    double lower, upper, velocity;
  };
  const Limit limits[] = {{"s0", -1.7017, 1.7017, 1.5}, {"s1", -2.147, 1.047, 1.5}, {"e0", -3.0542, 3.0542, 1.5},
                          {"e1", -0.05, 2.618, 1.5},    {"w0", -3.059, 3.059, 4.0}, {"w1", -1.5708, 2.094, 4.0},
                          {"w2", -3.059, 3.059, 4.0}};
  EXPECT_EQ(model()->name(), "baxter");
  EXPECT_EQ(model()->variableCount(), 15);
  for (const char* side : {"left", "right"}) {
    for (const Limit& l : limits) {
      const std::string name = std::string(side) + "_" + l.joint;
      const int v = model()->variableIndex(name);
      ASSERT_GE(v, 0) << name;
      const RobotJoint& j = model()->variableJoint(v);
      EXPECT_EQ(j.type, RobotJoint::Type::kRevolute) << name;
      EXPECT_DOUBLE_EQ(j.lower, l.lower) << name;
      EXPECT_DOUBLE_EQ(j.upper, l.upper) << name;
      EXPECT_DOUBLE_EQ(j.velocity, l.velocity) << name;
    }
  }
  const int head = model()->variableIndex("head_pan");
  ASSERT_GE(head, 0);
  EXPECT_NEAR(model()->variableJoint(head).upper, M_PI / 2, 1e-4);
  EXPECT_NEAR(model()->variableJoint(head).lower, -M_PI / 2, 1e-4);
}

TEST(RobotModel, HasTheCameraScreenAndChestLinks) {
  for (const char* name : {"base", "torso", "pedestal", "head", "screen", "display", "head_camera", "left_hand_camera",
                           "right_hand_camera", "left_gripper", "right_gripper", "camera_link",
                           "camera_rgb_optical_frame", "camera_depth_optical_frame"})
    EXPECT_GE(model()->linkIndex(name), 0) << name;
  EXPECT_EQ(model()->links()[0].name, "base");
  // Parents come before children.
  for (std::size_t i = 1; i < model()->links().size(); ++i) {
    const int parent = model()->joints()[model()->links()[i].parent_joint].parent_link;
    EXPECT_LT(parent, static_cast<int>(i));
  }
  bool face = false;
  for (const auto& g : model()->links()[model()->linkIndex("display")].visuals) face = face || g.material == "face_screen";
  EXPECT_TRUE(face);
}

TEST(RobotModel, CameraFramesAreRep103Optical) {
  std::vector<Eigen::Isometry3d> poses;
  model()->forwardKinematics(neutral(), &poses);
  // Head camera: z forward and a little down, x to the robot's right, y down.
  const Eigen::Matrix3d head = link(poses, "head_camera").linear();
  EXPECT_GT(head.col(2).x(), 0.9);
  EXPECT_LT(head.col(2).z(), -0.2);
  EXPECT_NEAR(head.col(0).y(), -1.0, 1e-6);
  EXPECT_LT(head.col(1).z(), -0.9);
  const Eigen::Matrix3d chest = link(poses, "camera_rgb_optical_frame").linear();
  EXPECT_GT(chest.col(2).x(), 0.95);
  EXPECT_NEAR(chest.col(0).y(), -1.0, 1e-6);
  EXPECT_TRUE(link(poses, "camera_depth_optical_frame").isApprox(link(poses, "camera_rgb_optical_frame")));
  // Hand cameras look along the gripper (down at the neutral pose).
  EXPECT_LT(link(poses, "left_hand_camera").linear().col(2).z(), -0.95);
  // The face display looks forward.
  EXPECT_GT(link(poses, "display").linear().col(2).x(), 0.95);
}

TEST(RobotModel, ArmsMirrorEachOtherAndMoveWithTheirJoints) {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> q = neutral();
  model()->forwardKinematics(q, &poses);
  const Eigen::Vector3d left = link(poses, "left_gripper").translation();
  const Eigen::Vector3d right = link(poses, "right_gripper").translation();
  EXPECT_NEAR(left.x(), right.x(), 1e-6);
  EXPECT_NEAR(left.y(), -right.y(), 1e-6);
  EXPECT_NEAR(left.z(), right.z(), 1e-6);
  // Neutral: grippers out in front at about base height, pointing down.
  EXPECT_GT(left.x(), 0.5);
  EXPECT_GT(left.y(), 0.6);
  EXPECT_NEAR(left.z(), 0.1, 0.1);
  EXPECT_LT(link(poses, "left_gripper").linear().col(2).z(), -0.95);
  // s0 turns the whole arm about the vertical shoulder axis.
  const Eigen::Vector3d axis = link(poses, "left_upper_shoulder").translation();
  q[model()->variableIndex("left_s0")] = 0.5;
  std::vector<Eigen::Isometry3d> turned;
  model()->forwardKinematics(q, &turned);
  const Eigen::Vector3d moved = link(turned, "left_gripper").translation();
  EXPECT_NEAR((moved - axis).head<2>().norm(), (left - axis).head<2>().norm(), 1e-9);
  EXPECT_NEAR(moved.z(), left.z(), 1e-9);
  EXPECT_GT((moved - left).norm(), 0.2);
  EXPECT_TRUE(link(turned, "right_gripper").isApprox(link(poses, "right_gripper")));
}

TEST(RobotModel, RejectsUnusableDescriptions) {
  EXPECT_THROW(RobotModel::fromUrdfString("<robot name='x'><link name='a'/>"), std::runtime_error);
  EXPECT_THROW(RobotModel::fromUrdfFile("/nonexistent.urdf"), std::runtime_error);
  const std::string mesh =
      "<robot name='m'><link name='a'><visual><geometry><mesh filename='x.stl'/></geometry></visual></link></robot>";
  try {
    RobotModel::fromUrdfString(mesh);
    FAIL() << "a mesh geometry was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh"), std::string::npos);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
