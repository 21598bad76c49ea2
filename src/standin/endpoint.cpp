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
  const Eigen::Vector3d tip = state.pose.translation();
  for (const int j : chain_) {
    const RobotJoint& joint = model_.joints()[j];
    const double rate = qdot[joint.variable];
    if (rate == 0.0) continue;
    // The child link's frame is the joint frame moved along or about the axis, which leaves the
    // axis itself, and for a revolute joint the frame's origin, where they are.
    const Eigen::Isometry3d& frame = link_poses[joint.child_link];
    const Eigen::Vector3d axis = frame.linear() * joint.axis.normalized();
    if (joint.type == RobotJoint::Type::kPrismatic) {
      state.linear += axis * rate;
    } else {
      state.angular += axis * rate;
      state.linear += axis.cross(tip - frame.translation()) * rate;
    }
  }
  return state;
}

EndpointState EndpointKinematics::compute(const std::vector<double>& q, const std::vector<double>& qdot) const {
  std::vector<Eigen::Isometry3d> poses;
  model_.forwardKinematics(q, &poses);
  return compute(poses, qdot);
}

}  // namespace standin
}  // namespace bala
