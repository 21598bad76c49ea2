#include "bala/standin/robot_model.h"

#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace bala {
namespace standin {

namespace {
Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

RobotGeometry toGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin, const std::string& link,
                         const char* what) {
  RobotGeometry g;
  g.origin = toIsometry(origin);
  if (!geometry) throw std::runtime_error("URDF link '" + link + "': " + what + " without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      g.type = RobotGeometry::Type::kBox;
      g.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*geometry);
      g.type = RobotGeometry::Type::kCylinder;
      g.size = Eigen::Vector3d(cyl.radius, cyl.radius, cyl.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
      g.type = RobotGeometry::Type::kSphere;
      g.size = Eigen::Vector3d::Constant(sphere.radius);
      break;
    }
    default:
      throw std::runtime_error("URDF link '" + link + "': " + what +
                               " uses a mesh; the stand-in supports box, cylinder and sphere only");
  }
  return g;
}
}  // namespace

std::shared_ptr<RobotModel> RobotModel::fromUrdfFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read URDF file '" + path + "'");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return fromUrdfString(buffer.str());
}

std::shared_ptr<RobotModel> RobotModel::fromUrdfString(const std::string& xml) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) throw std::runtime_error("URDF does not parse (see the urdfdom message above)");
  auto model = std::make_shared<RobotModel>();
  model->name_ = urdf_model->getName();
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw std::runtime_error("URDF has no root link");

  // Depth-first from the root keeps parents before children.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& link,
                                                                        int parent_joint) {
    RobotLink out;
    out.name = link->name;
    out.parent_joint = parent_joint;
    for (const auto& visual : link->visual_array) {
      RobotGeometry g = toGeometry(visual->geometry, visual->origin, link->name, "visual");
      if (visual->material) {
        g.material = visual->material->name;
        const auto& c = visual->material->color;
        g.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      out.visuals.push_back(g);
    }
    for (const auto& collision : link->collision_array)
      out.collisions.push_back(toGeometry(collision->geometry, collision->origin, link->name, "collision"));
    const int link_index = static_cast<int>(model->links_.size());
    model->link_index_[out.name] = link_index;
    model->links_.push_back(out);
    if (parent_joint >= 0) model->joints_[parent_joint].child_link = link_index;

    for (const auto& child : link->child_links) {
      const urdf::JointConstSharedPtr& uj = child->parent_joint;
      RobotJoint joint;
      joint.name = uj->name;
      joint.parent_link = link_index;
      joint.origin = toIsometry(uj->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      if (joint.axis.norm() > 0) joint.axis.normalize();
      switch (uj->type) {
        case urdf::Joint::REVOLUTE:
          joint.type = RobotJoint::Type::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          joint.type = RobotJoint::Type::kContinuous;
          break;
        case urdf::Joint::PRISMATIC:
          joint.type = RobotJoint::Type::kPrismatic;
          break;
        case urdf::Joint::FIXED:
          joint.type = RobotJoint::Type::kFixed;
          break;
        default:
          throw std::runtime_error("URDF joint '" + joint.name + "': only fixed, revolute, continuous and prismatic "
                                   "joints are supported");
      }
      if (joint.type != RobotJoint::Type::kFixed) {
        if (joint.type == RobotJoint::Type::kContinuous) {
          joint.lower = -std::numeric_limits<double>::infinity();
          joint.upper = std::numeric_limits<double>::infinity();
        } else {
          if (!uj->limits) throw std::runtime_error("URDF joint '" + joint.name + "' has no <limit>");
          joint.lower = uj->limits->lower;
          joint.upper = uj->limits->upper;
        }
        joint.velocity = uj->limits ? uj->limits->velocity : 0.0;
        joint.variable = static_cast<int>(model->variable_names_.size());
        model->variable_index_[joint.name] = joint.variable;
        model->variable_names_.push_back(joint.name);
        model->variable_joint_.push_back(static_cast<int>(model->joints_.size()));
      }
      const int joint_index = static_cast<int>(model->joints_.size());
      model->joints_.push_back(joint);
      visit(child, joint_index);
    }
  };
  visit(root, -1);
  return model;
}

int RobotModel::variableIndex(const std::string& joint_name) const {
  const auto it = variable_index_.find(joint_name);
  return it == variable_index_.end() ? -1 : it->second;
}

int RobotModel::linkIndex(const std::string& link_name) const {
  const auto it = link_index_.find(link_name);
  return it == link_index_.end() ? -1 : it->second;
}

void RobotModel::forwardKinematics(const std::vector<double>& q, std::vector<Eigen::Isometry3d>* link_poses) const {
  if (static_cast<int>(q.size()) != variableCount())
    throw std::invalid_argument("forwardKinematics: expected " + std::to_string(variableCount()) + " joint positions");
  link_poses->resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int parent_joint = links_[i].parent_joint;
    if (parent_joint < 0) {
      (*link_poses)[i] = Eigen::Isometry3d::Identity();
      continue;
    }
    const RobotJoint& joint = joints_[parent_joint];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.variable >= 0) {
      const double value = q[joint.variable];
      if (joint.type == RobotJoint::Type::kPrismatic)
        motion.translation() = joint.axis * value;
      else
        motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
    }
    (*link_poses)[i] = (*link_poses)[joint.parent_link] * joint.origin * motion;
  }
}

}  // namespace standin
}  // namespace bala
