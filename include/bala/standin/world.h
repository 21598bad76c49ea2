// The stand-in's world: a Bullet physics scene (room, hinged door, drawer on a slider,
// chair, small objects as rigid bodies, the robot's links as kinematic bodies driven by
// joint positions) and its rendering by bala's rasterizer from any camera. ROS-free: the
// ROS node and offline tools (part 2's exporter) both drive it.
//
// Deterministic: built from the same settings and stepped the same way, two worlds give
// the same poses and the same frames, bit for bit.
//
// Plug-in points for scenes and people (part 2): addBody() adds articulated or rigid
// parts (BodyKind::kKinematic bodies follow setBodyPose(), Bullet computes their contact
// velocities); addActor() runs a callback before every physics step; grasp() ties any
// object to any holder (a gripper link, a hand); every body has an id and a label that
// the object-id buffer reports (visibleObjects()).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/standin/object_catalog.h"
#include "bala/standin/renderer.h"
#include "bala/standin/robot_model.h"
#include "bala/standin/world_settings.h"

class btRigidBody;
class btDiscreteDynamicsWorld;
class btTypedConstraint;
class btHingeConstraint;
class btSliderConstraint;

namespace bala {
namespace standin {

class World;

// Acts on the world before each physics step (a person, a scene script).
class WorldActor {
 public:
  virtual ~WorldActor() = default;
  virtual void beforeStep(World& world, double dt) = 0;
};

enum class BodyKind {
  kStatic,     // fixed, collides (walls, table)
  kDynamic,    // simulated (objects, chair, door, drawer)
  kKinematic,  // moved by setBodyPose(), pushes dynamic bodies (robot links, a person's limbs)
  kVisual,     // drawn only (decorations)
};

struct Visual {
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<Material> material;
  Eigen::Isometry3f local = Eigen::Isometry3f::Identity();  // object frame <- mesh
  std::uint8_t layer = 0;
  bool main_colour = false;     // recoloured by setBodyColour()
  bool glows_when_lit = false;  // lamps
  SurfaceSettings surface;      // what the material was made from
};

struct Body {
  std::uint16_t id = 0;  // 1..bodyCount(); 0 means "nothing" in the id buffer
  std::string name;      // unique: "phone", "left_upper_elbow", "wall_far"
  std::string label;     // what it is: "phone", "robot", "wall", "floor", "door", "person"
  BodyKind kind = BodyKind::kVisual;
  btRigidBody* rigid = nullptr;                                   // null for kVisual
  Eigen::Isometry3d com_offset = Eigen::Isometry3d::Identity();   // object frame <- Bullet body frame
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();         // world <- object frame (kVisual, kinematic target)
  std::vector<Visual> visuals;
  bool is_lamp = false;
  bool lit = false;
  Eigen::Vector3f bulb = Eigen::Vector3f::Zero();  // lamps: light position, object frame
  // Half extents (object frame x, y) of the soft blob shadow it casts on what is below
  // it; zero for none. Dynamic objects get one from their collision shape.
  Eigen::Vector2f shadow_half_extent = Eigen::Vector2f::Zero();
  std::shared_ptr<Material> shadow_material;
};

// Rigid-body properties for addBody().
struct BodyPhysics {
  double mass = 0.0;  // kg (dynamic bodies)
  double friction = 0.6;
  double rolling_friction = 0.0;
  double restitution = 0.1;
  double linear_damping = 0.05;
  double angular_damping = 0.1;
};

struct VisibleObject {
  std::uint16_t id = 0;
  std::string name;
  std::string label;
  std::uint32_t pixels = 0;
};

class World {
 public:
  // Builds the room, furniture, objects and robot; settles the objects (0.5 s of physics,
  // not counted in time()). Throws std::runtime_error on inconsistent settings.
  World(const WorldSettings& settings, std::shared_ptr<const RobotModel> robot);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSettings& settings() const { return settings_; }
  const RobotModel& robot() const { return *robot_; }

