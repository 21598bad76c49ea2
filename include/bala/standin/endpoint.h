// The state of a limb's endpoint as Baxter reports it on /robot/limb/<side>/endpoint_state,
// without ROS: the pose of the endpoint link (the gripper frame, <side>_gripper) in the
// model's root frame (base) by forward kinematics, its twist from the joint velocities
// (the chain's geometric Jacobian times qdot, also in the root frame, the linear part being the
// velocity of the endpoint's origin), and a zero wrench (the stand-in has no force sensing).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/standin/robot_model.h"

namespace bala {
namespace standin {

struct EndpointState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // root <- endpoint
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();        // m/s, root frame
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();       // rad/s, root frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         // N (always zero)
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();        // Nm (always zero)
};

class EndpointKinematics {
 public:
  // The chain from the model's root to the link `endpoint`; throws std::runtime_error when the
  // model has no such link. The model must outlive this object.
  EndpointKinematics(const RobotModel& model, const std::string& endpoint);

  const std::string& endpoint() const { return endpoint_; }
  // Movable joints (indices into model.joints()) from the root to the endpoint.
  const std::vector<int>& chain() const { return chain_; }

  // From link poses already computed by RobotModel::forwardKinematics() and joint velocities
  // qdot in the model's variable order (variableCount() values; throws std::invalid_argument otherwise).
  EndpointState compute(const std::vector<Eigen::Isometry3d>& link_poses, const std::vector<double>& qdot) const;
  // Runs the forward kinematics for joint positions q first.
  EndpointState compute(const std::vector<double>& q, const std::vector<double>& qdot) const;
  // The chain's geometric Jacobian at link poses from RobotModel::forwardKinematics(): 6 rows
  // (linear velocity of the endpoint's origin, then angular velocity, both in the root frame),
  // one column per chain() joint, in chain() order. compute()'s twist is this times qdot.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const std::vector<Eigen::Isometry3d>& link_poses) const;

 private:
  const RobotModel& model_;
  std::string endpoint_;
  int link_ = -1;
  std::vector<int> chain_;
};

}  // namespace standin
}  // namespace bala
