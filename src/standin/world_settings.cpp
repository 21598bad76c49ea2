#include "bala/standin/world_settings.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "bala/standin/object_catalog.h"
#include "bala/standin/texture.h"

namespace bala {
namespace standin {

namespace {
// A key that is missing, or present without a value, takes its default.
bool present(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

// A YAML map with its path for messages; every key must be read (unknown keys are errors,
// so that a typo in the world file is reported instead of silently ignored).
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& file)
      : node_(node), path_(std::move(path)), file_(file), present_(present(node)) {
    if (present_ && !node_.IsMap()) fail("expected a map");
  }
  ~Section() noexcept(false) {
    if (std::uncaught_exceptions() > 0 || !present_) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!used_.count(key)) throw std::runtime_error(file_ + ": " + join(key) + ": unknown key");
    }
  }
  [[noreturn]] void fail(const std::string& what, const std::string& key = "") const {
    throw std::runtime_error(file_ + ": " + (key.empty() ? path_ : join(key)) + ": " + what);
  }
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const {
    const YAML::Node& map = node_;  // const access: a missing key is not created
    return present_ && present(map[key]);
  }
  YAML::Node raw(const std::string& key) {
    used_.insert(key);
    const YAML::Node& map = node_;
    if (!present_) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node value = map[key];
    return present(value) ? value : YAML::Node(YAML::NodeType::Undefined);
  }
  Section section(const std::string& key) { return Section(raw(key), join(key), file_); }

