// Analytic inverse kinematics of a two-segment limb (shoulder-elbow-palm, hip-knee-ankle).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bala/person/body_model.h"

namespace bala {
namespace person {

struct TwoLinkSolution {
  Eigen::Vector3d middle;        // elbow or knee
  Eigen::Vector3d end;           // the reached end point: the target itself when reachable
  bool reachable = true;         // |target - root| within [|a - b|, a + b]
  double clamp_distance = 0.0;   // |target - end|
};

// Places the middle joint of a limb rooted at `root` with segment lengths a (root-middle) and
// b (middle-end) so that the end reaches `target`. An unreachable target is clamped onto the
// reachable shell (the sphere of radius a + b, or |a - b| when too close) along the same
// direction. The middle joint lies in the plane spanned by the limb axis and `pole` (the
// direction the elbow or knee should point to); if pole is parallel to the axis, `fallback` is used.
TwoLinkSolution solveTwoLink(const Eigen::Vector3d& root, const Eigen::Vector3d& target, double a, double b,
                             const Eigen::Vector3d& pole, const Eigen::Vector3d& fallback);

// The natural elbow direction: down, a little outward and back in the torso frame (forward
// and out when the hand is raised to the head), turned by `swivel` (rad, positive raises the
// elbow outward) about the shoulder-target axis.
Eigen::Vector3d elbowPole(const Eigen::Matrix3d& torso_rotation, Hand hand, const Eigen::Vector3d& shoulder,
                          const Eigen::Vector3d& target, double swivel);

}  // namespace person
}  // namespace bala
