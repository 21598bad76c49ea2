#include "bala/person/two_link_ik.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace person {

namespace {

// Component of v perpendicular to the unit vector axis.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return v - axis * v.dot(axis);
}

}  // namespace

TwoLinkSolution solveTwoLink(const Eigen::Vector3d& root, const Eigen::Vector3d& target, double a, double b,
                             const Eigen::Vector3d& pole, const Eigen::Vector3d& fallback) {
  TwoLinkSolution s;
  const Eigen::Vector3d to_target = target - root;
  const double d = to_target.norm();
  const double d_max = a + b;
  const double d_min = std::abs(a - b);
  Eigen::Vector3d dir;
  if (d > 1e-9) {
    dir = to_target / d;
  } else {
    // Target on the root: any direction away from the pole will do.
    dir = perpendicular(fallback, pole.normalized());
    dir = dir.norm() > 1e-9 ? dir.normalized() : Eigen::Vector3d::UnitX();
  }
  s.reachable = d <= d_max && d >= d_min;
  const double dc = std::clamp(d, d_min, d_max);
  s.end = root + dir * dc;
  s.clamp_distance = s.reachable ? 0.0 : (target - s.end).norm();
  if (s.reachable) s.end = target;  // exact, no round-off from the clamp

  // Law of cosines: distance x along the axis to the middle joint's circle, circle radius r.
  double x = 0.0;
  if (dc > 1e-12) x = (a * a - b * b + dc * dc) / (2.0 * dc);
  const double r = std::sqrt(std::max(0.0, a * a - x * x));
  Eigen::Vector3d bend = perpendicular(pole, dir);
  if (bend.norm() < 1e-6) bend = perpendicular(fallback, dir);
  if (bend.norm() < 1e-9) bend = perpendicular(Eigen::Vector3d::UnitZ(), dir);
  if (bend.norm() < 1e-9) bend = perpendicular(Eigen::Vector3d::UnitX(), dir);
  s.middle = root + dir * x + bend.normalized() * r;
  return s;
}

Eigen::Vector3d elbowPole(const Eigen::Matrix3d& torso_rotation, Hand hand, const Eigen::Vector3d& shoulder,
                          const Eigen::Vector3d& target, double swivel) {
  const double outward = hand == Hand::Left ? 1.0 : -1.0;
  // Hands below the shoulder: the elbow points down, a little out and back. Hands raised to
  // the head: it comes forward (as when holding a phone to the ear).
  const Eigen::Vector3d local_target = torso_rotation.transpose() * (target - shoulder);
  const double raised = std::clamp(local_target.z() / 0.3, 0.0, 1.0);
  const Eigen::Vector3d low(-0.3, 0.45 * outward, -1.0), high(0.9, 0.5 * outward, -0.7);
  Eigen::Vector3d pole = torso_rotation * (low + (high - low) * raised);
  if (swivel != 0.0) {
    const Eigen::Vector3d axis = target - shoulder;
    if (axis.norm() > 1e-9) pole = Eigen::AngleAxisd(outward * swivel, axis.normalized()) * pole;
  }
  return pole.normalized();
}

}  // namespace person
}  // namespace bala
