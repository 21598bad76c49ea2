#include "bala/standin/object_catalog.h"

#include <algorithm>
#include <functional>
#include <map>

namespace bala {
namespace standin {

namespace {
using Shape = PartSpec::Shape;
using V3 = Eigen::Vector3f;
constexpr float kPi = 3.14159265f;

SurfaceSettings surface(const V3& colour, const std::string& pattern = "solid", float repeat = 0.2f,
                        const V3& colour2 = V3(0.3f, 0.3f, 0.3f)) {
  SurfaceSettings s;
  s.pattern = pattern;
  s.colour = colour;
  s.colour2 = colour2;
  s.repeat = repeat;
  return s;
}

Eigen::Isometry3f at(float x, float y, float z, float roll = 0.0f, float pitch = 0.0f, float yaw = 0.0f) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translation() = V3(x, y, z);
  t.linear() = (Eigen::AngleAxisf(yaw, V3::UnitZ()) * Eigen::AngleAxisf(pitch, V3::UnitY()) *
                Eigen::AngleAxisf(roll, V3::UnitX()))
                   .toRotationMatrix();
  return t;
}

PartSpec part(Shape shape, const V3& size, const Eigen::Isometry3f& pose, const SurfaceSettings& look,
              bool main = false, bool collide = true) {
  PartSpec p;
  p.shape = shape;
  p.size = size;
  p.pose = pose;
  p.surface = look;
  p.main_colour = main;
  p.collide = collide;
  return p;
}

ObjectKind phone() {
  ObjectKind k;
  k.mass = 0.17;
  k.friction = 0.5;
  k.parts.push_back(part(Shape::kBox, V3(0.072f, 0.146f, 0.008f), at(0, 0, 0.004f), surface(V3(0.08f, 0.08f, 0.09f)), true));
  PartSpec screen = part(Shape::kBox, V3(0.064f, 0.132f, 0.001f), at(0, 0.002f, 0.0085f),
                         surface(V3(0.12f, 0.2f, 0.32f), "painting", 1.0f, V3(0.05f, 0.08f, 0.15f)), false, false);
  screen.uv_unit = true;
  k.parts.push_back(screen);
  return k;
}

ObjectKind cup() {
  ObjectKind k;
  k.mass = 0.3;
  k.parts.push_back(part(Shape::kCylinder, V3(0.04f, 0, 0.095f), at(0, 0, 0.0475f), surface(V3(0.9f, 0.88f, 0.82f)), true));
  k.parts.push_back(part(Shape::kCylinder, V3(0.035f, 0, 0.002f), at(0, 0, 0.0955f), surface(V3(0.25f, 0.14f, 0.07f)), false, false));
  PartSpec handle = part(Shape::kTorus, V3(0.026f, 0.007f, kPi), at(0.04f, 0, 0.05f, kPi / 2, 0, -kPi / 2),
                         surface(V3(0.9f, 0.88f, 0.82f)), true, false);
  k.parts.push_back(handle);
  return k;
}

ObjectKind bottle() {
  ObjectKind k;
  k.mass = 0.6;
  const SurfaceSettings glass = surface(V3(0.2f, 0.5f, 0.3f));
  k.parts.push_back(part(Shape::kCylinder, V3(0.035f, 0, 0.19f), at(0, 0, 0.095f), glass, true));
  k.parts.push_back(part(Shape::kFrustum, V3(0.035f, 0.013f, 0.05f), at(0, 0, 0.215f), glass, true, false));
  k.parts.push_back(part(Shape::kCylinder, V3(0.013f, 0, 0.04f), at(0, 0, 0.26f), glass, true));
  k.parts.push_back(part(Shape::kCylinder, V3(0.0145f, 0, 0.016f), at(0, 0, 0.287f), surface(V3(0.9f, 0.9f, 0.9f)), false, false));
  k.parts.push_back(part(Shape::kCylinder, V3(0.0355f, 0, 0.07f), at(0, 0, 0.1f),
                         surface(V3(0.92f, 0.9f, 0.8f), "stripes", 0.1f, V3(0.8f, 0.2f, 0.15f)), false, false));
  return k;
}

ObjectKind apple() {
  ObjectKind k;
  k.mass = 0.18;
  k.rolling_friction = 0.02;
  PartSpec body = part(Shape::kSphere, V3(0.04f, 0, 0), at(0, 0, 0.036f), surface(V3(0.75f, 0.1f, 0.08f), "plaster", 0.1f), true);
  body.ellipsoid = V3(1.0f, 1.0f, 0.9f);
  k.parts.push_back(body);
  k.parts.push_back(part(Shape::kCylinder, V3(0.003f, 0, 0.016f), at(0, 0, 0.076f), surface(V3(0.3f, 0.2f, 0.1f)), false, false));
  return k;
}

PartSpec collisionOnly(Shape shape, const V3& size, const Eigen::Isometry3f& pose) {
  PartSpec p = part(shape, size, pose, surface(V3(1, 1, 1)));
  p.visible = false;
  return p;
}

ObjectKind knife() {
  ObjectKind k;
  k.mass = 0.08;
  k.parts.push_back(part(Shape::kBox, V3(0.13f, 0.022f, 0.002f), at(0.055f, 0, 0.006f), surface(V3(0.78f, 0.8f, 0.82f), "metal", 0.2f), false, false));
  k.parts.push_back(part(Shape::kBox, V3(0.1f, 0.022f, 0.014f), at(-0.06f, 0, 0.007f), surface(V3(0.12f, 0.08f, 0.06f)), true));
  k.parts.push_back(collisionOnly(Shape::kBox, V3(0.13f, 0.022f, 0.006f), at(0.055f, 0, 0.003f)));
  return k;
}

ObjectKind bread() {
  ObjectKind k;
  k.mass = 0.4;
  PartSpec loaf = part(Shape::kSphere, V3(0.06f, 0, 0), at(0, 0, 0.045f), surface(V3(0.74f, 0.5f, 0.24f), "plaster", 0.15f), true, false);
  loaf.ellipsoid = V3(2.0f, 1.0f, 0.75f);
  k.parts.push_back(loaf);
  k.parts.push_back(collisionOnly(Shape::kBox, V3(0.2f, 0.1f, 0.08f), at(0, 0, 0.04f)));
  return k;
}

ObjectKind broom() {
  ObjectKind k;
  k.mass = 0.6;
  k.friction = 0.9;
  k.parts.push_back(part(Shape::kBox, V3(0.06f, 0.3f, 0.08f), at(0, 0, 0.04f), surface(V3(0.85f, 0.72f, 0.4f), "fabric", 0.1f)));
  k.parts.push_back(part(Shape::kBox, V3(0.07f, 0.31f, 0.04f), at(0, 0, 0.1f), surface(V3(0.15f, 0.35f, 0.75f)), true));
  k.parts.push_back(part(Shape::kCylinder, V3(0.012f, 0, 1.2f), at(0, 0, 0.72f), surface(V3(0.62f, 0.45f, 0.28f), "wood_grain", 0.3f)));
  return k;
}

ObjectKind book() {
  ObjectKind k;
  k.mass = 0.5;
  PartSpec cover = part(Shape::kBox, V3(0.16f, 0.235f, 0.032f), at(0, 0, 0.016f),
                        surface(V3(0.15f, 0.3f, 0.55f), "book_cover", 1.0f, V3(0.9f, 0.8f, 0.3f)), true);
  cover.uv_unit = true;
  k.parts.push_back(cover);
  k.parts.push_back(part(Shape::kBox, V3(0.152f, 0.228f, 0.026f), at(0.006f, 0, 0.016f), surface(V3(0.95f, 0.93f, 0.86f)), false, false));
  return k;
}

ObjectKind ball() {
  ObjectKind k;
  k.mass = 0.4;
  k.restitution = 0.6;
  k.rolling_friction = 0.005;
  k.parts.push_back(part(Shape::kSphere, V3(0.11f, 0, 0), at(0, 0, 0.11f),
                         surface(V3(0.85f, 0.15f, 0.12f), "checker", 0.35f, V3(0.95f, 0.95f, 0.92f)), true));
  return k;
}

ObjectKind plant() {
  ObjectKind k;
  k.mass = 3.0;
  k.parts.push_back(part(Shape::kFrustum, V3(0.09f, 0.12f, 0.22f), at(0, 0, 0.11f), surface(V3(0.7f, 0.36f, 0.2f), "plaster", 0.3f), true));
  k.parts.push_back(part(Shape::kCylinder, V3(0.11f, 0, 0.01f), at(0, 0, 0.205f), surface(V3(0.2f, 0.13f, 0.08f)), false, false));
  k.parts.push_back(part(Shape::kCylinder, V3(0.012f, 0, 0.2f), at(0, 0, 0.3f), surface(V3(0.3f, 0.45f, 0.15f)), false, false));
  const SurfaceSettings leaves = surface(V3(0.18f, 0.42f, 0.12f), "foliage", 0.25f, V3(0.35f, 0.6f, 0.2f));
  k.parts.push_back(part(Shape::kSphere, V3(0.16f, 0, 0), at(0, 0, 0.42f), leaves, false, true));
  k.parts.push_back(part(Shape::kSphere, V3(0.11f, 0, 0), at(0.08f, 0.06f, 0.55f), leaves, false, false));
  k.parts.push_back(part(Shape::kSphere, V3(0.1f, 0, 0), at(-0.07f, -0.05f, 0.52f), leaves, false, false));
  return k;
}

ObjectKind wateringCan() {
  ObjectKind k;
  k.mass = 0.8;
  const SurfaceSettings metal = surface(V3(0.2f, 0.55f, 0.35f), "metal", 0.3f);
  k.parts.push_back(part(Shape::kCylinder, V3(0.08f, 0, 0.18f), at(0, 0, 0.09f), metal, true));
  k.parts.push_back(part(Shape::kCylinder, V3(0.011f, 0, 0.26f), at(0.14f, 0, 0.15f, 0, 0.8f, 0), metal, true, false));
  k.parts.push_back(part(Shape::kFrustum, V3(0.012f, 0.028f, 0.04f), at(0.235f, 0, 0.245f, 0, 0.8f, 0), metal, true, false));
  k.parts.push_back(part(Shape::kTorus, V3(0.07f, 0.009f, kPi), at(-0.02f, 0, 0.18f, kPi / 2, 0, 0), metal, true, false));
  return k;
}

ObjectKind lamp() {
  ObjectKind k;
  k.mass = 1.5;
  k.is_lamp = true;
  k.bulb = V3(0, 0, 0.38f);
  const SurfaceSettings metal = surface(V3(0.2f, 0.2f, 0.22f), "metal", 0.2f);
  k.parts.push_back(part(Shape::kCylinder, V3(0.08f, 0, 0.025f), at(0, 0, 0.0125f), metal));
  k.parts.push_back(part(Shape::kCylinder, V3(0.01f, 0, 0.36f), at(0, 0, 0.2f), metal, false, false));
  PartSpec shade = part(Shape::kFrustum, V3(0.14f, 0.08f, 0.17f), at(0, 0, 0.4f), surface(V3(0.92f, 0.85f, 0.68f), "fabric", 0.15f), true, false);
  shade.double_sided = true;
  shade.glows_when_lit = true;
  k.parts.push_back(shade);
  PartSpec bulb = part(Shape::kSphere, V3(0.03f, 0, 0), at(0, 0, 0.37f), surface(V3(0.95f, 0.93f, 0.85f)), false, false);
  bulb.glows_when_lit = true;
  k.parts.push_back(bulb);
  return k;
}

ObjectKind keyboard() {
  ObjectKind k;
  k.mass = 0.7;
  k.parts.push_back(part(Shape::kBox, V3(0.44f, 0.14f, 0.018f), at(0, 0, 0.009f), surface(V3(0.15f, 0.15f, 0.16f)), true));
  PartSpec keys = part(Shape::kBox, V3(0.42f, 0.125f, 0.004f), at(0, 0, 0.019f),
                       surface(V3(0.12f, 0.12f, 0.13f), "keyboard", 1.0f, V3(0.8f, 0.8f, 0.78f)), false, false);
  keys.uv_unit = true;
  k.parts.push_back(keys);
  return k;
}

ObjectKind cloth() {
  ObjectKind k;
  k.mass = 0.05;
  k.friction = 0.7;
  k.parts.push_back(part(Shape::kBox, V3(0.3f, 0.3f, 0.006f), at(0, 0, 0.003f),
                         surface(V3(0.25f, 0.45f, 0.8f), "stripes", 0.3f, V3(0.92f, 0.92f, 0.9f)), true));
  return k;
}

const std::map<std::string, std::function<ObjectKind()>>& catalog() {
  static const std::map<std::string, std::function<ObjectKind()>> kinds = {
      {"apple", apple}, {"ball", ball},   {"book", book},         {"bottle", bottle},     {"bread", bread},
      {"broom", broom}, {"cloth", cloth}, {"cup", cup},           {"keyboard", keyboard}, {"knife", knife},
      {"lamp", lamp},   {"phone", phone}, {"plant", plant},       {"watering_can", wateringCan},
  };
  return kinds;
}
}  // namespace

std::vector<std::string> objectKindNames() {
  std::vector<std::string> names;
  for (const auto& entry : catalog()) names.push_back(entry.first);
  return names;
}

bool objectKind(const std::string& kind, ObjectKind* out) {
  const auto it = catalog().find(kind);
  if (it == catalog().end()) return false;
  *out = it->second();
  out->kind = kind;
  return true;
}

}  // namespace standin
}  // namespace bala
