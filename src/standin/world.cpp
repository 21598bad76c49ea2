#include "bala/standin/world.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>
#include <opencv2/imgproc.hpp>

namespace bala {
namespace standin {

namespace {
using V3 = Eigen::Vector3f;
using Shape = PartSpec::Shape;
constexpr double kPi = 3.14159265358979323846;

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Isometry3d fromBullet(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& r = t.getBasis();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = r[i][j];
  out.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return out;
}

Eigen::Isometry3d pose2d(double x, double y, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Eigen::Isometry3f at(float x, float y, float z, const Eigen::Matrix3f& r = Eigen::Matrix3f::Identity()) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translation() = V3(x, y, z);
  t.linear() = r;
  return t;
}

SurfaceSettings plain(const V3& colour) {
  SurfaceSettings s;
  s.colour = colour;
  return s;
}

PartSpec box(const V3& size, const Eigen::Isometry3f& pose, const SurfaceSettings& look, bool collide = true,
             float max_cell = 0.0f) {
  PartSpec p;
  p.shape = Shape::kBox;
  p.size = size;
  p.pose = pose;
  p.surface = look;
  p.collide = collide;
  p.max_cell = max_cell;
  return p;
}

PartSpec cylinder(float radius, float length, const Eigen::Isometry3f& pose, const SurfaceSettings& look,
                  bool collide = true) {
  PartSpec p;
  p.shape = Shape::kCylinder;
  p.size = V3(radius, radius, length);
  p.pose = pose;
  p.surface = look;
  p.collide = collide;
  return p;
}

// Rotations that turn a +z-facing quad (u along x, v along y) to face a wall's inside,
// with v pointing up.
Eigen::Matrix3f facing(const V3& normal) {
  Eigen::Matrix3f r;
  const V3 up = V3::UnitZ();
  const V3 z = normal.normalized();
  const V3 y = up;
  const V3 x = y.cross(z);
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

int segmentsFor(float radius) { return radius < 0.015f ? 8 : radius < 0.05f ? 12 : radius < 0.2f ? 16 : 20; }

std::uint64_t mix64(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a * 0x9e3779b97f4a7c15ull ^ (b + 0x632be59bd9b4e019ull + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t hashString(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The face shown before any /robot/xdisplay image arrives: two eyes on a dark screen.
std::vector<std::uint8_t> defaultFace(int width, int height) {
  cv::Mat face(height, width, CV_8UC3, cv::Scalar(24, 26, 30));
  const int cy = height * 45 / 100, dx = width / 5, rx = width / 11, ry = height / 5;
  for (int side = -1; side <= 1; side += 2) {
    const cv::Point centre(width / 2 + side * dx, cy);
    cv::ellipse(face, centre, cv::Size(rx, ry), 0, 0, 360, cv::Scalar(235, 235, 230), cv::FILLED, cv::LINE_AA);
    cv::circle(face, centre + cv::Point(0, ry / 5), ry / 2, cv::Scalar(40, 60, 90), cv::FILLED, cv::LINE_AA);
    cv::circle(face, centre + cv::Point(0, ry / 5), ry / 4, cv::Scalar(8, 8, 10), cv::FILLED, cv::LINE_AA);
    cv::ellipse(face, centre - cv::Point(0, ry + ry / 3), cv::Size(rx, ry / 3), 0, 200, 340, cv::Scalar(200, 200, 195), 4,
                cv::LINE_AA);
  }
  return std::vector<std::uint8_t>(face.data, face.data + face.total() * 3);
}
}  // namespace

struct World::Physics {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;

  ~Physics() {
    for (auto& c : constraints) world.removeConstraint(c.get());
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
};

World::World(const WorldSettings& settings, std::shared_ptr<const RobotModel> robot)
    : settings_(settings), robot_(std::move(robot)), physics_(new Physics), random_(settings.seed) {
  if (!robot_) throw std::runtime_error("World: no robot model");
  physics_->world.setGravity(btVector3(0, 0, -settings_.physics.gravity));
  physics_->world.getSolverInfo().m_numIterations = settings_.physics.solver_iterations;

  lighting_.ambient_up = settings_.ambient_up;
  lighting_.ambient_down = settings_.ambient_down;
  for (const LightSettings& l : settings_.lights) {
    Light light;
    light.type = l.type == "directional" ? Light::Type::kDirectional : Light::Type::kPoint;
    light.position = l.position;
    light.direction = l.direction.normalized();
    light.colour = l.colour;
    light.range = l.range;
    lighting_.lights.push_back(light);
  }

  face_texture_ = std::make_shared<Texture>(512, 256, defaultFace(512, 256));
  face_material_ = std::make_shared<Material>();
  face_material_->colour = V3(1, 1, 1);
  face_material_->texture = face_texture_;
  face_material_->emissive = true;
  face_material_->clamp_uv = true;

  {
    // Blob shadow profile: dark in the middle, fading to nothing at the rim.
    const int n = 64;
    std::vector<std::uint8_t> texels(n * n * 3);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float dx = (x + 0.5f) / n * 2.0f - 1.0f, dy = (y + 0.5f) / n * 2.0f - 1.0f;
        const float r = std::min(1.0f, std::sqrt(dx * dx + dy * dy));
        const float t = std::min(1.0f, std::max(0.0f, (1.0f - r) / 0.6f));
        const float dark = t * t * (3.0f - 2.0f * t);
        std::fill_n(&texels[(y * n + x) * 3], 3, static_cast<std::uint8_t>(std::lround(255.0f * (1.0f - dark))));
      }
    shadow_texture_ = std::make_shared<Texture>(n, n, std::move(texels));
  }
  buildRoom();
  buildFurniture();
  for (const ObjectPlacement& placement : settings_.objects) addObject(placement);
  buildRobot();

  // Let the objects settle on their supports before time starts.
  const int settle_steps = static_cast<int>(std::lround(0.5 / settings_.physics.step));
  for (int i = 0; i < settle_steps; ++i) physics_->world.stepSimulation(settings_.physics.step, 0, settings_.physics.step);
  time_ = 0.0;
  steps_ = 0;
}

World::~World() {
  for (auto& entry : grasps_) physics_->world.removeConstraint(entry.second);
  for (auto& entry : grasps_) delete entry.second;
}

btDiscreteDynamicsWorld& World::dynamics() { return physics_->world; }

// ------------------------------------------------------------------ resources

std::shared_ptr<const Mesh> World::meshFor(const PartSpec& part, float max_cell) {
  std::ostringstream key;
  key << static_cast<int>(part.shape) << ':' << part.size.x() << ':' << part.size.y() << ':' << part.size.z() << ':'
      << part.ellipsoid.x() << ':' << part.ellipsoid.y() << ':' << part.ellipsoid.z() << ':' << max_cell << ':'
      << part.uv_unit;
  auto& slot = mesh_cache_[key.str()];
  if (slot) return slot;
  Mesh mesh;
  const V3& s = part.size;
  switch (part.shape) {
    case Shape::kBox:
      mesh = makeBox(s, max_cell > 0.0f ? max_cell : 1e9f, part.uv_unit);
      break;
    case Shape::kCylinder:
      mesh = makeCylinder(s.x(), s.z(), segmentsFor(s.x()));
      break;
    case Shape::kSphere: {
      const int seg = segmentsFor(s.x() * part.ellipsoid.maxCoeff());
      mesh = makeSphere(s.x(), std::max(6, seg / 2 + 2), seg, part.ellipsoid);
      break;
    }
    case Shape::kCapsule:
      mesh = makeCapsule(s.x(), s.z(), 8, segmentsFor(s.x()));
      break;
    case Shape::kFrustum:
      mesh = makeFrustum(s.x(), s.y(), s.z(), segmentsFor(std::max(s.x(), s.y())), !part.double_sided);
      break;
    case Shape::kTorus:
      mesh = makeTorus(s.x(), s.y(), 12, 6, s.z());
      break;
  }
  slot = std::make_shared<const Mesh>(std::move(mesh));
  return slot;
}

std::shared_ptr<const Texture> World::textureFor(const SurfaceSettings& surface, int size) {
  std::ostringstream key;
  key << surface.pattern << ':' << surface.colour.transpose() << ':' << surface.colour2.transpose() << ':'
      << surface.contrast << ':' << surface.seed << ':' << size;
  auto& slot = texture_cache_[key.str()];
  if (slot) return slot;
  TextureSpec spec;
  if (!parsePattern(surface.pattern, &spec.pattern))
    throw std::runtime_error("World: unknown texture pattern '" + surface.pattern + "'");
  spec.colour = surface.colour;
  spec.colour2 = surface.colour2;
  spec.contrast = surface.contrast;
  spec.seed = static_cast<std::uint32_t>(surface.seed);
  spec.size = size;
  slot = makeTexture(spec);
  return slot;
}

std::shared_ptr<Material> World::materialFor(const SurfaceSettings& surface) {
  auto material = std::make_shared<Material>();
  if (surface.pattern == "solid") {
    material->colour = surface.colour;
  } else {
    material->colour = V3(1, 1, 1);
    material->texture = textureFor(surface, surface.repeat >= 1.0f ? 256 : 128);
    material->texture_repeat_m = surface.repeat;
  }
  return material;
}

// ------------------------------------------------------------------ bodies

std::uint16_t World::addBody(const std::string& name, const std::string& label, BodyKind kind,
                             const std::vector<PartSpec>& parts, const Eigen::Isometry3d& pose,
                             const BodyPhysics& physics) {
  if (bodies_.size() >= 65535) throw std::runtime_error("World: too many bodies");
  if (body_by_name_.count(name)) throw std::runtime_error("World: duplicate body name '" + name + "'");
  if (kind == BodyKind::kDynamic && !(physics.mass > 0.0))
    throw std::runtime_error("World: dynamic body '" + name + "' needs a positive mass");
  Body body;
  body.id = static_cast<std::uint16_t>(bodies_.size() + 1);
  body.name = name;
  body.label = label;
  body.kind = kind;
  body.pose = pose;
  for (const PartSpec& part : parts) {
    if (!part.visible) continue;
    Visual visual;
    visual.mesh = meshFor(part, part.max_cell);
    visual.material = materialFor(part.surface);
    visual.material->emissive = part.emissive;
    visual.material->double_sided = part.double_sided;
    visual.local = part.pose;
    visual.layer = part.layer;
    visual.main_colour = part.main_colour;
    visual.glows_when_lit = part.glows_when_lit;
    visual.surface = part.surface;
    if (part.uv_unit && visual.material->texture) visual.material->texture_repeat_m = 1.0f;
    body.visuals.push_back(visual);
  }

  if (kind != BodyKind::kVisual) {
    // Collision shape: a compound of the colliding parts around the centre of mass
    // (volume-weighted centre of the parts for dynamic bodies, the object frame otherwise).
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    if (kind == BodyKind::kDynamic) {
      double volume = 0.0;
      for (const PartSpec& part : parts) {
        if (!part.collide) continue;
        const Eigen::Vector3d s = part.size.cast<double>();
        double v = 0.0;
        switch (part.shape) {
          case Shape::kBox: v = s.x() * s.y() * s.z(); break;
          case Shape::kSphere: v = 4.0 / 3.0 * kPi * std::pow(s.x(), 3); break;
          case Shape::kFrustum: v = kPi * std::pow(0.5 * (s.x() + s.y()), 2) * s.z(); break;
          default: v = kPi * s.x() * s.x() * s.z(); break;
        }
        com += v * part.pose.translation().cast<double>();
        volume += v;
      }
      if (volume > 0.0) com /= volume;
    }
    body.com_offset = Eigen::Isometry3d::Identity();
    body.com_offset.translation() = com;
    auto compound = std::make_unique<btCompoundShape>();
    bool any = false;
    for (const PartSpec& part : parts) {
      if (!part.collide) continue;
      const V3& s = part.size;
      std::unique_ptr<btCollisionShape> shape;
      switch (part.shape) {
        case Shape::kBox:
          shape = std::make_unique<btBoxShape>(btVector3(s.x() / 2, s.y() / 2, s.z() / 2));
          break;
        case Shape::kSphere:
          shape = std::make_unique<btSphereShape>(s.x() * part.ellipsoid.sum() / 3.0f);
          break;
        case Shape::kCapsule:
          shape = std::make_unique<btCapsuleShapeZ>(s.x(), s.z());
          break;
        case Shape::kFrustum: {
          const float r = 0.5f * (s.x() + s.y());
          shape = std::make_unique<btCylinderShapeZ>(btVector3(r, r, s.z() / 2));
          break;
        }
        case Shape::kCylinder:
          shape = std::make_unique<btCylinderShapeZ>(btVector3(s.x(), s.x(), s.z() / 2));
          break;
        case Shape::kTorus:
          continue;  // handles: drawn, not collided
      }
      // Small objects need small margins (Bullet's default 4 cm exceeds a phone's thickness).
      const float smallest = part.shape == Shape::kBox ? s.minCoeff() : std::min(s.x(), s.z());
      if (part.shape != Shape::kSphere) shape->setMargin(std::min(0.01f, std::max(0.0005f, 0.2f * smallest)));
      Eigen::Isometry3d local = body.com_offset.inverse() * part.pose.cast<double>();
      compound->addChildShape(toBullet(local), shape.get());
      physics_->shapes.push_back(std::move(shape));
      any = true;
    }
    if (any) {
      const double mass = kind == BodyKind::kDynamic ? physics.mass : 0.0;
      btVector3 inertia(0, 0, 0);
      if (mass > 0.0) compound->calculateLocalInertia(mass, inertia);
      auto motion = std::make_unique<btDefaultMotionState>(toBullet(pose * body.com_offset));
      btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), compound.get(), inertia);
      info.m_friction = physics.friction;
      info.m_rollingFriction = physics.rolling_friction;
      info.m_spinningFriction = physics.rolling_friction;
      info.m_restitution = physics.restitution;
      info.m_linearDamping = physics.linear_damping;
      info.m_angularDamping = physics.angular_damping;
      auto rigid = std::make_unique<btRigidBody>(info);
      if (kind == BodyKind::kKinematic) {
        rigid->setCollisionFlags(rigid->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
        rigid->setActivationState(DISABLE_DEACTIVATION);
      }
      rigid->setUserIndex(body.id);
      physics_->world.addRigidBody(rigid.get());
      body.rigid = rigid.get();
      physics_->shapes.push_back(std::move(compound));
      physics_->motion_states.push_back(std::move(motion));
      physics_->bodies.push_back(std::move(rigid));
    } else {
      body.kind = BodyKind::kVisual;  // nothing to collide with
    }
  }
  if (body.kind == BodyKind::kDynamic) {
    // Blob shadow from the collision parts' footprint.
    Eigen::Vector2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
    for (const PartSpec& part : parts) {
      if (!part.collide) continue;
      const float rx = part.shape == Shape::kBox ? part.size.x() / 2 : part.size.x() * part.ellipsoid.x();
      const float ry = part.shape == Shape::kBox ? part.size.y() / 2 : part.size.x() * part.ellipsoid.y();
      lo = lo.cwiseMin(part.pose.translation().head<2>() - Eigen::Vector2f(rx, ry));
      hi = hi.cwiseMax(part.pose.translation().head<2>() + Eigen::Vector2f(rx, ry));
    }
    if (hi.x() > lo.x()) {
      body.shadow_half_extent = 0.5f * (hi - lo);
      body.shadow_material = std::make_shared<Material>();
      body.shadow_material->texture = shadow_texture_;
      body.shadow_material->clamp_uv = true;
      body.shadow_material->shadow_decal = true;
    }
  }
  body_by_name_[name] = body.id;
  bodies_.push_back(std::move(body));
  return bodies_.back().id;
}

const Mesh* World::shadowMesh(float size_x, float size_y) {
  // Cached by centimetre, so that moving shadows do not make new meshes every frame.
  const int cx = std::max(1, static_cast<int>(std::lround(size_x * 100))), cy = std::max(1, static_cast<int>(std::lround(size_y * 100)));
  auto& slot = mesh_cache_["shadow:" + std::to_string(cx) + "x" + std::to_string(cy)];
  if (!slot) slot = std::make_shared<const Mesh>(makeQuad(cx / 100.0f, cy / 100.0f, 1e9f, true));
  return slot.get();
}

void World::addShadowDecal(const std::string& name, const Eigen::Isometry3d& pose, float size_x, float size_y,
                           float strength) {
  shadowMesh(size_x, size_y);
  const std::uint16_t id = addBody(name, "shadow", BodyKind::kVisual, {}, pose);
  Visual visual;
  visual.mesh = std::shared_ptr<const Mesh>(mesh_cache_.at("shadow:" + std::to_string(static_cast<int>(std::lround(size_x * 100))) + "x" +
                                                        std::to_string(static_cast<int>(std::lround(size_y * 100)))));
  visual.material = std::make_shared<Material>();
  visual.material->texture = shadow_texture_;
  visual.material->clamp_uv = true;
  visual.material->shadow_decal = true;
  visual.material->colour = V3(strength, 0, 0);
  bodies_[id - 1].visuals.push_back(visual);
}

std::uint16_t World::addObject(const ObjectPlacement& placement) {
  ObjectKind kind;
  if (!objectKind(placement.kind, &kind)) throw std::runtime_error("World: unknown object kind '" + placement.kind + "'");
  double z = placement.position.z();
  if (placement.on == "table") z += settings_.table.height;
  if (placement.on == "cabinet") z += settings_.cabinet.size.z();
  std::vector<PartSpec> parts = kind.parts;
  if (placement.has_colour) {
    for (PartSpec& part : parts)
      if (part.main_colour) part.surface.colour = placement.colour;
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(placement.position.x(), placement.position.y(), z + 0.002);
  pose.linear() = (Eigen::AngleAxisd(placement.rpy.z(), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(placement.rpy.y(), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(placement.rpy.x(), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  BodyPhysics physics;
  physics.mass = placement.mass > 0.0 ? placement.mass : kind.mass;
  physics.friction = kind.friction;
  physics.rolling_friction = kind.rolling_friction;
  physics.restitution = kind.restitution;
  const std::uint16_t id = addBody(placement.name, placement.kind, BodyKind::kDynamic, parts, pose, physics);
  Body& body = bodies_[id - 1];
  body.is_lamp = kind.is_lamp;
  body.bulb = kind.bulb;
  if (body.is_lamp) setLampLit(id, placement.lit);
  return id;
}

std::uint16_t World::findBody(const std::string& name) const {
  const auto it = body_by_name_.find(name);
  return it == body_by_name_.end() ? 0 : it->second;
}

const Body& World::body(std::uint16_t id) const {
  if (id == 0 || id > bodies_.size()) throw std::out_of_range("World: no body with id " + std::to_string(id));
  return bodies_[id - 1];
}

Eigen::Isometry3d World::bodyFramePose(const Body& body) const {
  if (body.rigid && (body.kind == BodyKind::kDynamic || body.kind == BodyKind::kStatic))
    return fromBullet(body.rigid->getWorldTransform()) * body.com_offset.inverse();
  return body.pose;
}

Eigen::Isometry3d World::bodyPose(std::uint16_t id) const { return bodyFramePose(body(id)); }

void World::setBodyPose(std::uint16_t id, const Eigen::Isometry3d& pose) {
  body(id);
  Body& b = bodies_[id - 1];
  b.pose = pose;
  if (!b.rigid) return;
  const btTransform t = toBullet(pose * b.com_offset);
  if (b.kind == BodyKind::kKinematic) {
    b.rigid->getMotionState()->setWorldTransform(t);
    return;
  }
  b.rigid->setWorldTransform(t);
  b.rigid->getMotionState()->setWorldTransform(t);
  b.rigid->setLinearVelocity(btVector3(0, 0, 0));
  b.rigid->setAngularVelocity(btVector3(0, 0, 0));
  b.rigid->activate(true);
}

Eigen::Vector3d World::bodyLinearVelocity(std::uint16_t id) const {
  const Body& b = body(id);
  if (!b.rigid) return Eigen::Vector3d::Zero();
  const btVector3 v = b.rigid->getLinearVelocity();
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

void World::applyImpulse(std::uint16_t id, const Eigen::Vector3d& impulse, const Eigen::Vector3d& world_point) {
  const Body& b = body(id);
  if (!b.rigid || b.kind != BodyKind::kDynamic) return;
  b.rigid->activate(true);
  const btVector3 centre = b.rigid->getCenterOfMassPosition();
  b.rigid->applyImpulse(btVector3(impulse.x(), impulse.y(), impulse.z()),
                        btVector3(world_point.x(), world_point.y(), world_point.z()) - centre);
}

void World::setBodyColour(std::uint16_t id, const Eigen::Vector3f& colour) {
  body(id);
  for (Visual& visual : bodies_[id - 1].visuals) {
    if (!visual.main_colour) continue;
    visual.surface.colour = colour;
    const bool emissive = visual.material->emissive, double_sided = visual.material->double_sided;
    const float repeat = visual.material->texture_repeat_m;
    *visual.material = *materialFor(visual.surface);
    visual.material->emissive = emissive;
    visual.material->double_sided = double_sided;
    if (visual.material->texture) visual.material->texture_repeat_m = repeat;
  }
  for (auto it = texture_cache_.begin(); it != texture_cache_.end();)
    it = it->second.use_count() <= 1 ? texture_cache_.erase(it) : std::next(it);
}

void World::setLampLit(std::uint16_t id, bool lit) {
  body(id);
  Body& b = bodies_[id - 1];
  if (!b.is_lamp) return;
  b.lit = lit;
  for (Visual& visual : b.visuals)
    if (visual.glows_when_lit) visual.material->emissive = lit;
}

Lighting World::currentLighting() const {
  Lighting lighting = lighting_;
  for (const Body& b : bodies_) {
    if (!b.is_lamp || !b.lit) continue;
    Light light;
    light.type = Light::Type::kPoint;
    light.position = (bodyFramePose(b) * b.bulb.cast<double>()).cast<float>();
    light.colour = settings_.lamp_intensity * V3(1.0f, 0.9f, 0.72f);
    light.range = 1.2f;
    lighting.lights.push_back(light);
  }
  return lighting;
}

// ------------------------------------------------------------------ the room

void World::buildRoom() {
  const RoomSettings& r = settings_.room;
  const float x0 = static_cast<float>(r.x_min), x1 = static_cast<float>(r.x_max);
  const float y0 = static_cast<float>(r.y_min), y1 = static_cast<float>(r.y_max);
  const float h = static_cast<float>(r.height), t = static_cast<float>(r.wall_thickness);
  const float cell = 0.3f;
  const DoorSettings& d = r.door;
  const float door_lo = static_cast<float>(d.center_y - d.width / 2), door_hi = static_cast<float>(d.center_y + d.width / 2);
  const float door_h = static_cast<float>(d.height);
  const float hall_depth = 1.4f, hall_half = static_cast<float>(d.width / 2 + 0.55);
  const Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  auto layer1 = [](PartSpec p) {
    p.layer = 1;
    return p;
  };

  // Floor, ceiling, walls (the far wall in three pieces around the door).
  addBody("floor", "floor", BodyKind::kStatic,
          {layer1(box(V3(x1 - x0 + 2 * t, y1 - y0 + 2 * t, 0.1f), at((x0 + x1) / 2, (y0 + y1) / 2, -0.05f), r.floor, true, cell))},
          origin);
  addBody("ceiling", "ceiling", BodyKind::kStatic,
          {layer1(box(V3(x1 - x0 + 2 * t, y1 - y0 + 2 * t, 0.1f), at((x0 + x1) / 2, (y0 + y1) / 2, h + 0.05f), r.ceiling, true, 0.6f))},
          origin);
  addBody("wall_back", "wall", BodyKind::kStatic,
          {layer1(box(V3(t, y1 - y0 + 2 * t, h), at(x0 - t / 2, (y0 + y1) / 2, h / 2), r.walls, true, cell))}, origin);
  addBody("wall_left", "wall", BodyKind::kStatic,
          {layer1(box(V3(x1 - x0, t, h), at((x0 + x1) / 2, y1 + t / 2, h / 2), r.walls, true, cell))}, origin);
  addBody("wall_right", "wall", BodyKind::kStatic,
          {layer1(box(V3(x1 - x0, t, h), at((x0 + x1) / 2, y0 - t / 2, h / 2), r.walls, true, cell))}, origin);
  addBody("wall_far_right", "wall", BodyKind::kStatic,
          {layer1(box(V3(t, door_lo - (y0 - t), h), at(x1 + t / 2, ((y0 - t) + door_lo) / 2, h / 2), r.walls, true, cell))},
          origin);
  const std::uint16_t hinge_wall = addBody(
      "wall_far_left", "wall", BodyKind::kStatic,
      {layer1(box(V3(t, (y1 + t) - door_hi, h), at(x1 + t / 2, (door_hi + y1 + t) / 2, h / 2), r.walls, true, cell))}, origin);
  addBody("wall_far_lintel", "wall", BodyKind::kStatic,
          {layer1(box(V3(t, door_hi - door_lo, h - door_h), at(x1 + t / 2, (door_lo + door_hi) / 2, (h + door_h) / 2), r.walls, true, cell))},
          origin);

  // Hallway behind the door, seen when it opens.
  {
    const float hx0 = x1 + t, hx1 = x1 + t + hall_depth, cy = static_cast<float>(d.center_y);
    std::vector<PartSpec> hall = {
        box(V3(hall_depth, 2 * hall_half, 0.1f), at((hx0 + hx1) / 2, cy, -0.05f), r.floor, true, cell),
        box(V3(hall_depth, 2 * hall_half, 0.1f), at((hx0 + hx1) / 2, cy, h + 0.05f), r.ceiling, true, 0.6f),
        box(V3(t, 2 * hall_half + 2 * t, h), at(hx1 + t / 2, cy, h / 2), r.hallway, true, cell),
        box(V3(hall_depth, t, h), at((hx0 + hx1) / 2, cy + hall_half + t / 2, h / 2), r.hallway, true, cell),
        box(V3(hall_depth, t, h), at((hx0 + hx1) / 2, cy - hall_half - t / 2, h / 2), r.hallway, true, cell),
    };
    for (auto& p : hall) p.layer = 1;
    addBody("hallway", "wall", BodyKind::kStatic, hall, origin);
  }

  // Skirting boards and the door's architrave.
  {
    const SurfaceSettings white = plain(r.skirting_colour);
    const float sh = 0.08f, st = 0.012f;
    std::vector<PartSpec> trim = {
        box(V3(st, y1 - y0, sh), at(x0 + st / 2, (y0 + y1) / 2, sh / 2), white, false),
        box(V3(x1 - x0, st, sh), at((x0 + x1) / 2, y1 - st / 2, sh / 2), white, false),
        box(V3(x1 - x0, st, sh), at((x0 + x1) / 2, y0 + st / 2, sh / 2), white, false),
        box(V3(st, door_lo - y0 - 0.06f, sh), at(x1 - st / 2, (y0 + door_lo - 0.06f) / 2, sh / 2), white, false),
        box(V3(st, y1 - door_hi - 0.06f, sh), at(x1 - st / 2, (door_hi + 0.06f + y1) / 2, sh / 2), white, false),
        box(V3(0.02f, 0.06f, door_h + 0.06f), at(x1 - 0.01f, door_lo - 0.03f, (door_h + 0.06f) / 2), white, false),
        box(V3(0.02f, 0.06f, door_h + 0.06f), at(x1 - 0.01f, door_hi + 0.03f, (door_h + 0.06f) / 2), white, false),
        box(V3(0.02f, door_hi - door_lo + 0.12f, 0.06f), at(x1 - 0.01f, (door_lo + door_hi) / 2, door_h + 0.03f), white, false),
    };
    addBody("trim", "wall", BodyKind::kVisual, trim, origin);
  }

  // Window (an emissive view outside, with frame and sill) and a picture.
  auto wallFeature = [&](const WallFeatureSettings& f, const std::string& name, bool window) {
    if (!f.enabled) return;
    V3 normal, centre;
    const float c = static_cast<float>(f.center), zc = static_cast<float>(f.bottom + f.height / 2);
    if (f.wall == "left") {
      normal = V3(0, -1, 0);
      centre = V3(c, y1, zc);
    } else if (f.wall == "right") {
      normal = V3(0, 1, 0);
      centre = V3(c, y0, zc);
    } else {
      normal = V3(1, 0, 0);
      centre = V3(x0, c, zc);
    }
    const Eigen::Matrix3f face = facing(normal);
    const float fw = static_cast<float>(f.width), fh = static_cast<float>(f.height);
    std::vector<PartSpec> parts;
    PartSpec pane;
    pane.shape = Shape::kBox;
    pane.size = V3(fw, fh, 0.002f);
    pane.pose = at(centre.x(), centre.y(), centre.z(), face);
    pane.pose.translation() += (window ? 0.002f : 0.026f) * normal;
    pane.surface = f.surface;
    pane.uv_unit = true;
    pane.emissive = window;
    pane.collide = false;
    parts.push_back(pane);
    const SurfaceSettings frame = window ? plain(V3(0.95f, 0.95f, 0.94f)) : plain(V3(0.25f, 0.17f, 0.1f));
    const float bar = window ? 0.06f : 0.04f, depth = window ? 0.05f : 0.05f;
    auto framePart = [&](float u, float v, float su, float sv) {
      PartSpec p = box(V3(su, sv, depth), at(0, 0, 0, face), frame, false);
      p.pose.translation() = centre + face * V3(u, v, depth / 2);
      return p;
    };
    parts.push_back(framePart(0, fh / 2 + bar / 2, fw + 2 * bar, bar));
    parts.push_back(framePart(0, -fh / 2 - bar / 2, fw + 2 * bar, bar));
    parts.push_back(framePart(fw / 2 + bar / 2, 0, bar, fh));
    parts.push_back(framePart(-fw / 2 - bar / 2, 0, bar, fh));
    if (window) {
      parts.push_back(framePart(0, 0, 0.035f, fh));  // mullion
      PartSpec sill = box(V3(fw + 0.2f, 0.025f, 0.14f), at(0, 0, 0, face), frame, false);
      sill.pose.translation() = centre + face * V3(0, -fh / 2 - bar - 0.0125f, 0.07f);
      parts.push_back(sill);
    }
    addBody(name, name, BodyKind::kVisual, parts, origin);
  };
  wallFeature(r.window, "window", true);
  wallFeature(r.picture, "picture", false);

  // The ceiling lamp fixture over the first point light.
  for (const LightSettings& l : settings_.lights) {
    if (l.type != "point") continue;
    PartSpec disc = cylinder(0.17f, 0.04f, at(l.position.x(), l.position.y(), h - 0.02f), plain(V3(1.0f, 0.97f, 0.9f)), false);
    disc.emissive = true;
    PartSpec rim = cylinder(0.19f, 0.02f, at(l.position.x(), l.position.y(), h - 0.01f), plain(V3(0.9f, 0.9f, 0.9f)), false);
    addBody("ceiling_lamp", "lamp_ceiling", BodyKind::kVisual, {disc, rim}, origin);
    break;
  }

  if (r.rug) {
    PartSpec rug = box(V3(static_cast<float>(r.rug_size.x()), static_cast<float>(r.rug_size.y()), 0.006f),
                       at(static_cast<float>(r.rug_center.x()), static_cast<float>(r.rug_center.y()), 0.003f),
                       r.rug_surface, false, 0.3f);
    addBody("rug", "rug", BodyKind::kVisual, {rug}, origin);
  }

  // The door: a dynamic panel on a hinge at its y-min edge, opening into the room (so that
  // the person's scripts see a hinge frame with x along the leaf and y into the room, the
  // door opening by positive rotation about z, doc/standin.md, "Anchors").
  {
    const float w = static_cast<float>(d.width) - 0.01f, th = static_cast<float>(d.thickness);
    const float panel_h = door_h - 0.01f;
    std::vector<PartSpec> parts;
    // Built lying (its long side along the box's y) and turned upright, so that the
    // wood grain, which runs along the texture's u, runs up the door.
    PartSpec panel = box(V3(th, panel_h, w), at(0, 0, 0, Eigen::AngleAxisf(static_cast<float>(kPi / 2), V3::UnitX()).toRotationMatrix()),
                         d.surface, true);
    panel.main_colour = true;
    parts.push_back(panel);
    const SurfaceSettings brass = plain(V3(0.78f, 0.66f, 0.35f));
    const float handle_y = w / 2 - 0.07f, handle_z = 1.0f - panel_h / 2;
    for (int side = -1; side <= 1; side += 2) {
      parts.push_back(cylinder(0.025f, 0.012f, at(side * (th / 2 + 0.006f), handle_y, handle_z,
                                                  Eigen::AngleAxisf(static_cast<float>(kPi / 2), V3::UnitY()).toRotationMatrix()),
                               brass, false));
      PartSpec lever = box(V3(0.02f, 0.12f, 0.02f), at(side * (th / 2 + 0.045f), handle_y - 0.05f, handle_z), brass, true);
      parts.push_back(lever);
      parts.push_back(cylinder(0.008f, 0.04f, at(side * (th / 2 + 0.025f), handle_y, handle_z,
                                                 Eigen::AngleAxisf(static_cast<float>(kPi / 2), V3::UnitY()).toRotationMatrix()),
                               brass, false));
    }
    const Eigen::Isometry3d door_pose = pose2d(x1 + t / 2, d.center_y, 0.006 + panel_h / 2, 0.0);
    BodyPhysics physics;
    physics.mass = d.mass;
    physics.friction = 0.5;
    physics.angular_damping = 0.3;
    door_id_ = addBody("door", "door", BodyKind::kDynamic, parts, door_pose, physics);
    bodies_[door_id_ - 1].shadow_material.reset();  // hinged: no blob shadow
    btRigidBody* door = bodies_[door_id_ - 1].rigid;
    btRigidBody* wall = bodies_[hinge_wall - 1].rigid;
    // Hinge axis: vertical, at the room-side face of the hinge edge. Bullet measures the
    // angle of the wall's frame relative to the door's, so with the axis down a positive
    // angle opens the door into the room (its free edge towards -x).
    Eigen::Isometry3d hinge = Eigen::Isometry3d::Identity();
    hinge.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    hinge.translation() = Eigen::Vector3d(x1 + t / 2 - th / 2, d.center_y - w / 2, door_pose.translation().z());
    const btTransform in_wall = wall->getWorldTransform().inverse() * toBullet(hinge);
    const btTransform in_door = door->getWorldTransform().inverse() * toBullet(hinge);
    auto constraint = std::make_unique<btHingeConstraint>(*wall, *door, in_wall, in_door);
    constraint->setLimit(0.0, static_cast<btScalar>(d.max_angle), 0.9f, 0.3f, 0.5f);
    constraint->enableAngularMotor(true, 0.0, static_cast<btScalar>(d.friction * settings_.physics.step));
    physics_->world.addConstraint(constraint.get(), true);
    door_hinge_ = constraint.get();
    physics_->constraints.push_back(std::move(constraint));
  }
}

void World::buildFurniture() {
  // Table: static, top and four legs.
  {
    const TableSettings& s = settings_.table;
    const float sx = static_cast<float>(s.size.x()), sy = static_cast<float>(s.size.y()), h = static_cast<float>(s.height);
    std::vector<PartSpec> parts = {box(V3(sx, sy, 0.04f), at(0, 0, h - 0.02f), s.top, true, 0.4f)};
    parts[0].main_colour = true;
    for (int i = 0; i < 4; ++i) {
      const float lx = (i & 1 ? 1.0f : -1.0f) * (sx / 2 - 0.06f), ly = (i & 2 ? 1.0f : -1.0f) * (sy / 2 - 0.06f);
      parts.push_back(box(V3(0.05f, 0.05f, h - 0.04f), at(lx, ly, (h - 0.04f) / 2), s.legs, true));
    }
    parts.push_back(box(V3(sx - 0.14f, 0.02f, 0.08f), at(0, sy / 2 - 0.06f, h - 0.08f), s.legs, false));
    parts.push_back(box(V3(sx - 0.14f, 0.02f, 0.08f), at(0, -sy / 2 + 0.06f, h - 0.08f), s.legs, false));
    table_id_ = addBody("table", "table", BodyKind::kStatic, parts, pose2d(s.center.x(), s.center.y(), 0, s.yaw));
    addShadowDecal("table_shadow", pose2d(s.center.x(), s.center.y(), 0.009, s.yaw), 1.3f * sx, 1.3f * sy, 0.45f);
  }
  // Chair: dynamic, can be pushed and tipped.
  {
    const ChairSettings& s = settings_.chair;
    std::vector<PartSpec> parts = {
        box(V3(0.44f, 0.44f, 0.04f), at(0, 0, 0.45f), s.frame, true),
        box(V3(0.4f, 0.4f, 0.035f), at(0.01f, 0, 0.4875f), s.cushion, false),
        box(V3(0.03f, 0.42f, 0.36f), at(-0.205f, 0, 0.74f), s.frame, true),
        box(V3(0.03f, 0.36f, 0.05f), at(-0.205f, 0, 0.95f), s.frame, true),
    };
    parts[1].main_colour = true;
    for (int i = 0; i < 4; ++i) {
      const float lx = (i & 1 ? 1.0f : -1.0f) * 0.19f, ly = (i & 2 ? 1.0f : -1.0f) * 0.19f;
      parts.push_back(cylinder(0.018f, 0.43f, at(lx, ly, 0.215f), s.frame, true));
    }
    BodyPhysics physics;
    physics.mass = s.mass;
    physics.friction = 0.5;
    chair_id_ = addBody("chair", "chair", BodyKind::kDynamic, parts, pose2d(s.position.x(), s.position.y(), 0.003, s.yaw),
                        physics);
  }
  // Cabinet with a drawer on a slider (front towards +x of its frame).
  {
    const CabinetSettings& s = settings_.cabinet;
    const float D = static_cast<float>(s.size.x()), W = static_cast<float>(s.size.y()), H = static_cast<float>(s.size.z());
    const float th = 0.02f, plinth = 0.06f, drawer_h = 0.2f;
    const float shelf_z = H - th - drawer_h - 0.02f;
    std::vector<PartSpec> parts = {
        box(V3(D, W, th), at(0, 0, H - th / 2), s.body, true),
        box(V3(D - 0.04f, W - 0.04f, plinth), at(-0.01f, 0, plinth / 2), plain(s.body.colour * 0.5f), true),
        box(V3(D, th, H - plinth), at(0, W / 2 - th / 2, plinth + (H - plinth) / 2 - th / 2), s.body, true),
        box(V3(D, th, H - plinth), at(0, -W / 2 + th / 2, plinth + (H - plinth) / 2 - th / 2), s.body, true),
        box(V3(th, W - 2 * th, H - plinth - th), at(-D / 2 + th / 2, 0, plinth + (H - plinth - th) / 2), s.body, true),
        box(V3(D - th, W - 2 * th, th), at(-th / 2, 0, plinth + th / 2), s.body, true),
        box(V3(D - th, W - 2 * th, th), at(-th / 2, 0, shelf_z), s.body, true),
        box(V3(th, W - 2 * th - 0.006f, shelf_z - plinth - 0.006f), at(D / 2 - th / 2, 0, (shelf_z + plinth) / 2), s.front, true),
        cylinder(0.012f, 0.02f, at(D / 2 + 0.01f, W / 2 - 0.08f, shelf_z - 0.1f, Eigen::AngleAxisf(static_cast<float>(kPi / 2), V3::UnitY()).toRotationMatrix()),
                 plain(V3(0.6f, 0.6f, 0.62f)), false),
    };
    parts[0].main_colour = true;
    const Eigen::Isometry3d cabinet_pose = pose2d(s.position.x(), s.position.y(), 0, s.yaw);
    cabinet_id_ = addBody("cabinet", "cabinet", BodyKind::kStatic, parts, cabinet_pose);
    addShadowDecal("cabinet_shadow", cabinet_pose * Eigen::Translation3d(0.06, 0, 0.004), D + 0.25f, W + 0.2f, 0.45f);

    // The drawer, in its own frame at its centre; closed, its front is flush with the cabinet's.
    const float dd = D - th - 0.03f, dw = W - 2 * th - 0.01f, box_h = drawer_h - 0.05f;
    std::vector<PartSpec> drawer = {
        box(V3(th, dw, drawer_h - 0.006f), at(dd / 2, 0, 0), s.front, true),
        box(V3(dd, dw - 0.02f, 0.01f), at(0, 0, -drawer_h / 2 + 0.02f), s.body, true),
        box(V3(dd, 0.01f, box_h), at(0, dw / 2 - 0.015f, -drawer_h / 2 + 0.015f + box_h / 2), s.body, true),
        box(V3(dd, 0.01f, box_h), at(0, -dw / 2 + 0.015f, -drawer_h / 2 + 0.015f + box_h / 2), s.body, true),
        box(V3(0.01f, dw - 0.02f, box_h), at(-dd / 2 + 0.005f, 0, -drawer_h / 2 + 0.015f + box_h / 2), s.body, true),
        box(V3(0.02f, 0.16f, 0.02f), at(dd / 2 + th / 2 + 0.03f, 0, 0.02f), plain(V3(0.6f, 0.6f, 0.62f)), true),
        box(V3(0.03f, 0.015f, 0.015f), at(dd / 2 + th / 2 + 0.015f, 0.07f, 0.02f), plain(V3(0.6f, 0.6f, 0.62f)), false),
        box(V3(0.03f, 0.015f, 0.015f), at(dd / 2 + th / 2 + 0.015f, -0.07f, 0.02f), plain(V3(0.6f, 0.6f, 0.62f)), false),
    };
    drawer[0].main_colour = true;
    Eigen::Isometry3d drawer_local = Eigen::Isometry3d::Identity();
    drawer_local.translation() = Eigen::Vector3d(D / 2 - th / 2 - dd / 2, 0, H - th - 0.01 - drawer_h / 2);
    BodyPhysics physics;
    physics.mass = s.drawer_mass;
    physics.friction = 0.4;
    drawer_id_ = addBody("drawer", "drawer", BodyKind::kDynamic, drawer, cabinet_pose * drawer_local, physics);
    bodies_[drawer_id_ - 1].shadow_material.reset();  // inside the cabinet
    btRigidBody* cabinet = bodies_[cabinet_id_ - 1].rigid;
    btRigidBody* body = bodies_[drawer_id_ - 1].rigid;
    // Slider frame: x along the cabinet's front direction (Bullet slides along x).
    const Eigen::Isometry3d slide = cabinet_pose * drawer_local;
    const btTransform in_cabinet = cabinet->getWorldTransform().inverse() * toBullet(slide);
    const btTransform in_drawer = body->getWorldTransform().inverse() * toBullet(slide);
    auto slider = std::make_unique<btSliderConstraint>(*cabinet, *body, in_cabinet, in_drawer, true);
    slider->setLowerLinLimit(0.0);
    slider->setUpperLinLimit(static_cast<btScalar>(s.drawer_travel));
    slider->setLowerAngLimit(0.0);
    slider->setUpperAngLimit(0.0);
    slider->setPoweredLinMotor(true);
    slider->setTargetLinMotorVelocity(0.0);
    slider->setMaxLinMotorForce(static_cast<btScalar>(s.drawer_friction));
    physics_->world.addConstraint(slider.get(), true);
    drawer_slider_ = slider.get();
    physics_->constraints.push_back(std::move(slider));
  }
}

double World::doorAngle() const { return door_hinge_ ? door_hinge_->getHingeAngle() : 0.0; }

double World::drawerOpening() const {
  if (!drawer_slider_) return 0.0;
  drawer_slider_->calculateTransforms(drawer_slider_->getRigidBodyA().getWorldTransform(),
                                      drawer_slider_->getRigidBodyB().getWorldTransform());
  return drawer_slider_->getLinearPos();
}

// ------------------------------------------------------------------ the robot

void World::buildRobot() {
  const Eigen::Vector4d& p = settings_.robot_pose;
  base_pose_ = pose2d(p[0], p[1], p[2], p[3]);
  joint_positions_.assign(robot_->variableCount(), 0.0);
  // Start in Baxter's neutral pose (clamped into the URDF's limits).
  const double neutral[7] = {0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0};
  const char* joints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  for (const char* side : {"left", "right"}) {
    for (int k = 0; k < 7; ++k) {
      const int v = robot_->variableIndex(std::string(side) + "_" + joints[k]);
      if (v >= 0) joint_positions_[v] = neutral[k];
    }
  }
  for (int v = 0; v < robot_->variableCount(); ++v) {
    const RobotJoint& joint = robot_->variableJoint(v);
    joint_positions_[v] = std::min(joint.upper, std::max(joint.lower, joint_positions_[v]));
  }
  robot_->forwardKinematics(joint_positions_, &link_poses_);
  addShadowDecal("robot_shadow", pose2d(p[0], p[1], 0.004, p[3]), 1.15f, 1.05f, 0.55f);
  link_bodies_.assign(robot_->links().size(), 0);
  for (std::size_t i = 0; i < robot_->links().size(); ++i) {
    const RobotLink& link = robot_->links()[i];
    if (link.visuals.empty() && link.collisions.empty()) continue;
    std::vector<PartSpec> parts;
    auto toPart = [](const RobotGeometry& g) {
      PartSpec part;
      switch (g.type) {
        case RobotGeometry::Type::kBox:
          part.shape = Shape::kBox;
          part.size = g.size.cast<float>();
          break;
        case RobotGeometry::Type::kCylinder:
          part.shape = Shape::kCylinder;
          part.size = g.size.cast<float>();
          break;
        case RobotGeometry::Type::kSphere:
          part.shape = Shape::kSphere;
          part.size = g.size.cast<float>();
          break;
      }
      part.pose = g.origin.cast<float>();
      part.surface.colour = g.rgba.head<3>().cast<float>();
      return part;
    };
    bool face = false;
    for (const RobotGeometry& g : link.visuals) {
      PartSpec part = toPart(g);
      part.collide = false;
      if (g.material == "face_screen") {
        face = true;
        continue;  // replaced below by the face display quad
      }
      parts.push_back(part);
    }
    for (const RobotGeometry& g : link.collisions) {
      PartSpec part = toPart(g);
      part.visible = false;
      parts.push_back(part);
    }
    const BodyKind kind = link.collisions.empty() ? BodyKind::kVisual : BodyKind::kKinematic;
    const std::uint16_t id = addBody(link.name, "robot", kind, parts, base_pose_ * link_poses_[i]);
    link_bodies_[i] = id;
    if (face) {
      // The display surface: the +z face of the face_screen box, image right along +x
      // (the robot's left, the viewer's right), image top along +y (up).
      for (const RobotGeometry& g : link.visuals) {
        if (g.material != "face_screen") continue;
        Mesh quad = makeQuad(static_cast<float>(g.size.x()), static_cast<float>(g.size.y()), 1e9f, true);
        for (auto& uv : quad.uvs) uv.y() = 1.0f - uv.y();
        Visual visual;
        visual.mesh = std::make_shared<const Mesh>(std::move(quad));
        visual.material = face_material_;
        visual.local = (g.origin * Eigen::Translation3d(0, 0, g.size.z() / 2 + 1e-4)).cast<float>();
        bodies_[id - 1].visuals.push_back(visual);
      }
    }
  }
}

void World::setJointPositions(const std::vector<double>& q) {
  if (static_cast<int>(q.size()) != robot_->variableCount())
    throw std::invalid_argument("World::setJointPositions: expected " + std::to_string(robot_->variableCount()) +
                                " values");
  joint_positions_ = q;
  robot_->forwardKinematics(joint_positions_, &link_poses_);
  updateRobotBodies();
}

void World::updateRobotBodies() {
  for (std::size_t i = 0; i < link_bodies_.size(); ++i)
    if (link_bodies_[i]) setBodyPose(link_bodies_[i], base_pose_ * link_poses_[i]);
}

Eigen::Isometry3d World::linkPose(const std::string& link) const {
  const int index = robot_->linkIndex(link);
  if (index < 0) throw std::out_of_range("World: the robot has no link '" + link + "'");
  return base_pose_ * link_poses_[index];
}

std::uint16_t World::linkBody(const std::string& link) const {
  const int index = robot_->linkIndex(link);
  return index < 0 ? 0 : link_bodies_[index];
}

// ------------------------------------------------------------------ stepping, grasps

void World::step() {
  const double dt = settings_.physics.step;
  for (auto& actor : actors_) actor->beforeStep(*this, dt);
  physics_->world.stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
  ++steps_;
  time_ = steps_ * dt;
}

void World::removeActor(const WorldActor* actor) {
  actors_.erase(std::remove_if(actors_.begin(), actors_.end(),
                               [actor](const std::shared_ptr<WorldActor>& a) { return a.get() == actor; }),
                actors_.end());
}

void World::advance(double seconds) {
  if (!(seconds > 0.0)) return;
  // The part of a step that does not fit is owed to the next call (the node's 0.01 s ticks are
  // 2.4 steps of 1/240 s: 2, 3, 2, 3, 2 steps), so that many short advances keep real time.
  owed_time_ += seconds;
  long long steps = std::llround(owed_time_ / settings_.physics.step);
  if (steps < 1) {
    steps = 1;  // at least one step; what was owed is then settled
    owed_time_ = 0.0;
  } else {
    owed_time_ -= static_cast<double>(steps) * settings_.physics.step;
  }
  for (long long i = 0; i < steps; ++i) step();
}

int World::grasp(std::uint16_t holder, std::uint16_t object) {
  const Body& h = body(holder);
  const Body& o = body(object);
  if (!h.rigid || !o.rigid || o.kind != BodyKind::kDynamic || holder == object || isHeld(object)) return 0;
  // Relative pose now, so that the object does not jump.
  const btTransform holder_t = h.kind == BodyKind::kKinematic ? toBullet(h.pose * h.com_offset) : h.rigid->getWorldTransform();
  const btTransform frame_in_holder = holder_t.inverse() * o.rigid->getWorldTransform();
  auto* constraint = new btFixedConstraint(*h.rigid, *o.rigid, frame_in_holder, btTransform::getIdentity());
  physics_->world.addConstraint(constraint, true);
  o.rigid->setActivationState(DISABLE_DEACTIVATION);
  const int handle = next_grasp_++;
  grasps_[handle] = constraint;
  held_[object] = handle;
  return handle;
}

bool World::release(int handle) {
  const auto it = grasps_.find(handle);
  if (it == grasps_.end()) return false;
  btTypedConstraint* constraint = it->second;
  btRigidBody& object = constraint->getRigidBodyB();
  physics_->world.removeConstraint(constraint);
  object.forceActivationState(ACTIVE_TAG);
  object.activate(true);
  held_.erase(static_cast<std::uint16_t>(object.getUserIndex()));
  delete constraint;
  grasps_.erase(it);
  return true;
}

bool World::isHeld(std::uint16_t object) const { return held_.count(object) > 0; }

int World::graspPoint(std::uint16_t holder, std::uint16_t object, const Eigen::Vector3d& world_point) {
  const Body& h = body(holder);
  const Body& o = body(object);
  if (!h.rigid || !o.rigid || o.kind != BodyKind::kDynamic || holder == object || isHeld(object)) return 0;
  const btTransform holder_t = h.kind == BodyKind::kKinematic ? toBullet(h.pose * h.com_offset) : h.rigid->getWorldTransform();
  const btVector3 p(static_cast<btScalar>(world_point.x()), static_cast<btScalar>(world_point.y()),
                    static_cast<btScalar>(world_point.z()));
  auto* constraint = new btPoint2PointConstraint(*h.rigid, *o.rigid, holder_t.inverse() * p,
                                                 o.rigid->getWorldTransform().inverse() * p);
  physics_->world.addConstraint(constraint, true);
  o.rigid->setActivationState(DISABLE_DEACTIVATION);
  const int handle = next_grasp_++;
  grasps_[handle] = constraint;
  held_[object] = handle;
  return handle;
}

void World::setCollisionEnabled(std::uint16_t id, bool enabled) {
  const Body& b = body(id);
  if (!b.rigid || !b.rigid->getBroadphaseHandle()) return;
  btBroadphaseProxy* proxy = b.rigid->getBroadphaseHandle();
  proxy->m_collisionFilterMask = enabled ? btBroadphaseProxy::AllFilter : 0;
  if (!enabled)
    physics_->world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(proxy, physics_->world.getDispatcher());
}

void World::setCollisionIgnored(std::uint16_t a, std::uint16_t b, bool ignored) {
  const Body& ba = body(a);
  const Body& bb = body(b);
  if (!ba.rigid || !bb.rigid) return;
  ba.rigid->setIgnoreCollisionCheck(bb.rigid, ignored);
  bb.rigid->setIgnoreCollisionCheck(ba.rigid, ignored);
}

// ------------------------------------------------------------------ face, cameras, rendering

void World::setFaceImage(int width, int height, const std::uint8_t* rgb, std::size_t step) {
  if (width <= 0 || height <= 0 || !rgb || step < static_cast<std::size_t>(width) * 3)
    throw std::invalid_argument("World::setFaceImage: bad image geometry");
  const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb), step);
  cv::Mat scaled;
  const int tw = face_texture_->width(), th = face_texture_->height();
  cv::resize(image, scaled, cv::Size(tw, th), 0, 0, width > tw || height > th ? cv::INTER_AREA : cv::INTER_LINEAR);
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(tw) * th * 3);
  for (int y = 0; y < th; ++y) std::copy(scaled.ptr(y), scaled.ptr(y) + tw * 3, &texels[static_cast<std::size_t>(y) * tw * 3]);
  face_texture_->setImage(tw, th, std::move(texels));
}

std::vector<std::string> World::cameraNames() const {
  std::vector<std::string> names;
  for (const auto& entry : settings_.cameras) names.push_back(entry.first);
  return names;
}

const CameraSettingsSpec& World::cameraSpec(const std::string& name) const {
  const auto it = settings_.cameras.find(name);
  if (it == settings_.cameras.end()) throw std::out_of_range("World: no camera '" + name + "'");
  return it->second;
}

CameraIntrinsics World::cameraIntrinsics(const std::string& name, int width, int height) const {
  const CameraSettingsSpec& spec = cameraSpec(name);
  // The field of view is defined at the camera's native size; other sizes scale it.
  return CameraIntrinsics::fromHorizontalFov(spec.width, spec.height, spec.hfov).scaledTo(width, height);
}

Eigen::Isometry3d World::cameraPose(const std::string& name) const { return linkPose(cameraSpec(name).frame); }

RenderOptions World::renderOptions(const std::string& camera) const {
  RenderOptions options;
  options.noise_stddev = settings_.render.noise_stddev;
  options.blur_sigma = settings_.render.blur_sigma;
  options.background = settings_.render.background;
  options.noise_seed = mix64(mix64(settings_.seed, hashString(camera)), steps_);
  return options;
}

namespace {
// The closest surface straight below a point, ignoring one body.
struct RayBelow : public btCollisionWorld::ClosestRayResultCallback {
  RayBelow(const btVector3& from, const btVector3& to, const btCollisionObject* ignore)
      : ClosestRayResultCallback(from, to), ignore_(ignore) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return proxy->m_clientObject != ignore_ && ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* ignore_;
};
}  // namespace

void World::collectDrawItems() {
  draw_items_.clear();
  for (Body& b : bodies_) {
    if (b.shadow_material && b.rigid) {
      // A soft blob on the surface below, fainter and wider the higher the object is.
      const Eigen::Isometry3d pose = bodyFramePose(b);
      const btVector3 from = b.rigid->getCenterOfMassPosition();
      const btVector3 to = from - btVector3(0, 0, 3);
      RayBelow ray(from, to, b.rigid);
      physics_->world.rayTest(from, to, ray);
      if (ray.hasHit()) {
        const Eigen::Vector3d hit(ray.m_hitPointWorld.x(), ray.m_hitPointWorld.y(), ray.m_hitPointWorld.z());
        Eigen::Vector3d normal(ray.m_hitNormalWorld.x(), ray.m_hitNormalWorld.y(), ray.m_hitNormalWorld.z());
        normal.normalize();
        const double height = std::max(0.0, pose.translation().z() - hit.z());
        const float strength = static_cast<float>(0.55 * std::max(0.0, 1.0 - height / 0.8));
        if (strength > 0.03f && normal.z() > 0.5) {
          const float grow = static_cast<float>(1.3 + 0.8 * height);
          const Mesh* mesh = shadowMesh(2.0f * grow * b.shadow_half_extent.x(), 2.0f * grow * b.shadow_half_extent.y());
          Eigen::Vector3d x = pose.linear().col(0);
          x = (x - x.dot(normal) * normal);
          if (x.norm() < 1e-6) x = normal.unitOrthogonal();
          x.normalize();
          Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
          at.linear().col(0) = x;
          at.linear().col(1) = normal.cross(x);
          at.linear().col(2) = normal;
          const Eigen::Vector3d centre = pose * Eigen::Vector3d(0, 0, 0);
          // Just above the surface; on the floor above the rug's height (the rug has no collider).
          const double lift = hit.z() < 0.02 ? 0.009 : 0.003;
          at.translation() = Eigen::Vector3d(centre.x(), centre.y(), hit.z()) + lift * normal;
          b.shadow_material->colour = V3(strength, 0, 0);
          DrawItem item;
          item.mesh = mesh;
          item.material = b.shadow_material.get();
          item.pose = at.cast<float>();
          draw_items_.push_back(item);
        }
      }
    }
    if (b.visuals.empty()) continue;
    const Eigen::Isometry3f pose = bodyFramePose(b).cast<float>();
    for (const Visual& v : b.visuals) {
      DrawItem item;
      item.mesh = v.mesh.get();
      item.material = v.material.get();
      item.pose = pose * v.local;
      item.object_id = b.id;
      item.layer = v.layer;
      draw_items_.push_back(item);
    }
  }
}

void World::render(const std::string& camera, int width, int height, const RenderOptions& options, RenderTarget* target) {
  renderView(cameraIntrinsics(camera, width, height), cameraPose(camera), options, target);
}

void World::renderView(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& camera_pose,
                       const RenderOptions& options, RenderTarget* target) {
  collectDrawItems();
  rasterizer_.render(draw_items_, currentLighting(), intrinsics, camera_pose, options, target);
}

std::vector<VisibleObject> World::visibleObjects(const RenderTarget& target, std::uint32_t min_pixels) const {
  std::vector<VisibleObject> visible;
  for (std::size_t id = 1; id < target.id_pixels.size() && id <= bodies_.size(); ++id) {
    if (target.id_pixels[id] < std::max<std::uint32_t>(1, min_pixels)) continue;
    const Body& b = bodies_[id - 1];
    visible.push_back({b.id, b.name, b.label, target.id_pixels[id]});
  }
  std::stable_sort(visible.begin(), visible.end(),
                   [](const VisibleObject& a, const VisibleObject& b) { return a.pixels > b.pixels; });
  return visible;
}

}  // namespace standin
}  // namespace bala
