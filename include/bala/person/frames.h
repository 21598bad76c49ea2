// Small pose helpers shared by the worlds the person acts in (the kinematic reference world
// and the Bullet stand-in's PersonWorld).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Geometry>

namespace bala {
namespace person {

// A pose at (x, y, z) turned by yaw (rad) about the world's z axis.
inline Eigen::Isometry3d yawFrame(double x, double y, double z, double yaw) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.translation() = Eigen::Vector3d(x, y, z);
  return f;
}

// The yaw (rad) of a pose's x axis in the world's xy plane.
inline double headingOf(const Eigen::Isometry3d& f) { return std::atan2(f.linear()(1, 0), f.linear()(0, 0)); }

inline bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace person
}  // namespace bala
