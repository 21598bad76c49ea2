#include "bala/standin/person_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bala/person/frames.h"

namespace bala {
namespace standin {

using person::BodyPart;
using person::Hand;

namespace {

constexpr double kPi = 3.14159265358979323846;

using person::endsWith;
using person::headingOf;

Eigen::Isometry3d frame(double x, double y, double z, double yaw) { return person::yawFrame(x, y, z, yaw); }

// Where the palm centre goes to hold each catalog object (object frame: base centre, z up),
// as in the person's reference room (doc/standin.md, "Anchors").
Eigen::Vector3d graspPointOf(const std::string& kind) {
  static const std::map<std::string, Eigen::Vector3d> points = {
      {"cloth", {0, 0, 0.035}},  {"knife", {-0.06, 0, 0.03}}, {"bread", {0, 0, 0.10}},
      {"cup", {0, 0, 0.05}},     {"bottle", {0, 0, 0.12}},    {"phone", {0, 0, 0.03}},
      {"apple", {0, 0, 0.045}},  {"book", {0, 0, 0.04}},      {"ball", {0, 0, 0.11}},
      {"keyboard", {0, 0, 0.02}}, {"broom", {0, 0, 1.0}},     {"watering_can", {-0.02, 0, 0.25}},
      {"plant", {0, 0, 0.45}},   {"lamp", {0, 0, 0.4}},
  };
  const auto it = points.find(kind);
  return it == points.end() ? Eigen::Vector3d::Zero() : it->second;
}

bool isHandPart(BodyPart p) { return p == BodyPart::HandLeft || p == BodyPart::HandRight; }
// Arms reach in among the small objects on the table: they pass through them (what a hand
// takes is held by the grasp constraint), so that reaching for the cup does not shove the phone.
bool isArmPart(BodyPart p) {
  return p == BodyPart::UpperArmLeft || p == BodyPart::ForearmLeft || p == BodyPart::UpperArmRight ||
         p == BodyPart::ForearmRight;
}
// Parts that rest on the seat or hang in front of it when seated: they pass through the chair.
bool sitsOnChair(BodyPart p) {
  return p == BodyPart::Pelvis || p == BodyPart::ThighLeft || p == BodyPart::ThighRight || p == BodyPart::ShinLeft ||
         p == BodyPart::ShinRight;
}

Eigen::Vector3f toColour(const person::Colour& c) {
  return Eigen::Vector3f(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b));
}

}  // namespace

PersonWorld::PersonWorld(World& world) : world_(world), variation_(world) {
  for (const ObjectPlacement& o : world_.settings().objects) {
    const std::uint16_t id = world_.findBody(o.name);
    if (!id) continue;
    objects_[o.name] = id;
    homes_[id] = world_.bodyPose(id);
    grasp_points_[id] = graspPointOf(o.kind);
    if (o.kind == "lamp" && !lamp_) {
      lamp_ = id;
      lamp_lit_ = o.lit;
    }
  }
  if (world_.chairId()) homes_[world_.chairId()] = world_.bodyPose(world_.chairId());

  const RoomSettings& room = world_.settings().room;
  const DoorSettings& d = room.door;
  door_closed_ = world_.bodyPose(world_.doorId());
  door_hinge_ = Eigen::Vector3d(room.x_max, d.center_y - (d.width - 0.01) / 2, 0.0);
  // The lever on the room side (door body frame: x out of the room, y along the wall; see
  // World::buildRoom), a little towards its tip where a hand holds it.
  const double panel_h = d.height - 0.01;
  door_handle_local_ = Eigen::Vector3d(-(d.thickness / 2 + 0.045), (d.width - 0.01) / 2 - 0.07 - 0.03, 1.0 - panel_h / 2);

  const CabinetSettings& c = world_.settings().cabinet;
  drawer_closed_ = world_.bodyPose(world_.drawerId());
  const double th = 0.02, dd = c.size.x() - th - 0.03;
  drawer_handle_local_ = Eigen::Vector3d(dd / 2 + th / 2 + 0.03, 0.0, 0.02);
}

void PersonWorld::beginClip(const person::ClipVariation& variation) {
  variation_.apply(variation);
  for (const auto& placed : variation_.placements())
    if (homes_.count(placed.first)) homes_[placed.first] = placed.second;
  ++varied_clips_;
}

Eigen::Isometry3d PersonWorld::yawOnly(const Eigen::Isometry3d& pose) const {
  return frame(pose.translation().x(), pose.translation().y(), pose.translation().z(), headingOf(pose));
}

Eigen::Isometry3d PersonWorld::graspOffset(std::uint16_t body) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const auto it = grasp_points_.find(body);
  if (it != grasp_points_.end()) t.translation() = it->second;
  return t;
}

