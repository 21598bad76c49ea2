// The robot's kinematic tree, read from a URDF (urdfdom, no ROS): links with their
// primitive visual and collision geometry, joints with limits, and forward kinematics
// with Eigen. The same URDF is robot_description for rviz and robot_state_publisher.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bala {
namespace standin {

struct RobotGeometry {
  enum class Type { kBox, kCylinder, kSphere };
  Type type = Type::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: extents; cylinder: (radius, radius, length); sphere: (r, r, r)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // link <- geometry
  std::string material;                                      // URDF material name ("" if none)
  Eigen::Vector4d rgba{0.5, 0.5, 0.5, 1.0};
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;  // index into joints(), -1 for the root
  std::vector<RobotGeometry> visuals;
  std::vector<RobotGeometry> collisions;
};

struct RobotJoint {
  enum class Type { kFixed, kRevolute, kContinuous, kPrismatic };
  std::string name;
  Type type = Type::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link <- joint frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0;  // position limits (rad or m); continuous: -inf..inf
  double velocity = 0.0;            // velocity limit (rad/s or m/s)
  int variable = -1;                // index into the joint-position vector, -1 when fixed
};

class RobotModel {
 public:
  // Parses a URDF document or file; throws std::runtime_error naming the problem
  // (parse error, mesh geometry, a movable joint without limits).
  static std::shared_ptr<RobotModel> fromUrdfString(const std::string& xml);
  static std::shared_ptr<RobotModel> fromUrdfFile(const std::string& path);

  const std::string& name() const { return name_; }
  // Links in topological order: every parent comes before its children; links()[0] is the root.
  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  // Names of the movable joints, in the order of the joint-position vector.
  const std::vector<std::string>& variableNames() const { return variable_names_; }
  int variableCount() const { return static_cast<int>(variable_names_.size()); }
  int variableIndex(const std::string& joint_name) const;  // -1 if unknown or fixed
  int linkIndex(const std::string& link_name) const;       // -1 if unknown
  const RobotJoint& variableJoint(int variable) const { return joints_[variable_joint_[variable]]; }

  // Poses of all links (root <- link), in links() order, for joint positions q
  // (variableCount() values; positions are used as given, not clamped).
  void forwardKinematics(const std::vector<double>& q, std::vector<Eigen::Isometry3d>* link_poses) const;

 private:
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::vector<std::string> variable_names_;
  std::vector<int> variable_joint_;
  std::map<std::string, int> link_index_;
  std::map<std::string, int> variable_index_;
};

}  // namespace standin
}  // namespace bala