  double number(const std::string& key, double fallback, double lo = -1e9, double hi = 1e9) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number", key);
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream why;
      why << "value " << v << " outside [" << lo << ", " << hi << "]";
      fail(why.str(), key);
    }
    return v;
  }
  int integer(const std::string& key, int fallback, int lo, int hi) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    int v;
    try {
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      fail("expected an integer", key);
    }
    if (v < lo || v > hi) fail("value " + std::to_string(v) + " out of range", key);
    return v;
  }
  bool boolean(const std::string& key, bool fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail("expected true or false", key);
    }
  }
  std::string text(const std::string& key, const std::string& fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (!n.IsScalar()) fail("expected a string", key);
    return n.as<std::string>();
  }
  std::vector<double> numbers(const std::string& key, std::size_t count, const std::vector<double>& fallback) {
    const YAML::Node n = raw(key);
    if (!n) return fallback;
    if (!n.IsSequence() || n.size() != count) fail("expected a list of " + std::to_string(count) + " numbers", key);
    std::vector<double> out;
    for (const auto& item : n) {
      try {
        out.push_back(item.as<double>());
      } catch (const YAML::Exception&) {
        fail("expected a list of numbers", key);
      }
      if (!std::isfinite(out.back())) fail("values must be finite", key);
    }
    return out;
  }
  Eigen::Vector3f colour(const std::string& key, const Eigen::Vector3f& fallback) {
    const auto v = numbers(key, 3, {fallback.x(), fallback.y(), fallback.z()});
    for (double c : v)
      if (c < 0.0 || c > 4.0) fail("colour components must lie in 0..4", key);
    return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  }
  Eigen::Vector2d vec2(const std::string& key, const Eigen::Vector2d& fallback) {
    const auto v = numbers(key, 2, {fallback.x(), fallback.y()});
    return Eigen::Vector2d(v[0], v[1]);
  }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) {
    const auto v = numbers(key, 3, {fallback.x(), fallback.y(), fallback.z()});
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  const YAML::Node& node() const { return node_; }
  bool isPresent() const { return present_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& file_;
  bool present_;
  std::set<std::string> used_;
};

void readSurface(Section s, SurfaceSettings* out) {
  out->pattern = s.text("pattern", out->pattern);
  Pattern pattern;
  if (!parsePattern(out->pattern, &pattern)) s.fail("unknown pattern '" + out->pattern + "'", "pattern");
  out->colour = s.colour("colour", out->colour);
  out->colour2 = s.colour("colour2", out->colour2);
  out->repeat = static_cast<float>(s.number("repeat", out->repeat, 1e-3, 100.0));
  out->contrast = static_cast<float>(s.number("contrast", out->contrast, 0.0, 5.0));
  out->seed = s.integer("seed", out->seed, 0, 1 << 30);
}

void readWallFeature(Section s, WallFeatureSettings* out) {
  out->enabled = s.boolean("enabled", out->enabled);
  out->wall = s.text("wall", out->wall);
  if (out->wall != "left" && out->wall != "right" && out->wall != "back") s.fail("expected left, right or back", "wall");
  out->center = s.number("center", out->center);
  out->bottom = s.number("bottom", out->bottom, 0.0, 10.0);
  out->width = s.number("width", out->width, 0.05, 20.0);
  out->height = s.number("height", out->height, 0.05, 10.0);
  readSurface(s.section("surface"), &out->surface);
}

WorldSettings defaults() {
  WorldSettings w;
  w.room.floor.pattern = "wood_planks";
  w.room.floor.colour = {0.56f, 0.38f, 0.22f};
  w.room.floor.repeat = 1.1f;
  w.room.walls.pattern = "plaster";
  w.room.walls.colour = {0.85f, 0.83f, 0.76f};
  w.room.walls.repeat = 2.0f;
  w.room.ceiling.pattern = "plaster";
  w.room.ceiling.colour = {0.93f, 0.93f, 0.91f};
  w.room.ceiling.repeat = 2.0f;
  w.room.hallway = w.room.walls;
  w.room.hallway.colour = {0.6f, 0.62f, 0.66f};
  w.room.door.surface.pattern = "wood_grain";
  w.room.door.surface.colour = {0.6f, 0.42f, 0.26f};
  w.room.door.surface.repeat = 1.0f;
  w.room.window.surface.pattern = "sky";
  w.room.window.surface.colour = {0.45f, 0.65f, 0.92f};
  w.room.window.surface.colour2 = {0.2f, 0.38f, 0.16f};
  w.room.picture.wall = "right";
  w.room.picture.center = 1.6;
  w.room.picture.bottom = 1.25;
  w.room.picture.width = 0.9;
  w.room.picture.height = 0.65;
  w.room.picture.surface.pattern = "painting";
  w.room.picture.surface.colour = {0.85f, 0.55f, 0.2f};
  w.room.picture.surface.colour2 = {0.15f, 0.3f, 0.55f};
  w.room.rug_surface.pattern = "stripes";
  w.room.rug_surface.colour = {0.55f, 0.18f, 0.16f};
  w.room.rug_surface.colour2 = {0.8f, 0.7f, 0.5f};
  w.room.rug_surface.repeat = 1.5f;
  w.table.top.pattern = "wood_grain";
  w.table.top.colour = {0.72f, 0.52f, 0.32f};
  w.table.top.repeat = 1.2f;
  w.table.legs = w.table.top;
  w.chair.frame.pattern = "wood_grain";
  w.chair.frame.colour = {0.45f, 0.3f, 0.18f};
  w.chair.cushion.pattern = "fabric";
  w.chair.cushion.colour = {0.3f, 0.45f, 0.35f};
  w.chair.cushion.repeat = 0.3f;
  w.cabinet.body.pattern = "plaster";
  w.cabinet.body.colour = {0.9f, 0.89f, 0.86f};
  w.cabinet.body.repeat = 1.0f;
  w.cabinet.front = w.cabinet.body;
  w.cabinet.front.colour = {0.86f, 0.85f, 0.82f};
  LightSettings ceiling;
  ceiling.position = {1.4f, 0.0f, 2.55f};
  ceiling.colour = {0.78f, 0.75f, 0.68f};
  ceiling.range = 3.2f;
  w.lights.push_back(ceiling);
  LightSettings daylight;
  daylight.type = "directional";
  daylight.direction = Eigen::Vector3f(0.25f, -0.8f, -0.45f).normalized();
  daylight.colour = {0.22f, 0.24f, 0.28f};
  w.lights.push_back(daylight);
  return w;
}
}  // namespace