std::optional<Eigen::Isometry3d> PersonWorld::anchor(const std::string& name) const {
  const WorldSettings& s = world_.settings();
  if (name == "table_top" || name == "table_edge") {
    // x from the work side (the table's +x edge, facing the robot) into the table.
    const Eigen::Isometry3d top = frame(s.table.center.x(), s.table.center.y(), s.table.height, s.table.yaw + kPi);
    return name == "table_top" ? top : top * frame(-s.table.size.x() / 2, 0, 0, 0);
  }
  if (name == "door_hinge") return frame(door_hinge_.x(), door_hinge_.y(), 0.0, kPi / 2);
  if (name == "door_handle") {
    const Eigen::Vector3d p = world_.bodyPose(world_.doorId()) * door_handle_local_;
    return frame(p.x(), p.y(), p.z(), kPi / 2 + world_.doorAngle());
  }
  if (name == "drawer_handle") {
    const Eigen::Isometry3d drawer = world_.bodyPose(world_.drawerId());
    const Eigen::Vector3d p = drawer * drawer_handle_local_;
    return frame(p.x(), p.y(), p.z(), headingOf(drawer));
  }
  if (name == "chair_seat" || name == "chair_back") {
    const Eigen::Isometry3d chair = yawOnly(world_.bodyPose(world_.chairId()));
    return name == "chair_seat" ? chair * frame(0, 0, 0.47, 0) : chair * frame(-0.205, 0, 0.95, 0);
  }
  if (name == "lamp_switch" || name == "lamp") {
    if (!lamp_) return std::nullopt;
    // The switch on the lamp's pole, on the side of the cabinet's front; x from the person
    // towards the lamp: facing the cabinet, turned a little towards the room's middle.
    const Eigen::Vector3d base = world_.bodyPose(lamp_).translation();
    const double front = s.cabinet.yaw;
    const double yaw = front + kPi + (base.x() > s.cabinet.position.x() ? 0.37 : -0.37);
    if (name == "lamp") return frame(base.x(), base.y(), base.z() + 0.4, yaw);
    return frame(base.x() + 0.03 * std::cos(front), base.y() + 0.03 * std::sin(front), base.z() + 0.2, yaw);
  }
  if (name == "room_center") {
    // Free floor between the table and the door, x towards the robot.
    return frame(s.table.center.x() + 1.1, 0.1, 0.0, kPi);
  }
  if (name == "room_exit") {
    // Beside the robot, out of its head camera's view.
    return frame(s.room.x_min + 1.5, s.room.y_max - 0.25, 0.0, kPi / 2);
  }
  const bool home = endsWith(name, "_home");
  const std::string object = home ? name.substr(0, name.size() - 5) : name;
  const auto it = objects_.find(object);
  if (it == objects_.end()) return std::nullopt;
  const Eigen::Isometry3d pose = home ? homes_.at(it->second) : world_.bodyPose(it->second);
  return yawOnly(pose) * graspOffset(it->second);
}

