#include "bala/person/kinematic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bala/person/frames.h"

namespace bala {
namespace person {

namespace {

Eigen::Isometry3d frame(double x, double y, double z, double yaw) { return yawFrame(x, y, z, yaw); }

}  // namespace

void KinematicWorld::addFree(const std::string& name, const Eigen::Isometry3d& home, double base_below) {
  Body b;
  b.kind = Kind::Free;
  b.home = b.pose = home;
  b.base_below = base_below;
  bodies_[name] = b;
  anchor_body_[name] = name;
}

void KinematicWorld::addHinge(const std::string& body, const std::string& handle_anchor, const Eigen::Isometry3d& joint,
                              const Eigen::Vector3d& handle, double min_angle, double max_angle, double leaf_width) {
  Body b;
  b.kind = Kind::Hinge;
  b.joint = joint;
  b.handle = handle;
  b.min = min_angle;
  b.max = max_angle;
  b.leaf_width = leaf_width;
  bodies_[body] = b;
  anchor_body_[handle_anchor] = body;
}

void KinematicWorld::addSlider(const std::string& body, const std::string& handle_anchor,
                               const Eigen::Isometry3d& joint, double max_opening) {
  Body b;
  b.kind = Kind::Slider;
  b.joint = joint;
  b.min = 0.0;
  b.max = max_opening;
  bodies_[body] = b;
  anchor_body_[handle_anchor] = body;
}

void KinematicWorld::addFloorSlider(const std::string& body, const Eigen::Isometry3d& home,
                                    const std::map<std::string, Eigen::Isometry3d>& anchors,
                                    const Eigen::Vector2d& half_extents) {
  Body b;
  b.kind = Kind::FloorSlide;
  b.home = b.pose = home;
  b.anchors = anchors;
  b.half_extents = half_extents;
  bodies_[body] = b;
  for (const auto& a : anchors) anchor_body_[a.first] = body;
}

void KinematicWorld::addSwitch(const std::string& anchor, const Eigen::Isometry3d& pose) {
  fixed_anchors_[anchor] = pose;
  switches_[anchor] = false;
}

void KinematicWorld::addFixedAnchor(const std::string& name, const Eigen::Isometry3d& pose) {
  fixed_anchors_[name] = pose;
}

void KinematicWorld::addSupport(const Eigen::Vector2d& centre, const Eigen::Vector2d& half_extents, double yaw,
                                double z) {
  supports_.push_back({centre, half_extents, yaw, z});
}

void KinematicWorld::addObstacle(const FloorObstacle& obstacle) { floor_.obstacles.push_back(obstacle); }

void KinematicWorld::setFloorBounds(double x_min, double x_max, double y_min, double y_max) {
  floor_.x_min = x_min;
  floor_.x_max = x_max;
  floor_.y_min = y_min;
  floor_.y_max = y_max;
}

Eigen::Isometry3d KinematicWorld::anchorOf(const std::string& body_name, const Body& b, const std::string& anchor) const {
  switch (b.kind) {
    case Kind::Free:
      return b.pose;
    case Kind::Hinge: {
      const Eigen::Isometry3d leaf = b.joint * frame(0, 0, 0, b.position);
      Eigen::Isometry3d a = leaf;
      a.translation() = leaf * b.handle;
      return a;
    }
    case Kind::Slider:
      return b.joint * frame(b.position, 0, 0, 0);
    case Kind::FloorSlide: {
      auto it = b.anchors.find(anchor);
      return it != b.anchors.end() ? b.pose * it->second : b.pose;
    }
  }
  (void)body_name;
  return b.pose;
}

const KinematicWorld::Body* KinematicWorld::bodyOfAnchor(const std::string& anchor, std::string* body_name) const {
  auto it = anchor_body_.find(anchor);
  if (it == anchor_body_.end()) return nullptr;
  *body_name = it->second;
  return &bodies_.at(it->second);
}

std::optional<Eigen::Isometry3d> KinematicWorld::anchor(const std::string& name) const {
  auto fixed = fixed_anchors_.find(name);
  if (fixed != fixed_anchors_.end()) return fixed->second;
  std::string body_name;
  if (const Body* b = bodyOfAnchor(name, &body_name)) return anchorOf(body_name, *b, name);
  if (endsWith(name, "_home")) {
    auto it = bodies_.find(name.substr(0, name.size() - 5));
    if (it != bodies_.end() && it->second.kind == Kind::Free) return it->second.home;
  }
  return std::nullopt;
}

FloorMap KinematicWorld::floorMap() const {
  FloorMap map = floor_;
  for (const auto& [name, b] : bodies_) {
    if (b.kind == Kind::FloorSlide) {
      FloorObstacle o;
      o.name = name;
      o.centre = b.pose.translation().head<2>();
      o.half_extents = b.half_extents;
      o.yaw = headingOf(b.pose);
      map.obstacles.push_back(o);
    } else if (b.kind == Kind::Hinge && b.position > 0.05) {
      // An open door leaf stands in the room.
      FloorObstacle o;
      o.name = name;
      const Eigen::Isometry3d leaf = b.joint * frame(0, 0, 0, b.position);
      o.centre = (leaf * Eigen::Vector3d(0.5 * b.leaf_width, 0.02, 0.0)).head<2>();
      o.half_extents = Eigen::Vector2d(0.5 * b.leaf_width, 0.025);
      o.yaw = headingOf(leaf);
      map.obstacles.push_back(o);
    }
  }
  return map;
}

bool KinematicWorld::grasp(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) {
  std::string body_name;
  const Body* b = bodyOfAnchor(object, &body_name);
  if (!b) return false;
  const Grip& other = grips_[1 - index(hand)];
  if (!other.anchor.empty() && other.body == body_name) return false;
  const Eigen::Isometry3d a = anchorOf(body_name, *b, object);
  if ((a.translation() - grip.translation()).norm() > grasp_tolerance) return false;
  Grip g;
  g.anchor = object;
  g.body = body_name;
  g.hand_at_grasp = grip.translation();
  g.position_at_grasp = b->position;
  g.body_at_grasp = b->pose;
  if (b->kind == Kind::Free) g.relative = grip.inverse() * b->pose;
  if (b->kind == Kind::Hinge) {
    const Eigen::Vector3d local = b->joint.inverse() * grip.translation();
    g.angle_offset = b->position - std::atan2(local.y(), local.x());
  }
  grips_[index(hand)] = g;
  bodies_[body_name].flying = false;
  return true;
}

void KinematicWorld::release(Hand hand, const std::string& object) {
  Grip& g = grips_[index(hand)];
  if (g.anchor.empty() || g.anchor != object) return;
  Body& b = bodies_[g.body];
  if (b.kind == Kind::Free) {
    b.flying = true;
    b.velocity = grip_velocity_[index(hand)];
  }
  g = Grip();
}

void KinematicWorld::press(Hand, const std::string& object, const Eigen::Isometry3d& grip) {
  auto it = switches_.find(object);
  if (it == switches_.end()) return;
  if ((fixed_anchors_[object].translation() - grip.translation()).norm() > grasp_tolerance) return;
  it->second = !it->second;
}

void KinematicWorld::resetObject(const std::string& object) {
  std::string name = object;
  if (!bodies_.count(name)) {
    auto it = anchor_body_.find(object);
    if (it == anchor_body_.end()) return;
    name = it->second;
  }
  for (Grip& g : grips_)
    if (g.body == name) g = Grip();
  Body& b = bodies_[name];
  b.pose = b.home;
  b.position = 0.0;
  b.velocity.setZero();
  b.flying = false;
}

void KinematicWorld::setArticulation(const std::string& object, double position) {
  auto sw = switches_.find(object);
  if (sw != switches_.end()) {
    sw->second = position > 0.5;
    return;
  }
  auto it = bodies_.find(object);
  if (it == bodies_.end()) return;
  Body& b = it->second;
  if (b.kind == Kind::Hinge || b.kind == Kind::Slider) b.position = std::clamp(position, b.min, b.max);
}

bool KinematicWorld::attach(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) {
  auto it = bodies_.find(object);
  if (it == bodies_.end() || it->second.kind != Kind::Free) return false;
  it->second.pose = grip;
  it->second.flying = false;
  Grip g;
  g.anchor = object;
  g.body = object;
  g.relative = Eigen::Isometry3d::Identity();
  grips_[index(hand)] = g;
  return true;
}

void KinematicWorld::moveHeld(Hand hand, const Eigen::Isometry3d& grip) {
  const Grip& g = grips_[index(hand)];
  if (g.anchor.empty()) return;
  Body& b = bodies_[g.body];
  switch (b.kind) {
    case Kind::Free:
      b.pose = grip * g.relative;
      break;
    case Kind::Hinge: {
      const Eigen::Vector3d local = b.joint.inverse() * grip.translation();
      double angle = std::atan2(local.y(), local.x()) + g.angle_offset;
      angle = std::atan2(std::sin(angle), std::cos(angle));
      b.position = std::clamp(angle, b.min, b.max);
      break;
    }
    case Kind::Slider: {
      const Eigen::Vector3d axis = b.joint.linear().col(0);
      b.position = std::clamp(g.position_at_grasp + (grip.translation() - g.hand_at_grasp).dot(axis), b.min, b.max);
      break;
    }
    case Kind::FloorSlide: {
      Eigen::Vector3d moved = grip.translation() - g.hand_at_grasp;
      moved.z() = 0.0;
      b.pose = g.body_at_grasp;
      b.pose.translation() += moved;
      break;
    }
  }
}

double KinematicWorld::supportBelow(const Eigen::Vector3d& point) const {
  double best = 0.0;
  for (const Support& s : supports_) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const Eigen::Vector2d rel = point.head<2>() - s.centre;
    const Eigen::Vector2d local(c * rel.x() + sn * rel.y(), -sn * rel.x() + c * rel.y());
    if (std::abs(local.x()) <= s.half_extents.x() && std::abs(local.y()) <= s.half_extents.y() &&
        s.z <= point.z() + 0.03 && s.z > best)
      best = s.z;
  }
  return best;
}

void KinematicWorld::updatePerson(const PersonFrame& frame) {
  const double dt = frame.dt;
  if (frame.body) {
    for (Hand h : kHands) {
      const Eigen::Isometry3d& grip = frame.body->grips[index(h)];
      if (have_grips_ && dt > 0.0)
        grip_velocity_[index(h)] = (grip.translation() - last_grip_[index(h)].translation()) / dt;
      last_grip_[index(h)] = grip;
      moveHeld(h, grip);
    }
    have_grips_ = true;
  }
  if (dt <= 0.0) return;
  for (auto& [name, b] : bodies_) {
    if (b.kind != Kind::Free || !b.flying) continue;
    b.velocity.z() -= 9.81 * dt;
    Eigen::Vector3d p = b.pose.translation() + b.velocity * dt;
    // Walls stop it.
    p.x() = std::clamp(p.x(), floor_.x_min + 0.05, floor_.x_max - 0.05);
    p.y() = std::clamp(p.y(), floor_.y_min + 0.05, floor_.y_max - 0.05);
    const double support = supportBelow(Eigen::Vector3d(p.x(), p.y(), b.pose.translation().z() - b.base_below));
    if (p.z() - b.base_below <= support) {
      p.z() = support + b.base_below;
      b.velocity.setZero();
      b.flying = false;
      b.pose.linear() = Eigen::AngleAxisd(headingOf(b.pose), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    b.pose.translation() = p;
  }
}

double KinematicWorld::articulation(const std::string& body) const {
  auto it = bodies_.find(body);
  if (it == bodies_.end()) return std::numeric_limits<double>::quiet_NaN();
  return it->second.position;
}

std::optional<Eigen::Isometry3d> KinematicWorld::bodyPose(const std::string& body) const {
  auto it = bodies_.find(body);
  if (it == bodies_.end()) return std::nullopt;
  if (it->second.kind == Kind::Hinge) return it->second.joint * frame(0, 0, 0, it->second.position);
  if (it->second.kind == Kind::Slider) return it->second.joint * frame(it->second.position, 0, 0, 0);
  return it->second.pose;
}

bool KinematicWorld::switchOn(const std::string& anchor) const {
  auto it = switches_.find(anchor);
  return it != switches_.end() && it->second;
}

std::string KinematicWorld::heldBy(Hand hand) const { return grips_[index(hand)].anchor; }

std::vector<std::string> KinematicWorld::bodies() const {
  std::vector<std::string> out;
  for (const auto& b : bodies_) out.push_back(b.first);
  return out;
}

KinematicWorld KinematicWorld::referenceRoom(const ClipVariation* variation) {
  KinematicWorld w;
  w.setFloorBounds(-3.0, 3.0, -3.0, 3.0);
  auto furniture = [&](const std::string& name) {
    return variation ? variation->furniture(name) : AppearanceSample();
  };
  auto object = [&](const std::string& name) { return variation ? variation->object(name) : AppearanceSample(); };

  // Table 0.7 x 1.2 m, top at 0.75 m; the person works at its +x edge, facing -x (the robot).
  const AppearanceSample table_v = furniture("table");
  const double table_yaw = M_PI + table_v.yaw_rad;
  const Eigen::Vector2d table_centre = Eigen::Vector2d(1.0, 0.0) + table_v.offset_m;
  const Eigen::Isometry3d table_top = frame(table_centre.x(), table_centre.y(), 0.75, table_yaw);
  const Eigen::Isometry3d table_edge = table_top * frame(-0.35, 0.0, 0.0, 0.0);
  w.addFixedAnchor("table_top", table_top);
  w.addFixedAnchor("table_edge", table_edge);
  w.addSupport(table_centre, Eigen::Vector2d(0.35, 0.6), table_yaw, 0.75);
  w.addObstacle({"table", table_centre, Eigen::Vector2d(0.35, 0.6), table_yaw});
  // Objects on the table, in the table_edge frame (x into the table, y to the worker's left):
  // grasp point (where the palm centre goes) and its height above the object's bottom.
  struct OnTable {
    const char* name;
    double x, y, z;
  };
  const OnTable on_table[] = {
      {"cloth", 0.18, -0.36, 0.035}, {"knife", 0.14, -0.18, 0.03}, {"bread", 0.33, -0.10, 0.10},
      {"cup", 0.20, 0.06, 0.05},     {"bottle", 0.32, 0.20, 0.12}, {"phone", 0.16, 0.26, 0.03},
      {"apple", 0.36, 0.36, 0.045},  {"book", 0.20, 0.48, 0.04},   {"ball", 0.26, -0.48, 0.07},
      {"keyboard", 0.52, -0.02, 0.02},
  };
  for (const OnTable& o : on_table) {
    const AppearanceSample v = object(o.name);
    Eigen::Isometry3d home = table_edge * frame(o.x, o.y, o.z, 0.0);
    home.translation().head<2>() += v.offset_m;
    home.linear() = Eigen::AngleAxisd(headingOf(home) + v.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    w.addFree(o.name, home, o.z);
  }

  // Door in the +x wall: hinge at (2.97, 0.9), closed leaf along +y, opening into the room.
  const Eigen::Isometry3d hinge = frame(2.97, 0.9, 0.0, M_PI / 2);
  w.addFixedAnchor("door_hinge", hinge);
  w.addHinge("door", "door_handle", hinge, Eigen::Vector3d(0.78, 0.06, 1.0), 0.0, 1.75, 0.85);

  // Cabinet against the -y wall, top at 0.8 m, with a drawer facing +y.
  w.addObstacle({"cabinet", Eigen::Vector2d(2.0, -2.78), Eigen::Vector2d(0.4, 0.22), 0.0});
  w.addSupport(Eigen::Vector2d(2.0, -2.78), Eigen::Vector2d(0.4, 0.22), 0.0, 0.8);
  w.addSlider("drawer", "drawer_handle", frame(2.0, -2.53, 0.62, M_PI / 2), 0.35);

  // Chair facing the robot (-x); seat at 0.46 m.
  const AppearanceSample chair_v = furniture("chair");
  const Eigen::Isometry3d chair = frame(2.05 + chair_v.offset_m.x(), -1.35 + chair_v.offset_m.y(), 0.0, M_PI + chair_v.yaw_rad);
  w.addFloorSlider("chair", chair,
                   {{"chair_seat", frame(0.0, 0.0, 0.46, 0.0)}, {"chair_back", frame(-0.21, 0.0, 0.88, 0.0)}},
                   Eigen::Vector2d(0.23, 0.23));

  // Potted plant on the floor (pot top 0.45 m) with a watering can beside it.
  const AppearanceSample plant_v = furniture("plant");
  const Eigen::Vector2d plant = Eigen::Vector2d(1.0, 1.3) + plant_v.offset_m;
  w.addFixedAnchor("plant", frame(plant.x(), plant.y(), 0.45, 0.0));
  w.addObstacle({"plant", plant, Eigen::Vector2d(0.2, 0.2), 0.0});
  {
    const AppearanceSample v = object("watering_can");
    w.addFree("watering_can", frame(1.5 + v.offset_m.x(), 1.3 + v.offset_m.y(), 0.36, M_PI + v.yaw_rad), 0.36);
  }

  // Floor lamp with its switch on the pole, 1.05 m up; frame x points from the person to the lamp.
  const AppearanceSample lamp_v = furniture("lamp");
  const Eigen::Vector2d lamp = Eigen::Vector2d(2.65, 2.55) + lamp_v.offset_m;
  w.addObstacle({"lamp", lamp, Eigen::Vector2d(0.18, 0.18), 0.0});
  w.addSwitch("lamp_switch", frame(lamp.x(), lamp.y() - 0.13, 1.05, M_PI / 2));
  w.addFixedAnchor("lamp", frame(lamp.x(), lamp.y(), 1.6, M_PI / 2));

  // Broom upright in a holder by the +x wall; grasp point 1.0 m up the handle.
  w.addObstacle({"broom_holder", Eigen::Vector2d(2.88, -1.95), Eigen::Vector2d(0.08, 0.08), 0.0});
  w.addFree("broom", frame(2.84, -1.95, 1.0, 0.0), 1.0);

  // Open floor in the middle of the stage (x towards the robot) and where people leave the view.
  w.addFixedAnchor("room_center", frame(2.2, 0.1, 0.0, M_PI));
  w.addFixedAnchor("room_exit", frame(1.8, 2.72, 0.0, M_PI / 2));
  return w;
}

}  // namespace person
}  // namespace bala
