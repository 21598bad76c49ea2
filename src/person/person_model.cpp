#include "bala/person/person_model.h"

#include <algorithm>
#include <cmath>

#include "bala/person/two_link_ik.h"

namespace bala {
namespace person {

namespace {

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

Eigen::Isometry3d makePose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = position;
  return pose;
}

Primitive sphere(BodyPart part, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, double radius,
                 const Colour& colour) {
  Primitive p;
  p.shape = PrimitiveShape::Sphere;
  p.part = part;
  p.radius = radius;
  p.pose = makePose(centre, rotation);
  p.colour = colour;
  return p;
}

// A capsule whose cap centres are a and b.
Primitive capsule(BodyPart part, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                  const Eigen::Vector3d& x_hint, const Colour& colour) {
  Primitive p;
  p.shape = PrimitiveShape::Capsule;
  p.part = part;
  p.radius = radius;
  p.length = (b - a).norm();
  p.pose = makePose(0.5 * (a + b), frameAlongZ(b - a, x_hint));
  p.colour = colour;
  return p;
}

double clampAngle(double a, double lo, double hi) { return std::clamp(a, lo, hi); }

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

Eigen::Matrix3d frameAlongZ(const Eigen::Vector3d& z_dir, const Eigen::Vector3d& x_hint) {
  Eigen::Vector3d z = z_dir.norm() > 1e-12 ? z_dir.normalized() : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d x = x_hint - z * x_hint.dot(z);
  if (x.norm() < 1e-9) {
    const Eigen::Vector3d alt = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    x = alt - z * alt.dot(z);
  }
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

BodyCommand::BodyCommand() {
  palm.fill(Eigen::Vector3d::Zero());
  grip_rotation.fill(Eigen::Matrix3d::Identity());
  ankle.fill(Eigen::Vector3d::Zero());
}

PersonModel::PersonModel(const BodyParams& params) : params_(params), dims_(BodyDimensions::from(params)) {}

Eigen::Matrix3d PersonModel::torsoRotation(const BodyCommand& c) const { return rotZ(c.yaw + c.twist) * rotY(c.lean); }

Eigen::Vector3d PersonModel::neckBase(const BodyCommand& c) const {
  return c.pelvis + torsoRotation(c) * Eigen::Vector3d(0.0, 0.0, dims_.torso);
}

Eigen::Vector3d PersonModel::shoulder(const BodyCommand& c, Hand hand) const {
  const double side = hand == Hand::Left ? 1.0 : -1.0;
  return neckBase(c) + torsoRotation(c) * Eigen::Vector3d(0.0, side * 0.5 * dims_.shoulder_width, 0.0);
}

Eigen::Vector3d PersonModel::hip(const BodyCommand& c, Hand side) const {
  const double s = side == Hand::Left ? 1.0 : -1.0;
  return c.pelvis + rotZ(c.yaw) * Eigen::Vector3d(0.0, s * 0.5 * dims_.hip_width, 0.0);
}

PosedBody PersonModel::pose(const BodyCommand& c) const {
  const BodyDimensions& d = dims_;
  const BodyParams& p = params_;
  PosedBody out;
  out.visible = c.visible;
  const Eigen::Matrix3d r_pelvis = rotZ(c.yaw);
  const Eigen::Matrix3d r_torso = torsoRotation(c);
  const Eigen::Vector3d forward = r_pelvis.col(0);
  const Eigen::Vector3d torso_forward = r_torso.col(0);
  out.base = makePose(Eigen::Vector3d(c.pelvis.x(), c.pelvis.y(), 0.0), r_pelvis);

  // Head: turn towards the look target within neck limits, relative to the torso heading.
  const Eigen::Vector3d neck_base = neckBase(c);
  const double heading = c.yaw + c.twist;
  double head_yaw = 0.0;
  double head_pitch = 0.1;  // looking ahead, slightly down
  if (c.has_look) {
    const Eigen::Vector3d eye = neck_base + Eigen::Vector3d(0.0, 0.0, d.neck + 0.9 * d.head_radius);
    const Eigen::Vector3d to = c.look_at - eye;
    const double horizontal = std::hypot(to.x(), to.y());
    if (horizontal > 1e-6 || std::abs(to.z()) > 1e-6) {
      head_yaw = wrapAngle(std::atan2(to.y(), to.x()) - heading);
      head_pitch = std::atan2(-to.z(), std::max(horizontal, 1e-6));
    }
  }
  head_yaw = clampAngle(head_yaw, -1.2, 1.2);
  head_pitch = clampAngle(clampAngle(head_pitch, c.lean - 0.8, c.lean + 0.7), -0.6, 1.0);
  const Eigen::Matrix3d r_head = rotZ(heading + head_yaw) * rotY(head_pitch);
  const Eigen::Vector3d neck_top =
      neck_base + r_torso * Eigen::Vector3d(0, 0, 0.5 * d.neck) + r_head * Eigen::Vector3d(0, 0, 0.5 * d.neck);
  const Eigen::Vector3d head_centre = neck_top + r_head * Eigen::Vector3d(0.1 * d.head_radius, 0.0, 0.7 * d.head_radius);

  // Arms.
  std::array<Eigen::Vector3d, 2> shoulders, elbows, wrists, palms, fingertips;
  for (Hand hand : kHands) {
    const int i = index(hand);
    shoulders[i] = shoulder(c, hand);
    const Eigen::Vector3d pole = elbowPole(r_torso, hand, shoulders[i], c.palm[i], c.swivel[i]);
    const TwoLinkSolution ik =
        solveTwoLink(shoulders[i], c.palm[i], d.armUpper(), d.armLower(), pole, -torso_forward);
    elbows[i] = ik.middle;
    palms[i] = ik.end;
    const Eigen::Vector3d along = (palms[i] - elbows[i]).normalized();
    wrists[i] = elbows[i] + along * d.forearm;
    fingertips[i] = wrists[i] + along * d.hand;
    out.arms[i].reachable = ik.reachable;
    out.arms[i].clamp_distance = ik.clamp_distance;
    out.grips[i] = makePose(palms[i], c.grip_rotation[i]);
  }

  // Legs.
  std::array<Eigen::Vector3d, 2> hips, knees, ankles;
  for (Hand side : kHands) {
    const int i = index(side);
    const double s = side == Hand::Left ? 1.0 : -1.0;
    hips[i] = hip(c, side);
    const Eigen::Vector3d pole = r_pelvis * Eigen::Vector3d(1.0, 0.12 * s, 0.0);
    const TwoLinkSolution ik = solveTwoLink(hips[i], c.ankle[i], d.thigh, d.shin, pole, forward);
    knees[i] = ik.middle;
    ankles[i] = ik.end;
    out.legs[i].reachable = ik.reachable;
    out.legs[i].clamp_distance = ik.clamp_distance;
  }

  // Skeleton (openni_tracker's joints).
  auto set = [&out](SkeletonJoint j, const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
    out.skeleton[static_cast<int>(j)] = makePose(position, rotation);
  };
  set(SkeletonJoint::Head, head_centre, r_head);
  set(SkeletonJoint::Neck, neck_base, r_torso);
  set(SkeletonJoint::Torso, c.pelvis + r_torso * Eigen::Vector3d(0, 0, 0.5 * d.torso), r_torso);
  const SkeletonJoint shoulder_joint[2] = {SkeletonJoint::LeftShoulder, SkeletonJoint::RightShoulder};
  const SkeletonJoint elbow_joint[2] = {SkeletonJoint::LeftElbow, SkeletonJoint::RightElbow};
  const SkeletonJoint hand_joint[2] = {SkeletonJoint::LeftHand, SkeletonJoint::RightHand};
  const SkeletonJoint hip_joint[2] = {SkeletonJoint::LeftHip, SkeletonJoint::RightHip};
  const SkeletonJoint knee_joint[2] = {SkeletonJoint::LeftKnee, SkeletonJoint::RightKnee};
  const SkeletonJoint foot_joint[2] = {SkeletonJoint::LeftFoot, SkeletonJoint::RightFoot};
  for (int i = 0; i < 2; ++i) {
    set(shoulder_joint[i], shoulders[i], frameAlongZ(elbows[i] - shoulders[i], torso_forward));
    set(elbow_joint[i], elbows[i], frameAlongZ(wrists[i] - elbows[i], torso_forward));
    set(hand_joint[i], palms[i], frameAlongZ(wrists[i] - elbows[i], torso_forward));
    set(hip_joint[i], hips[i], frameAlongZ(knees[i] - hips[i], forward));
    set(knee_joint[i], knees[i], frameAlongZ(ankles[i] - knees[i], forward));
    set(foot_joint[i], ankles[i], rotZ(c.foot_yaw[i]));
  }

  if (!c.visible) return out;

  // Primitives.
  const Colour& shirt = p.shirt;
  const Colour& skin = p.skin;
  const Colour forearm_colour = p.long_sleeves ? shirt : skin;
  auto& prims = out.primitives;
  prims.reserve(20);
  prims.push_back(capsule(BodyPart::Pelvis, hips[0], hips[1], d.r_pelvis, forward, p.trousers));
  prims.push_back(capsule(BodyPart::Torso, c.pelvis + r_torso * Eigen::Vector3d(0, 0, 0.25 * d.torso),
                          neck_base - r_torso * Eigen::Vector3d(0, 0, 0.55 * d.r_torso), d.r_torso, torso_forward,
                          shirt));
  prims.push_back(capsule(BodyPart::Shoulders, shoulders[0], shoulders[1], d.r_shoulders, torso_forward, shirt));
  prims.push_back(capsule(BodyPart::Neck, neck_base, neck_top, d.r_neck, torso_forward, skin));
  prims.push_back(sphere(BodyPart::Head, head_centre, r_head, d.head_radius, skin));
  prims.push_back(sphere(BodyPart::Hair, head_centre + r_head * Eigen::Vector3d(-0.2 * d.head_radius, 0, 0.12 * d.head_radius),
                         r_head, 1.03 * d.head_radius, p.hair));
  if (p.long_hair) {
    prims.push_back(capsule(BodyPart::Hair, head_centre + r_head * Eigen::Vector3d(-0.45 * d.head_radius, 0, 0),
                            neck_top + r_head * Eigen::Vector3d(-0.5 * d.head_radius, 0, -1.3 * d.head_radius),
                            0.62 * d.head_radius, r_head.col(0), p.hair));
  }
  const BodyPart upper_part[2] = {BodyPart::UpperArmLeft, BodyPart::UpperArmRight};
  const BodyPart forearm_part[2] = {BodyPart::ForearmLeft, BodyPart::ForearmRight};
  const BodyPart hand_part[2] = {BodyPart::HandLeft, BodyPart::HandRight};
  const BodyPart thigh_part[2] = {BodyPart::ThighLeft, BodyPart::ThighRight};
  const BodyPart shin_part[2] = {BodyPart::ShinLeft, BodyPart::ShinRight};
  const BodyPart foot_part[2] = {BodyPart::FootLeft, BodyPart::FootRight};
  for (int i = 0; i < 2; ++i) {
    prims.push_back(capsule(upper_part[i], shoulders[i], elbows[i], d.r_upper_arm, torso_forward, shirt));
    prims.push_back(capsule(forearm_part[i], elbows[i], wrists[i], d.r_forearm, torso_forward, forearm_colour));
    const Eigen::Vector3d along = (fingertips[i] - wrists[i]).normalized();
    const double hand_core = std::max(0.0, d.hand - 2.0 * d.r_hand);
    prims.push_back(capsule(hand_part[i], wrists[i] + along * d.r_hand, wrists[i] + along * (d.r_hand + hand_core),
                            d.r_hand, torso_forward, skin));
    prims.push_back(capsule(thigh_part[i], hips[i], knees[i], d.r_thigh, forward, p.trousers));
    prims.push_back(capsule(shin_part[i], knees[i], ankles[i], d.r_shin, forward, p.trousers));
    const Eigen::Vector3d foot_dir(std::cos(c.foot_yaw[i]), std::sin(c.foot_yaw[i]), 0.0);
    const Eigen::Vector3d sole_axis = ankles[i] + Eigen::Vector3d(0, 0, d.r_foot - d.ankle_height);
    const Eigen::Vector3d heel = sole_axis + foot_dir * (-0.22 * d.foot_length + d.r_foot);
    const Eigen::Vector3d toe = sole_axis + foot_dir * (0.78 * d.foot_length - d.r_foot);
    prims.push_back(capsule(foot_part[i], heel, toe, d.r_foot, Eigen::Vector3d::UnitZ(), p.shoes));
  }
  return out;
}

}  // namespace person
}  // namespace bala
