// Poses the person's body from a full command (pelvis, torso, head, hand and foot targets):
// analytic IK for arms and legs, then the primitives and the skeleton. Stateless; the motion
// (gait, scripts) lives in PersonActor.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bala/person/body_model.h"

namespace bala {
namespace person {

struct BodyCommand {
  bool visible = true;
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();  // world position of the pelvis centre (between the hip joints)
  double yaw = 0.0;       // heading of the pelvis about world z (rad)
  double lean = 0.0;      // torso pitch forward about the hip axis (rad)
  double twist = 0.0;     // torso yaw relative to the pelvis (rad)
  bool has_look = false;  // head turns towards look_at (within neck limits), else looks ahead
  Eigen::Vector3d look_at = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> palm;             // world palm-centre targets, index Hand
  std::array<double, 2> swivel = {0.0, 0.0};       // elbow swivel added to the natural rule (rad)
  std::array<Eigen::Matrix3d, 2> grip_rotation;    // world orientation of the grip frames
  std::array<Eigen::Vector3d, 2> ankle;            // world ankle targets, index Hand (= side)
  std::array<double, 2> foot_yaw = {0.0, 0.0};     // world heading of each foot (rad)
  BodyCommand();
};

class PersonModel {
 public:
  explicit PersonModel(const BodyParams& params = BodyParams());

  const BodyParams& params() const { return params_; }
  const BodyDimensions& dims() const { return dims_; }

  // Torso rotation (world) of a command: yaw + twist, then lean.
  Eigen::Matrix3d torsoRotation(const BodyCommand& c) const;
  // World position of a shoulder joint, a hip joint, and the neck base under a command.
  Eigen::Vector3d shoulder(const BodyCommand& c, Hand hand) const;
  Eigen::Vector3d hip(const BodyCommand& c, Hand side) const;
  Eigen::Vector3d neckBase(const BodyCommand& c) const;

  // The full pose: IK, primitives (an empty list when !c.visible), skeleton, grips, reports.
  PosedBody pose(const BodyCommand& c) const;

 private:
  BodyParams params_;
  BodyDimensions dims_;
};

// A frame whose z axis points along `z_dir` and whose x axis is as close as possible to `x_hint`.
Eigen::Matrix3d frameAlongZ(const Eigen::Vector3d& z_dir, const Eigen::Vector3d& x_hint);

}  // namespace person
}  // namespace bala
