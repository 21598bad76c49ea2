// Everything that describes the stand-in's world, as plain data: room, furniture, small
// objects and their placement, lights, cameras, physics and rendering options. Loaded
// from a YAML file (config/standin_world.yaml documents every key); part 2's variations
// edit a copy of these settings before the world is built. ROS-free.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bala {
namespace standin {

// A surface look: a procedural pattern, its colours and physical scale.
struct SurfaceSettings {
  std::string pattern = "solid";            // a Pattern name (texture.h)
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};  // 0..1
  Eigen::Vector3f colour2{0.3f, 0.3f, 0.3f};
  float repeat = 1.0f;                       // metres per texture repeat
  float contrast = 1.0f;
  int seed = 1;
};

struct DoorSettings {
  double center_y = 1.0;    // m, centre of the opening along the far wall
  double width = 0.9;       // m
  double height = 2.05;     // m
  double thickness = 0.04;  // m
  double max_angle = 1.75;  // rad, opening into the room
  double friction = 0.6;    // N m, hinge friction torque
  double mass = 12.0;       // kg
  SurfaceSettings surface;
};

struct WallFeatureSettings {  // window or picture on a side wall
  bool enabled = true;
  std::string wall = "left";  // left (y max), right (y min), back (x min)
  double center = 1.5;        // m along the wall (x for side walls, y for the back wall)
  double bottom = 0.9;        // m above the floor
  double width = 1.4;         // m
  double height = 1.1;        // m
  SurfaceSettings surface;
};

struct RoomSettings {
  double x_min = -1.2, x_max = 3.8, y_min = -2.6, y_max = 2.6;  // inner faces of the walls, m
  double height = 2.7;           // m
  double wall_thickness = 0.1;   // m
  SurfaceSettings floor, walls, ceiling, hallway;
  Eigen::Vector3f skirting_colour{0.93f, 0.92f, 0.9f};
  DoorSettings door;
  WallFeatureSettings window, picture;
  bool rug = true;
  Eigen::Vector2d rug_center{2.3, 0.2};
  Eigen::Vector2d rug_size{2.2, 1.5};
  SurfaceSettings rug_surface;
};

struct TableSettings {
  Eigen::Vector2d center{1.45, 0.0};  // m
  double yaw = 0.0;                   // rad
  Eigen::Vector2d size{0.8, 1.3};     // m along x and y
  double height = 0.75;               // m, top surface
  SurfaceSettings top, legs;
};

struct ChairSettings {
  Eigen::Vector2d position{1.45, -1.0};  // m
  double yaw = 1.5708;                   // rad; the seat faces +x of its frame
  double mass = 5.0;                     // kg
  SurfaceSettings frame, cushion;
};

struct CabinetSettings {
  Eigen::Vector2d position{3.52, -1.4};  // m, centre of the footprint
  double yaw = 3.14159265;               // rad; the front faces +x of its frame
  Eigen::Vector3d size{0.45, 0.8, 0.8};  // m: depth, width, height
  double drawer_travel = 0.35;           // m
  double drawer_friction = 3.0;          // N, slide friction
  double drawer_mass = 2.0;              // kg
  SurfaceSettings body, front;
};

struct ObjectPlacement {
  std::string name;                       // unique; the label is the kind
  std::string kind;                       // catalog kind (object_catalog.h)
  Eigen::Vector3d position{0, 0, 0};      // m; z is the height of its base
  Eigen::Vector3d rpy{0, 0, 0};           // rad, roll pitch yaw
  std::string on;                         // "floor", "table", "cabinet" or "" (z as given)
  bool has_colour = false;                // override the catalog's main colour
  Eigen::Vector3f colour{1, 1, 1};
  double mass = 0.0;                      // kg; 0 = the catalog's
  bool lit = false;                       // lamps: switched on
};

struct LightSettings {
  std::string type = "point";                  // point | directional
  Eigen::Vector3f position{1.4f, 0.0f, 2.5f};  // m (point)
  Eigen::Vector3f direction{0, 0, -1};         // from the light into the room (directional)
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};
  float range = 3.0f;                          // m, point light: intensity halves at this distance
};

struct CameraSettingsSpec {  // (not "CameraSettings": that is a Baxter message)
  std::string frame;          // URDF link of the optical frame (REP 103)
  double hfov = 1.3372;       // rad, horizontal field of view
  int width = 640, height = 400;
  double fps = 30.0;
};

struct PhysicsSettings {
  double step = 1.0 / 240.0;  // s
  double gravity = 9.81;      // m/s^2
  int solver_iterations = 10;
};

struct RenderSettings {
  float noise_stddev = 0.0f;  // 0..255 units
  float blur_sigma = 0.0f;    // pixels
  Eigen::Vector3f background{0.0f, 0.0f, 0.0f};
};

struct WorldSettings {
  std::uint64_t seed = 1;
  PhysicsSettings physics;
  Eigen::Vector4d robot_pose{0.0, 0.0, 0.93, 0.0};  // x y z yaw of the URDF root
  RoomSettings room;
  TableSettings table;
  ChairSettings chair;
  CabinetSettings cabinet;
  Eigen::Vector3f ambient_up{0.36f, 0.36f, 0.37f}, ambient_down{0.28f, 0.27f, 0.26f};
  float lamp_intensity = 0.6f;  // colour scale of a lit lamp's light
  std::vector<LightSettings> lights;
  std::vector<ObjectPlacement> objects;
  std::map<std::string, CameraSettingsSpec> cameras;
  RenderSettings render;
};

// Reads a world file. Unknown keys, wrong types and bad values throw std::runtime_error
// naming the file and the key ("standin_world.yaml: objects[3].kind: unknown kind 'cupp'").
WorldSettings loadWorldSettings(const std::string& path);
// The same from YAML text (name is used in messages).
WorldSettings parseWorldSettings(const std::string& yaml_text, const std::string& name);

}  // namespace standin
}  // namespace bala