person::FloorMap PersonWorld::floorMap() const {
  const WorldSettings& s = world_.settings();
  person::FloorMap map;
  map.x_min = s.room.x_min + 0.05;
  map.x_max = s.room.x_max - 0.05;
  map.y_min = s.room.y_min + 0.05;
  map.y_max = s.room.y_max - 0.05;
  map.obstacles.push_back({"table", s.table.center, 0.5 * s.table.size, s.table.yaw});
  map.obstacles.push_back({"robot", Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.45, 0.45), 0.0});
  map.obstacles.push_back(
      {"cabinet", s.cabinet.position, Eigen::Vector2d(0.5 * s.cabinet.size.x(), 0.5 * s.cabinet.size.y()), s.cabinet.yaw});
  const Eigen::Isometry3d chair = world_.bodyPose(world_.chairId());
  map.obstacles.push_back({"chair", chair.translation().head<2>(), Eigen::Vector2d(0.23, 0.23), headingOf(chair)});
  for (const char* name : {"plant", "broom"}) {
    const auto it = objects_.find(name);
    if (it == objects_.end()) continue;
    map.obstacles.push_back({name, world_.bodyPose(it->second).translation().head<2>(), Eigen::Vector2d(0.14, 0.14), 0.0});
  }
  const double angle = world_.doorAngle();
  if (angle > 0.05) {  // an open door leaf stands in the room
    const double w = s.room.door.width;
    const Eigen::Isometry3d leaf = frame(door_hinge_.x(), door_hinge_.y(), 0, kPi / 2 + angle);
    map.obstacles.push_back({"door", (leaf * Eigen::Vector3d(0.5 * w, 0.02, 0.0)).head<2>(),
                             Eigen::Vector2d(0.5 * w, 0.025), headingOf(leaf)});
  }
  return map;
}

std::optional<PersonWorld::Target> PersonWorld::targetOf(const std::string& anchor) const {
  if (anchor == "door_handle") return Target{world_.doorId(), Kind::Door};
  if (anchor == "drawer_handle") return Target{world_.drawerId(), Kind::Drawer};
  if (anchor == "chair_back" || anchor == "chair_seat") return Target{world_.chairId(), Kind::Chair};
  const auto it = objects_.find(anchor);
  if (it == objects_.end() || world_.body(it->second).kind != BodyKind::kDynamic) return std::nullopt;
  return Target{it->second, Kind::Free};
}

bool PersonWorld::grasp(Hand hand, const std::string& object, const Eigen::Isometry3d& grip) {
  const auto target = targetOf(object);
  if (!target || !target->body) return false;
  const Grip& other = grips_[1 - person::index(hand)];
  if (!other.anchor.empty() && other.body == target->body && target->kind != Kind::Chair) return false;
  const auto a = anchor(object);
  if (!a || (a->translation() - grip.translation()).norm() > grasp_tolerance) return false;
  dropGrip(person::index(hand));
  Grip& g = grips_[person::index(hand)];
  g.anchor = object;
  g.body = target->body;
  g.kind = target->kind;
  g.pending = true;
  g.attach = false;
  return true;
}

void PersonWorld::dropGrip(int hand) {
  Grip& g = grips_[hand];
  if (g.handle) world_.release(g.handle);
  g = Grip();
}

void PersonWorld::release(Hand hand, const std::string& object) {
  Grip& g = grips_[person::index(hand)];
  if (g.anchor.empty() || g.anchor != object) return;
  dropGrip(person::index(hand));  // a free object then flies on with the velocity Bullet gave it
}

void PersonWorld::press(Hand, const std::string& object, const Eigen::Isometry3d& grip) {
  if (object != "lamp_switch" || !lamp_) return;
  const auto a = anchor(object);
  if (!a || (a->translation() - grip.translation()).norm() > grasp_tolerance) return;
  lamp_lit_ = !lamp_lit_;
  world_.setLampLit(lamp_, lamp_lit_);
}

void PersonWorld::resetObject(const std::string& object) {
  const auto target = targetOf(object);
  if (!target) return;
  for (int h = 0; h < 2; ++h)
    if (grips_[h].body == target->body) dropGrip(h);
  if (target->kind == Kind::Door) return setArticulation("door", 0.0);
  if (target->kind == Kind::Drawer) return setArticulation("drawer", 0.0);
  const auto home = homes_.find(target->body);
  if (home != homes_.end()) world_.setBodyPose(target->body, home->second);
}

