// The small objects the scenes need (phone, cup, bottle, apple, knife, bread, broom,
// book, ball, plant, watering can, lamp, keyboard, cloth), each as primitive parts with
// materials, a mass and contact properties. Frames: origin at the centre of the object's
// base, z up, so that placing an object at a height puts its base there. ROS-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/standin/world_settings.h"

namespace bala {
namespace standin {

struct PartSpec {
  enum class Shape { kBox, kCylinder, kSphere, kCapsule, kFrustum, kTorus };
  Shape shape = Shape::kBox;
  // box: extents; cylinder/capsule: (radius, -, length); sphere: radius, with scale in
  // ellipsoid; frustum: (bottom radius, top radius, length); torus: (R, r, sweep rad).
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  Eigen::Vector3f ellipsoid = Eigen::Vector3f::Ones();
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();  // object frame <- part
  SurfaceSettings surface;
  bool main_colour = false;  // takes a placement's colour override
  bool collide = true;       // part of the collision shape
  bool visible = true;       // drawn (false: a collision-only helper shape)
  bool glows_when_lit = false;  // lamps: shade and bulb glow while the lamp is lit
  float max_cell = 0.0f;        // boxes: split faces into cells of at most this size (m); 0 = none
  std::uint8_t layer = 0;       // render layer (1: large enclosing surfaces)
  bool emissive = false;     // glows (unlit)
  bool double_sided = false;
  bool uv_unit = false;      // texture spans each face once (keyboard, book cover)
};

struct ObjectKind {
  std::string kind;
  double mass = 0.2;             // kg
  double friction = 0.6;
  double rolling_friction = 0.0;
  double restitution = 0.1;
  std::vector<PartSpec> parts;
  Eigen::Vector3f bulb{0, 0, 0};  // lamps: where the light sits, object frame
  bool is_lamp = false;
};

// The catalog kind names, sorted.
std::vector<std::string> objectKindNames();
// Looks up a kind; returns false for an unknown name.
bool objectKind(const std::string& kind, ObjectKind* out);

}  // namespace standin
}  // namespace bala