  // ---- time
  void step();                   // one fixed physics step (settings().physics.step)
  void advance(double seconds);  // as many steps as fit in seconds (at least one if seconds > 0); the
                                 // remainder carries over, so that short advances add up to real time
  double time() const { return time_; }
  std::uint64_t stepCount() const { return steps_; }
  double stepSize() const { return settings_.physics.step; }

  // ---- robot
  // Joint positions in robot().variableNames() order; moves the link bodies.
  void setJointPositions(const std::vector<double>& q);
  const std::vector<double>& jointPositions() const { return joint_positions_; }
  const Eigen::Isometry3d& robotBasePose() const { return base_pose_; }
  Eigen::Isometry3d linkPose(const std::string& link) const;  // world <- link; throws if unknown
  std::uint16_t linkBody(const std::string& link) const;      // 0 when the link has no geometry

  // ---- bodies
  // Adds a body made of parts (object frame = the parts' frame) at pose (world <- object
  // frame). Dynamic bodies need physics.mass > 0. Returns its id.
  std::uint16_t addBody(const std::string& name, const std::string& label, BodyKind kind,
                        const std::vector<PartSpec>& parts, const Eigen::Isometry3d& pose,
                        const BodyPhysics& physics = BodyPhysics());
  // Adds one of the catalog's objects (see object_catalog.h).
  std::uint16_t addObject(const ObjectPlacement& placement);
  std::uint16_t findBody(const std::string& name) const;  // 0 if there is none
  const Body& body(std::uint16_t id) const;
  std::size_t bodyCount() const { return bodies_.size(); }
  Eigen::Isometry3d bodyPose(std::uint16_t id) const;  // world <- object frame
  // Kinematic and visual bodies: the pose they take from the next step on. Dynamic bodies:
  // teleports (with zero velocity), for setting up a scene.
  void setBodyPose(std::uint16_t id, const Eigen::Isometry3d& pose);
  Eigen::Vector3d bodyLinearVelocity(std::uint16_t id) const;
  void applyImpulse(std::uint16_t id, const Eigen::Vector3d& impulse, const Eigen::Vector3d& world_point);
  // A body's colour (all its parts that carry the main colour), e.g. for variations. Textures
  // no body uses any more are dropped, so that recolouring every performance does not grow
  // the texture cache.
  void setBodyColour(std::uint16_t id, const Eigen::Vector3f& colour);
  std::size_t cachedTextureCount() const { return texture_cache_.size(); }

  // ---- furniture
  std::uint16_t doorId() const { return door_id_; }
  std::uint16_t drawerId() const { return drawer_id_; }
  std::uint16_t chairId() const { return chair_id_; }
  std::uint16_t tableId() const { return table_id_; }
  std::uint16_t cabinetId() const { return cabinet_id_; }
  double doorAngle() const;      // rad, 0 = closed, positive = open into the room
  double drawerOpening() const;  // m, 0 = closed
  double tableHeight() const { return settings_.table.height; }

  // ---- grasping: a fixed constraint between holder and object at their current
  // relative pose. Returns a handle (> 0), or 0 if the object is not dynamic or is held.
  int grasp(std::uint16_t holder, std::uint16_t object);
  // A ball joint instead: the object may turn about world_point (a hand on a door handle,
  // a drawer's or a chair's), which then stays at the same place relative to the holder.
  int graspPoint(std::uint16_t holder, std::uint16_t object, const Eigen::Vector3d& world_point);
  bool release(int handle);
  bool isHeld(std::uint16_t object) const;
  // Collision control for bodies that must not push everything (a person's hands, an
  // object held in a hand against the arm holding it).
  void setCollisionEnabled(std::uint16_t id, bool enabled);
  void setCollisionIgnored(std::uint16_t a, std::uint16_t b, bool ignored);

  // ---- lamps
  void setLampLit(std::uint16_t id, bool lit);

  // ---- lights and the face screen
  Lighting& lighting() { return lighting_; }  // the room's lights (lit lamps are added per frame)
  const Lighting& lighting() const { return lighting_; }
  Lighting currentLighting() const;           // including lit lamps
  // Shows an RGB image (row stride in bytes) on the face screen, scaled to fill it.
  void setFaceImage(int width, int height, const std::uint8_t* rgb, std::size_t step);