void PersonWorld::resetRoom() {
  // Objects kicked by the walking person, or dropped near their home by the walk over, go
  // home; a resting one is not touched (not woken). Held ones stay in the hand.
  for (const auto& object : objects_) {
    const std::uint16_t id = object.second;
    const bool in_hand = world_.isHeld(id) || grips_[0].body == id || grips_[1].body == id;
    const Eigen::Isometry3d& home = homes_.at(id);
    if (!in_hand && world_.bodyPose(id).matrix() != home.matrix()) world_.setBodyPose(id, home);
  }
}

void PersonWorld::setArticulation(const std::string& object, double position) {
  if (object == "lamp_switch") {
    lamp_lit_ = position > 0.5;
    if (lamp_) world_.setLampLit(lamp_, lamp_lit_);
    return;
  }
  if (object == "door") {
    for (int h = 0; h < 2; ++h)
      if (grips_[h].kind == Kind::Door && !grips_[h].anchor.empty()) dropGrip(h);
    const double angle = std::clamp(position, 0.0, world_.settings().room.door.max_angle);
    // Turn the closed leaf about the hinge axis (setup only: a teleport with zero velocity).
    const Eigen::Isometry3d turn = Eigen::Translation3d(door_hinge_) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                                   Eigen::Translation3d(-door_hinge_);
    world_.setBodyPose(world_.doorId(), turn * door_closed_);
    return;
  }
  if (object == "drawer") {
    for (int h = 0; h < 2; ++h)
      if (grips_[h].kind == Kind::Drawer && !grips_[h].anchor.empty()) dropGrip(h);
    const double opening = std::clamp(position, 0.0, world_.settings().cabinet.drawer_travel);
    Eigen::Isometry3d pose = drawer_closed_;
    pose.translation() += drawer_closed_.linear().col(0) * opening;
    world_.setBodyPose(world_.drawerId(), pose);
  }
}

bool PersonWorld::attach(Hand hand, const std::string& object, const Eigen::Isometry3d&) {
  const auto target = targetOf(object);
  if (!target || target->kind != Kind::Free) return false;
  for (int h = 0; h < 2; ++h)
    if (grips_[h].body == target->body) dropGrip(h);
  dropGrip(person::index(hand));
  Grip& g = grips_[person::index(hand)];
  g.anchor = object;
  g.body = target->body;
  g.kind = Kind::Free;
  g.pending = true;
  g.attach = true;
  return true;
}

