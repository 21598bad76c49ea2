#include "bala/standin/endpoint.h"

#include <algorithm>
#include <stdexcept>

namespace bala {
namespace standin {

EndpointKinematics::EndpointKinematics(const RobotModel& model, const std::string& endpoint)
    : model_(model), endpoint_(endpoint), link_(model.linkIndex(endpoint)) {
  if (link_ < 0) throw std::runtime_error("the robot model has no endpoint link '" + endpoint + "'");
  for (int link = link_; model.links()[link].parent_joint >= 0;) {
    const RobotJoint& joint = model.joints()[model.links()[link].parent_joint];
    if (joint.variable >= 0) chain_.push_back(model.links()[link].parent_joint);
    link = joint.parent_link;
  }
  std::reverse(chain_.begin(), chain_.end());
}

EndpointState EndpointKinematics::compute(const std::vector<Eigen::Isometry3d>& link_poses,
                                          const std::vector<double>& qdot) const {
  if (static_cast<int>(qdot.size()) != model_.variableCount())
    throw std::invalid_argument("EndpointKinematics: expected " + std::to_string(model_.variableCount()) +
                                " joint velocities");
  if (link_poses.size() != model_.links().size())
    throw std::invalid_argument("EndpointKinematics: expected the poses of all " +
                                std::to_string(model_.links().size()) + " links");
  EndpointState state;
  state.pose = link_poses[link_];
  const Eigen::Matrix<double, 6, Eigen::Dynamic> j = jacobian(link_poses);
  for (std::size_t c = 0; c < chain_.size(); ++c) {
    const double rate = qdot[model_.joints()[chain_[c]].variable];
    if (rate == 0.0) continue;
    state.linear += j.col(c).head<3>() * rate;
    state.angular += j.col(c).tail<3>() * rate;
  }
  return state;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> EndpointKinematics::jacobian(
    const std::vector<Eigen::Isometry3d>& link_poses) const {
  if (link_poses.size() != model_.links().size())
    throw std::invalid_argument("EndpointKinematics: expected the poses of all " +
                                std::to_string(model_.links().size()) + " links");
  Eigen::Matrix<double, 6, Eigen::Dynamic> j = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, chain_.size());
  const Eigen::Vector3d tip = link_poses[link_].translation();
  for (std::size_t c = 0; c < chain_.size(); ++c) {
    const RobotJoint& joint = model_.joints()[chain_[c]];
    // The child link's frame is the joint frame moved along or about the axis, which leaves the
    // axis itself, and for a revolute joint the frame's origin, where they are.
    const Eigen::Isometry3d& frame = link_poses[joint.child_link];
    const Eigen::Vector3d axis = frame.linear() * joint.axis.normalized();
    if (joint.type == RobotJoint::Type::kPrismatic) {
      j.col(c).head<3>() = axis;
    } else {
      j.col(c).head<3>() = axis.cross(tip - frame.translation());
      j.col(c).tail<3>() = axis;
    }
  }
  return j;
}

EndpointState EndpointKinematics::compute(const std::vector<double>& q, const std::vector<double>& qdot) const {
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(q, &poses);
  return compute(poses, qdot);
}

}  // namespace standin
}  // namespace bala