  // ---- cameras and rendering
  std::vector<std::string> cameraNames() const;
  bool hasCamera(const std::string& name) const { return settings_.cameras.count(name) > 0; }
  const CameraSettingsSpec& cameraSpec(const std::string& name) const;  // throws if unknown
  // The camera's intrinsics at a resolution (same field of view), and its optical frame pose.
  CameraIntrinsics cameraIntrinsics(const std::string& name, int width, int height) const;
  Eigen::Isometry3d cameraPose(const std::string& name) const;
  // Noise and blur of the settings, with a noise seed that depends on the world seed,
  // the camera and the step count (so that the same seed gives the same frames).
  RenderOptions renderOptions(const std::string& camera) const;
  void render(const std::string& camera, int width, int height, const RenderOptions& options, RenderTarget* target);
  void renderView(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& camera_pose,
                  const RenderOptions& options, RenderTarget* target);
  // Bodies covering at least min_pixels pixels of a target rendered with object ids,
  // most pixels first.
  std::vector<VisibleObject> visibleObjects(const RenderTarget& target, std::uint32_t min_pixels = 1) const;

  // ---- extension
  void addActor(std::shared_ptr<WorldActor> actor) { actors_.push_back(std::move(actor)); }
  void removeActor(const WorldActor* actor);  // it no longer runs before the steps
  std::mt19937_64& random() { return random_; }  // seeded from settings().seed
  btDiscreteDynamicsWorld& dynamics();

 private:
  struct Physics;
  std::shared_ptr<const Mesh> meshFor(const PartSpec& part, float max_cell);
  std::shared_ptr<const Texture> textureFor(const SurfaceSettings& surface, int size = 256);
  std::shared_ptr<Material> materialFor(const SurfaceSettings& surface);
  void buildRoom();
  void buildFurniture();
  void buildRobot();
  void updateRobotBodies();
  void collectDrawItems();
  void addShadowDecal(const std::string& name, const Eigen::Isometry3d& pose, float size_x, float size_y,
                      float strength);
  const Mesh* shadowMesh(float size_x, float size_y);
  Eigen::Isometry3d bodyFramePose(const Body& body) const;

  WorldSettings settings_;
  std::shared_ptr<const RobotModel> robot_;
  std::unique_ptr<Physics> physics_;
  std::vector<Body> bodies_;
  std::map<std::string, std::uint16_t> body_by_name_;
  std::map<std::string, std::shared_ptr<const Mesh>> mesh_cache_;
  std::map<std::string, std::shared_ptr<const Texture>> texture_cache_;
  Lighting lighting_;
  std::shared_ptr<Texture> face_texture_;
  std::shared_ptr<Material> face_material_;
  std::shared_ptr<Texture> shadow_texture_;
  Eigen::Isometry3d base_pose_ = Eigen::Isometry3d::Identity();
  std::vector<double> joint_positions_;
  std::vector<Eigen::Isometry3d> link_poses_;  // base <- link
  std::vector<std::uint16_t> link_bodies_;     // per link, 0 if none
  std::uint16_t door_id_ = 0, drawer_id_ = 0, chair_id_ = 0, table_id_ = 0, cabinet_id_ = 0;
  btHingeConstraint* door_hinge_ = nullptr;
  btSliderConstraint* drawer_slider_ = nullptr;
  std::map<int, btTypedConstraint*> grasps_;
  std::map<std::uint16_t, int> held_;
  int next_grasp_ = 1;
  std::vector<std::shared_ptr<WorldActor>> actors_;
  std::mt19937_64 random_;
  double time_ = 0.0;
  double owed_time_ = 0.0;  // s requested by advance() but not yet stepped (less than a step)
  std::uint64_t steps_ = 0;
  Rasterizer rasterizer_;
  std::vector<DrawItem> draw_items_;
};

}  // namespace standin
}  // namespace bala