void PersonWorld::buildPerson(const person::PosedBody& body) {
  // Capsule lengths follow the joints (they stretch a little with the posture); a body's
  // shape is fixed, so only another person (other parts or radii) gets new bodies. The
  // centres follow the pose, so a few millimetres of stretch do not show.
  bool same = person_shapes_.size() == body.primitives.size();
  for (size_t i = 0; same && i < body.primitives.size(); ++i)
    same = person_shapes_[i].first == body.primitives[i].radius &&
           std::abs(person_shapes_[i].second - body.primitives[i].length) < 0.03;
  if (same) return;
  // Another person: park the old bodies out of sight (World cannot remove bodies).
  for (std::uint16_t id : person_bodies_) world_.setBodyPose(id, frame(0, 0, -20.0 - person_generation_, 0));
  for (int h = 0; h < 2; ++h)
    if (grips_[h].handle) {
      world_.release(grips_[h].handle);
      grips_[h].handle = 0;
      grips_[h].pending = true;
    }
  person_bodies_.clear();
  person_shapes_.clear();
  person_colours_.clear();
  hand_bodies_ = {0, 0};
  ++person_generation_;
  const std::string prefix = "person" + std::to_string(person_generation_) + "_";
  for (size_t index = 0; index < body.primitives.size(); ++index) {
    const person::Primitive& p = body.primitives[index];
    PartSpec part;
    if (p.shape == person::PrimitiveShape::Sphere) {
      part.shape = PartSpec::Shape::kSphere;
      part.size = Eigen::Vector3f(static_cast<float>(p.radius), 0, 0);
    } else {
      part.shape = PartSpec::Shape::kCapsule;
      part.size = Eigen::Vector3f(static_cast<float>(p.radius), 0, static_cast<float>(p.length));
    }
    part.surface.pattern = "solid";
    part.surface.colour = toColour(p.colour);
    part.main_colour = true;
    const std::uint16_t id = world_.addBody(prefix + std::to_string(index) + "_" + person::bodyPartName(p.part), "person", BodyKind::kKinematic, {part}, p.pose);
    person_bodies_.push_back(id);
    person_shapes_.emplace_back(p.radius, p.length);
    person_colours_.push_back(toColour(p.colour));
    // Hands reach into what they take (the grasp constraint holds it); legs and pelvis pass
    // through the chair they sit on; nothing of the person fights the door or the drawer
    // it moves through its grasp.
    if (isHandPart(p.part)) {
      world_.setCollisionEnabled(id, false);
      hand_bodies_[p.part == BodyPart::HandLeft ? 0 : 1] = id;
      continue;
    }
    world_.setCollisionIgnored(id, world_.doorId(), true);
    world_.setCollisionIgnored(id, world_.drawerId(), true);
    if (isArmPart(p.part))
      for (const auto& object : objects_) world_.setCollisionIgnored(id, object.second, true);
    if (sitsOnChair(p.part)) world_.setCollisionIgnored(id, world_.chairId(), true);
  }
}

void PersonWorld::applyGrips(const person::PosedBody& body) {
  for (int h = 0; h < 2; ++h) {
    Grip& g = grips_[h];
    if (g.anchor.empty() || !g.pending || !hand_bodies_[h]) continue;
    const Eigen::Isometry3d& grip = body.grips[h];
    if (g.kind == Kind::Free) {
      if (g.attach) world_.setBodyPose(g.body, grip * graspOffset(g.body).inverse());
      // The held object does not collide with the person holding it, nor with the other
      // small objects (the knife goes into the bread).
      for (std::uint16_t id : person_bodies_) world_.setCollisionIgnored(id, g.body, true);
      for (const auto& object : objects_)
        if (object.second != g.body) world_.setCollisionIgnored(object.second, g.body, true);
      g.handle = world_.grasp(hand_bodies_[h], g.body);
    } else {
      g.handle = world_.graspPoint(hand_bodies_[h], g.body, grip.translation());
    }
    g.pending = false;
    g.attach = false;
    if (!g.handle) g = Grip();  // held by something else already
  }
}

void PersonWorld::updatePerson(const person::PersonFrame& frame_in) {
  const person::PosedBody* body = frame_in.body;
  if (!body) return;
  if (!body->visible || body->primitives.empty()) {
    if (!person_parked_)
      for (std::uint16_t id : person_bodies_) world_.setBodyPose(id, frame(0, 0, -20.0, 0));
    person_parked_ = true;
    return;
  }
  person_parked_ = false;
  buildPerson(*body);
  for (size_t i = 0; i < body->primitives.size(); ++i) {
    const person::Primitive& p = body->primitives[i];
    world_.setBodyPose(person_bodies_[i], p.pose);
    const Eigen::Vector3f colour = toColour(p.colour);
    if (colour != person_colours_[i]) {
      world_.setBodyColour(person_bodies_[i], colour);
      person_colours_[i] = colour;
    }
  }
  applyGrips(*body);
}

std::map<std::string, double> PersonWorld::visibleLabels(const RenderTarget& target, double min_fraction) const {
  std::map<std::string, double> out;
  const double total = static_cast<double>(target.width) * target.height;
  if (total <= 0) return out;
  for (const VisibleObject& v : world_.visibleObjects(target)) out[v.label] += v.pixels / total;
  for (auto it = out.begin(); it != out.end();) it = it->second < min_fraction ? out.erase(it) : std::next(it);
  return out;
}

}  // namespace standin
}  // namespace bala