WorldSettings parseWorldSettings(const std::string& yaml_text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(name + ": not valid YAML: " + e.what());
  }
  WorldSettings w = defaults();
  Section top(root, "", name);
  w.seed = static_cast<std::uint64_t>(top.number("seed", 1.0, 0.0, 4294967295.0));
  {
    Section s = top.section("physics");
    w.physics.step = s.number("step", w.physics.step, 1e-4, 0.05);
    w.physics.gravity = s.number("gravity", w.physics.gravity, 0.0, 100.0);
    w.physics.solver_iterations = s.integer("solver_iterations", w.physics.solver_iterations, 1, 200);
  }
  {
    Section s = top.section("robot");
    const auto pose = s.numbers("pose", 4, {w.robot_pose[0], w.robot_pose[1], w.robot_pose[2], w.robot_pose[3]});
    w.robot_pose = Eigen::Vector4d(pose[0], pose[1], pose[2], pose[3]);
  }
  {
    Section s = top.section("room");
    RoomSettings& r = w.room;
    const auto extent = s.numbers("size", 4, {r.x_min, r.x_max, r.y_min, r.y_max});
    r.x_min = extent[0];
    r.x_max = extent[1];
    r.y_min = extent[2];
    r.y_max = extent[3];
    if (!(r.x_max - r.x_min > 1.0 && r.y_max - r.y_min > 1.0)) s.fail("the room must be at least 1 m each way", "size");
    r.height = s.number("height", r.height, 1.5, 10.0);
    r.wall_thickness = s.number("wall_thickness", r.wall_thickness, 0.02, 1.0);
    readSurface(s.section("floor"), &r.floor);
    readSurface(s.section("walls"), &r.walls);
    readSurface(s.section("ceiling"), &r.ceiling);
    readSurface(s.section("hallway"), &r.hallway);
    r.skirting_colour = s.colour("skirting_colour", r.skirting_colour);
    {
      Section d = s.section("door");
      r.door.center_y = d.number("center_y", r.door.center_y);
      r.door.width = d.number("width", r.door.width, 0.4, 3.0);
      r.door.height = d.number("height", r.door.height, 1.0, r.height - 0.05);
      r.door.thickness = d.number("thickness", r.door.thickness, 0.01, 0.2);
      r.door.max_angle = d.number("max_angle", r.door.max_angle, 0.1, 3.0);
      r.door.friction = d.number("friction", r.door.friction, 0.0, 100.0);
      r.door.mass = d.number("mass", r.door.mass, 0.5, 200.0);
      readSurface(d.section("surface"), &r.door.surface);
      if (r.door.center_y - r.door.width / 2 < r.y_min + 0.05 || r.door.center_y + r.door.width / 2 > r.y_max - 0.05)
        d.fail("the door does not fit in the far wall", "center_y");
    }
    readWallFeature(s.section("window"), &r.window);
    readWallFeature(s.section("picture"), &r.picture);
    {
      Section rug = s.section("rug");
      r.rug = rug.boolean("enabled", r.rug);
      r.rug_center = rug.vec2("center", r.rug_center);
      r.rug_size = rug.vec2("size", r.rug_size);
      readSurface(rug.section("surface"), &r.rug_surface);
    }
  }
  {
    Section s = top.section("table");
    w.table.center = s.vec2("center", w.table.center);
    w.table.yaw = s.number("yaw", w.table.yaw);
    w.table.size = s.vec2("size", w.table.size);
    w.table.height = s.number("height", w.table.height, 0.3, 1.5);
    readSurface(s.section("top"), &w.table.top);
    readSurface(s.section("legs"), &w.table.legs);
  }
  {
    Section s = top.section("chair");
    w.chair.position = s.vec2("position", w.chair.position);
    w.chair.yaw = s.number("yaw", w.chair.yaw);
    w.chair.mass = s.number("mass", w.chair.mass, 0.5, 100.0);
    readSurface(s.section("frame"), &w.chair.frame);
    readSurface(s.section("cushion"), &w.chair.cushion);
  }
  {
    Section s = top.section("cabinet");
    w.cabinet.position = s.vec2("position", w.cabinet.position);
    w.cabinet.yaw = s.number("yaw", w.cabinet.yaw);
    w.cabinet.size = s.vec3("size", w.cabinet.size);
    if (w.cabinet.size.minCoeff() < 0.3) s.fail("each dimension must be at least 0.3 m", "size");
    w.cabinet.drawer_travel = s.number("drawer_travel", w.cabinet.drawer_travel, 0.05, 0.9 * w.cabinet.size.x());
    w.cabinet.drawer_friction = s.number("drawer_friction", w.cabinet.drawer_friction, 0.0, 200.0);
    w.cabinet.drawer_mass = s.number("drawer_mass", w.cabinet.drawer_mass, 0.1, 50.0);
    readSurface(s.section("body"), &w.cabinet.body);
    readSurface(s.section("front"), &w.cabinet.front);
  }
  {
    Section s = top.section("lighting");
    w.ambient_up = s.colour("ambient_up", w.ambient_up);
    w.ambient_down = s.colour("ambient_down", w.ambient_down);
    w.lamp_intensity = static_cast<float>(s.number("lamp_intensity", w.lamp_intensity, 0.0, 10.0));
    const YAML::Node lights = s.raw("lights");
    if (lights) {
      if (!lights.IsSequence()) s.fail("expected a list", "lights");
      w.lights.clear();
      for (std::size_t i = 0; i < lights.size(); ++i) {
        Section l(lights[i], s.join("lights") + "[" + std::to_string(i) + "]", name);
        LightSettings light;
        light.type = l.text("type", "point");
        if (light.type != "point" && light.type != "directional") l.fail("expected point or directional", "type");
        const auto p = l.numbers("position", 3, {light.position.x(), light.position.y(), light.position.z()});
        light.position = Eigen::Vector3f(p[0], p[1], p[2]);
        const auto d = l.numbers("direction", 3, {light.direction.x(), light.direction.y(), light.direction.z()});
        light.direction = Eigen::Vector3f(d[0], d[1], d[2]);
        if (light.direction.norm() < 1e-6f) l.fail("direction must not be zero", "direction");
        light.direction.normalize();
        light.colour = l.colour("colour", light.colour);
        light.range = static_cast<float>(l.number("range", light.range, 0.05, 1000.0));
        w.lights.push_back(light);
      }
    }
  }
  {
    const YAML::Node objects = top.raw("objects");
    if (objects) {
      if (!objects.IsSequence()) top.fail("expected a list", "objects");
      std::set<std::string> names;
      for (std::size_t i = 0; i < objects.size(); ++i) {
        Section o(objects[i], "objects[" + std::to_string(i) + "]", name);
        ObjectPlacement p;
        p.kind = o.text("kind", "");
        ObjectKind kind;
        if (!objectKind(p.kind, &kind)) o.fail("unknown kind '" + p.kind + "'", "kind");
        p.name = o.text("name", p.kind);
        if (!names.insert(p.name).second) o.fail("duplicate object name '" + p.name + "'", "name");
        const auto pos = o.numbers("position", 3, {0, 0, 0});
        p.position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
        p.rpy = o.vec3("rpy", p.rpy);
        p.on = o.text("on", "");
        if (!p.on.empty() && p.on != "floor" && p.on != "table" && p.on != "cabinet")
          o.fail("expected floor, table or cabinet", "on");
        if (o.has("colour")) {
          p.has_colour = true;
          p.colour = o.colour("colour", p.colour);
        }
        p.mass = o.number("mass", 0.0, 0.0, 100.0);
        p.lit = o.boolean("lit", false);
        w.objects.push_back(p);
      }
    }
  }
  {
    Section s = top.section("cameras");
    if (s.isPresent()) {
      for (const auto& entry : s.node()) {
        const std::string camera = entry.first.as<std::string>();
        Section c = s.section(camera);
        CameraSettingsSpec spec;
        spec.frame = c.text("frame", camera);
        spec.hfov = c.number("hfov", spec.hfov, 0.1, 3.0);
        spec.width = c.integer("width", spec.width, 8, 4096);
        spec.height = c.integer("height", spec.height, 8, 4096);
        spec.fps = c.number("fps", spec.fps, 0.1, 240.0);
        w.cameras[camera] = spec;
      }
    }
  }
  {
    Section s = top.section("render");
    w.render.noise_stddev = static_cast<float>(s.number("noise_stddev", w.render.noise_stddev, 0.0, 60.0));
    w.render.blur_sigma = static_cast<float>(s.number("blur_sigma", w.render.blur_sigma, 0.0, 20.0));
    w.render.background = s.colour("background", w.render.background);
  }
  return w;
}

WorldSettings loadWorldSettings(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read world file '" + path + "'");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::size_t slash = path.find_last_of('/');
  return parseWorldSettings(buffer.str(), slash == std::string::npos ? path : path.substr(slash + 1));
}

}  // namespace standin
}  // namespace bala
